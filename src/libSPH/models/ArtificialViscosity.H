#pragma once
// Artificial viscosity (paper eq. 9, Monaghan 1992):
//   Pi_ij = -alpha cbar_ij mu_ij / rhobar_ij   when v_ij . r_ij < 0, else 0,
//   mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2), eta^2 = 0.01 h^2.
// It enters the momentum equation inside the bracket of eq. 8 / eq. 12.
#include "Vector.H"

namespace sph
{

SPH_HD inline double artificialViscosityPi(double alpha, double h, double ci, double cj, double rhoi,
                                           double rhoj, const Vector& vij, const Vector& rij, double r2)
{
    const double vr = dot(vij, rij);
    if (vr >= 0)
    {
        return 0;
    }
    const double muij = h * vr / (r2 + 0.01 * h * h);
    return -alpha * 0.5 * (ci + cj) * muij / (0.5 * (rhoi + rhoj));
}

} // namespace sph
