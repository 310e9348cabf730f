#pragma once
// Continuity equation (paper eq. 7): d rho_i/dt = sum_j m_j v_ij . grad_i W_ij.
#include "Vector.H"

namespace sph
{

template<class Real>
SPH_HD inline Real continuityTerm(NoDeduce<Real> mj, const VectorT<Real>& vij, const VectorT<Real>& gradW)
{
    return mj * dot(vij, gradW);
}

// The volume form that goes with the multiphase momentum equation (eq. 12,
// Colagrossi and Landrini 2003): d rho_i/dt = rho_i sum_j m_j/rho_j v_ij . grad_i W_ij.
// Eq. 7 lets the heavier phase's masses compress the lighter one at an
// interface; the stratified-tank test (tests/solver) shows eq. 12 with eq. 7
// going unstable and with this form staying still.
template<class Real>
SPH_HD inline Real continuityTermVolume(NoDeduce<Real> rhoi, NoDeduce<Real> mj, NoDeduce<Real> rhoj,
                                        const VectorT<Real>& vij, const VectorT<Real>& gradW)
{
    return rhoi * mj / rhoj * dot(vij, gradW);
}

} // namespace sph
