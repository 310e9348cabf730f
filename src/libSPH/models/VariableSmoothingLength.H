#pragma once
// Variable smoothing length (paper eqs. 17-22; adaptive kernel estimation of
// Silverman 1986 as Sigalotti et al. 2006 use it in SPH). From a pilot
// density with the initial h0,
//     rho_hat_i = sum_j m_j W(|r_ij|, h0)                        (eq. 17)
// and its geometric mean over the fluid, log g = <log rho_hat>  (eq. 19),
//     lambda_i = k (rho_hat_i / g)^(-epsilon)                     (eq. 18)
//     h_i = lambda_i h0                                           (eq. 20)
// and every pair uses h_ij = (h_i + h_j)/2 (eqs. 21-22), which keeps the
// pair forces antisymmetric. lambda is bounded to [lambdaMin, lambdaMax]:
// with a 1:1000 density ratio an unbounded lambda would reach 30 at
// epsilon = 0.5 and the neighbour search would cover the whole tank.
#include "hostDevice.H"

#include <cmath>

namespace sph
{

// One neighbour's part of eq. 17.
SPH_HD inline double pilotDensityTerm(double mj, double W0)
{
    return mj * W0;
}

struct SmoothingLengthCoefficients
{
    double k = 1;
    double epsilon = 0.1;  // see doc/sphSchemes.md: larger values stir a still tank
    double lambdaMin = 0.5;
    double lambdaMax = 2;
};

// Eq. 18 with the bounds; logG is the log of eq. 19's geometric mean.
SPH_HD inline double bandwidthFactor(const SmoothingLengthCoefficients& c, double rhoHat, double logG)
{
    const double lambda = c.k * std::exp(-c.epsilon * (std::log(rhoHat) - logG));
    return lambda < c.lambdaMin ? c.lambdaMin : (lambda > c.lambdaMax ? c.lambdaMax : lambda);
}

} // namespace sph
