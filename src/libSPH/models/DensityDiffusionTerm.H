#pragma once
// Density diffusion added to the continuity equation, as DualSPHysics offers:
//   D_i = delta h c0 sum_j psi_ij . grad_i W_ij m_j / rho_j
// Molteni and Colagrossi (2009): psi_ij = 2 (rho_j - rho_i) r_ji / |r_ij|^2
// Fourtakas et al. (2019): the dynamic part only, rho_j - rho_i less its
// hydrostatic part rho0 [(1 + rho0 g . r_ji / B)^(1/gamma) - 1].
// Applied between fluid particles of the same phase.
#include "InverseSquareDistance.H"
#include "Vector.H"

#include <cmath>

namespace sph
{

// psi_ij . grad_i W_ij for psi along r_ji = -r_ij, with the density
// difference and the pair's 1/(r^2 + 0.01 h^2) given (InverseSquareDistance.H).
template<class Real>
SPH_HD inline Real densityDiffusionTerm(NoDeduce<Real> deltaHc0, NoDeduce<Real> drho, NoDeduce<Real> mj,
                                        NoDeduce<Real> rhoj, const VectorT<Real>& rij,
                                        InverseSquareDistance<Real> inverse, const VectorT<Real>& gradW)
{
    return deltaHc0 * 2 * drho * (-dot(rij, gradW)) * inverse.value * mj / rhoj;
}

// Hydrostatic density difference rho_j - rho_i (Fourtakas et al. 2019):
// p_j - p_i = rho0 g . r_ji in a fluid at rest, turned into a density by
// Tait's equation, rho0 [(1 + x)^(1/gamma) - 1] with x = rho0 g . r_ji / B;
// gDotRji = g . (r_j - r_i), g with its sign. The constants of one phase
// are formed once (the rates take them from RateCoefficients, one per
// phase and arithmetic: no division by B or gamma, no conversion from
// double, a pair).
template<class Real = double>
struct HydrostaticDensity
{
    Real rho0 = 0, a = 0, rho0a = 0, xPerGr = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0;

    HydrostaticDensity() = default;  // the zero difference (a phase table's unused entries)
    SPH_HD HydrostaticDensity(NoDeduce<Real> rho0_, NoDeduce<Real> B, NoDeduce<Real> gamma)
        : rho0(rho0_), a(1 / gamma), rho0a(rho0_ * a), xPerGr(rho0_ / B), c1((a - 1) * Real(0.5)),
          c2((a - 2) * (Real(1) / 3)), c3((a - 3) * Real(0.25)), c4((a - 4) * (Real(1) / 5))
    {
    }

    SPH_HD Real difference(NoDeduce<Real> gDotRji) const
    {
        const Real x = xPerGr * gDotRji;
        // |x| = gamma g.r / c0^2 is about 1e-3 for neighbours in a weakly
        // compressible fluid: the binomial series to x^5 (truncation below
        // 2e-11 of the result for |x| < 0.01) replaces a pow per pair, 18 % of
        // a laminar step's time (doc/performance.md).
        if (std::abs(x) < Real(0.01))
        {
            return rho0a * x * (1 + c1 * x * (1 + c2 * x * (1 + c3 * x * (1 + c4 * x))));
        }
        return rho0 * std::expm1(a * std::log1p(x));   // pow(1 + x, a) - 1, without rounding 1 + x
    }
};

} // namespace sph
