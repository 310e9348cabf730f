#pragma once
// What the short solver runs of tests/solver share: running a system for a
// while at maxCo 0.2, and the largest fluid speed.
#include "ParticleKind.H"
#include "SPHSystem.H"
#include "TaitEquationOfState.H"

#include <algorithm>
#include <cmath>
#include <random>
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

// 20 x 20 fluid particles of two phases (phase 1 in the lower half) at
// spacing 0.05 in the unit periodic box, moved off the lattice by up to
// 0.2 jitter spacings, with random velocities (|u_x|, |u_y| < 0.2 m/s) and
// densities within 0.2 % of rho0: a disordered state for the conservation
// and agreement tests.
inline ParticleFields disorderedTwoPhaseBox(const SolverSettings& s, unsigned seed, double jitter, double h)
{
    const double dp = 0.05;
    ParticleFields f;
    f.phaseNames = s.phaseNames;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 20; ++i)
        {
            const int ph = j < 10 ? 1 : 0;
            const Vector x((i + 0.5 + jitter * u(rng)) * dp, (j + 0.5 + jitter * u(rng)) * dp, 0);
            f.append(x, Vector(u(rng), u(rng), 0), s.phases[ph].rho0 * (1 + 0.01 * u(rng)), 0,
                     s.phases[ph].rho0 * dp * dp, h, ph, 0);
        }
    return f;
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
        t += sys.step(++n, t, limits, [](double dt) { return dt; }).deltaT;
    }
    if (steps)
    {
        *steps = n;
    }
    return t;
}

} // namespace sph::testing
