#pragma once
// What the short solver runs of tests/solver share: running a system for a
// while at maxCo 0.2, and the largest fluid speed.
#include "ParticleKind.H"
#include "SPHSystem.H"
#include "TaitEquationOfState.H"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sph::testing
{

// A phase from its equation of state's B (c0 follows from it).
inline PhaseConstants phaseWithB(double rho0, double gamma, double B, double alpha, double nu = 0)
{
    PhaseConstants p;
    p.rho0 = rho0;
    p.gamma = gamma;
    p.B = B;
    p.c0 = std::sqrt(B * gamma / rho0);
    p.mu = rho0 * nu;
    p.alpha = alpha;
    return p;
}

inline double maxFluidSpeed(const ParticleFields& f)
{
    double u = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        if (f.kind[i] == static_cast<int>(ParticleKind::fluid))
        {
            u = std::max(u, mag(f.U[i]));
        }
    }
    return u;
}

// Total momentum, and the sum of |m u| as its scale.
inline std::pair<Vector, double> momentumAndScale(const ParticleFields& f)
{
    Vector P;
    double scale = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        P += f.mass[i] * f.U[i];
        scale += f.mass[i] * mag(f.U[i]);
    }
    return {P, scale};
}

// Steps until at least endTime has passed; returns the time reached.
inline double run(SPHSystem& sys, double endTime, long* steps = nullptr)
{
    TimeStepLimits limits;
    limits.maxCo = 0.2;
    double t = 0;
    long n = 0;
    while (t < endTime)
    {
        t += sys.step(++n, limits, [](double dt) { return dt; }).deltaT;
    }
    if (steps)
    {
        *steps = n;
    }
    return t;
}

} // namespace sph::testing
