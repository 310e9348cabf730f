#pragma once
// The pressure part of the momentum equation for one pair, as an
// acceleration of particle i.
#include "Vector.H"

namespace sph
{

// Standard form (paper eq. 8): -m_j (P_j/rho_j^2 + P_i/rho_i^2 + Pi_ij) grad_i W_ij.
template<class Real>
SPH_HD inline VectorT<Real> pressureTermStandard(NoDeduce<Real> mj, NoDeduce<Real> Pi, NoDeduce<Real> rhoi,
                                                 NoDeduce<Real> Pj, NoDeduce<Real> rhoj, NoDeduce<Real> viscousPi,
                                                 const VectorT<Real>& gradW)
{
    return -(mj * (Pj / (rhoj * rhoj) + Pi / (rhoi * rhoi) + viscousPi)) * gradW;
}

// Multiphase form (paper eq. 12, Colagrossi and Landrini 2003):
// -m_j ((P_i + P_j)/(rho_i rho_j) + Pi_ij) grad_i W_ij.
template<class Real>
SPH_HD inline VectorT<Real> pressureTermMultiphase(NoDeduce<Real> mj, NoDeduce<Real> Pi, NoDeduce<Real> rhoi,
                                                   NoDeduce<Real> Pj, NoDeduce<Real> rhoj, NoDeduce<Real> viscousPi,
                                                   const VectorT<Real>& gradW)
{
    return -(mj * ((Pi + Pj) / (rhoi * rhoj) + viscousPi)) * gradW;
}

} // namespace sph
