#pragma once
// Artificial viscosity (paper eq. 9, Monaghan 1992):
//   Pi_ij = -alpha cbar_ij mu_ij / rhobar_ij   when v_ij . r_ij < 0, else 0,
//   mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2), eta^2 = 0.01 h^2.
// It enters the momentum equation inside the bracket of eq. 8 / eq. 12.
#include "InverseSquareDistance.H"
#include "Vector.H"

namespace sph
{

// With the pair's 1/(r^2 + eta^2) given (InverseSquareDistance.H); the
// halves of cbar_ij and rhobar_ij cancel.
template<class Real>
SPH_HD inline Real artificialViscosityPi(NoDeduce<Real> alpha, NoDeduce<Real> h, NoDeduce<Real> ci, NoDeduce<Real> cj,
                                         NoDeduce<Real> rhoi, NoDeduce<Real> rhoj, const VectorT<Real>& vij,
                                         const VectorT<Real>& rij, InverseSquareDistance<Real> inverse)
{
    const Real vr = dot(vij, rij);
    if (vr >= 0)
    {
        return 0;
    }
    const Real muij = h * vr * inverse.value;
    return -alpha * (ci + cj) * muij / (rhoi + rhoj);
}

} // namespace sph
