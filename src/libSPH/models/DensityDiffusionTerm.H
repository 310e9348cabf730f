#pragma once
// Density diffusion added to the continuity equation, as DualSPHysics offers:
//   D_i = delta h c0 sum_j psi_ij . grad_i W_ij m_j / rho_j
// Molteni and Colagrossi (2009): psi_ij = 2 (rho_j - rho_i) r_ji / |r_ij|^2
// Fourtakas et al. (2019): the dynamic part only, rho_j - rho_i less its
// hydrostatic part rho0 [(1 + rho0 g . r_ji / B)^(1/gamma) - 1].
// Applied between fluid particles of the same phase.
#include "Vector.H"

#include <cmath>

namespace sph
{

// psi_ij . grad_i W_ij for psi along r_ji = -r_ij, with the density difference given.
SPH_HD inline double densityDiffusionTerm(double deltaHc0, double drho, double mj, double rhoj,
                                          const Vector& rij, double r2, double h, const Vector& gradW)
{
    return deltaHc0 * 2 * drho * (-dot(rij, gradW)) / (r2 + 0.01 * h * h) * mj / rhoj;
}

// Hydrostatic density difference rho_j - rho_i (Fourtakas et al. 2019):
// p_j - p_i = rho0 g . r_ji in a fluid at rest, turned into a density by
// Tait's equation. gDotRji = g . (r_j - r_i), g with its sign.
SPH_HD inline double hydrostaticDensityDifference(double rho0, double B, double gamma, double gDotRji)
{
    return rho0 * (std::pow(1 + rho0 * gDotRji / B, 1 / gamma) - 1);
}

} // namespace sph
