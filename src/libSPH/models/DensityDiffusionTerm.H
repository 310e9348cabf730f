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
template<class Real>
SPH_HD inline Real densityDiffusionTerm(NoDeduce<Real> deltaHc0, NoDeduce<Real> drho, NoDeduce<Real> mj,
                                        NoDeduce<Real> rhoj, const VectorT<Real>& rij, NoDeduce<Real> r2,
                                        NoDeduce<Real> h, const VectorT<Real>& gradW)
{
    return deltaHc0 * 2 * drho * (-dot(rij, gradW)) / (r2 + Real(0.01) * h * h) * mj / rhoj;
}

// Hydrostatic density difference rho_j - rho_i (Fourtakas et al. 2019):
// p_j - p_i = rho0 g . r_ji in a fluid at rest, turned into a density by
// Tait's equation. gDotRji = g . (r_j - r_i), g with its sign.
template<class Real = double>
SPH_HD inline Real hydrostaticDensityDifference(NoDeduce<Real> rho0, NoDeduce<Real> B, NoDeduce<Real> gamma,
                                               NoDeduce<Real> gDotRji)
{
    const Real x = rho0 * gDotRji / B;
    const Real a = 1 / gamma;
    // |x| = gamma g.r / c0^2 is about 1e-3 for neighbours in a weakly
    // compressible fluid: the binomial series to x^5 (truncation below
    // 2e-11 of the result for |x| < 0.01) replaces a pow per pair, 18 % of
    // a laminar step's time (doc/performance.md).
    if (std::abs(x) < Real(0.01))
    {
        return rho0 * a * x * (1 + (a - 1) / 2 * x * (1 + (a - 2) / 3 * x * (1 + (a - 3) / 4 * x * (1 + (a - 4) / 5 * x))));
    }
    return rho0 * std::expm1(a * std::log1p(x));   // pow(1 + x, a) - 1, without rounding 1 + x
}

} // namespace sph
