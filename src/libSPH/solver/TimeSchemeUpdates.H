#pragma once
// The per-particle updates of the time schemes, written once for the OpenMP
// loops (SPHSystem) and the CUDA kernels (backends/cuda). Fluid particles
// move with the rates; dynamic boundary particles keep their velocity
// (prescribed) and follow the continuity equation, never below rho0 (as
// DualSPHysics keeps them, so that walls do not draw fluid in); no-slip
// walls take the density their model extrapolates; the buffer particles of
// open boundaries move with their velocity and keep the density their
// extrapolation gave at the start of the step.
#include "NeighbourGrid.H"
#include "ParticleKind.H"

#include <cmath>

namespace sph
{

struct ParticleUpdate
{
    Vector x, u;
    double rho = 0;
};

// Symplectic predictor: half a step with the rates at n.
SPH_HD inline ParticleUpdate symplecticPredictor(int kind, bool dynamicWalls, double dt, const Vector& x,
                                                 const Vector& u, double rho, const Vector& ace, double arho,
                                                 const PeriodicBox& box)
{
    const bool fluid = isFluidKind(kind);
    dynamicWalls = dynamicWalls && isBoundaryKind(kind);
    const double half = 0.5 * dt;
    ParticleUpdate r;
    r.u = fluid ? u + half * ace : u;
    r.rho = (fluid || dynamicWalls) ? rho + half * arho : rho;
    r.x = box.wrap(x + half * u);
    return r;
}

// Symplectic corrector (DualSPHysics' form): v from the half-step rates, x
// with the mean velocity plus the shift (eq. 15), rho by the exact solution
// of a linear rate.
SPH_HD inline ParticleUpdate symplecticCorrector(int kind, bool dynamicWalls, double dt, double rho0,
                                                 const Vector& x, const Vector& u, double rho, double rhoHalf,
                                                 const Vector& ace, double arho, const Vector& shift,
                                                 const PeriodicBox& box)
{
    const bool fluid = isFluidKind(kind);
    dynamicWalls = dynamicWalls && isBoundaryKind(kind);
    ParticleUpdate r;
    if (fluid || dynamicWalls)
    {
        const double eps = -arho / rhoHalf * dt;
        r.rho = rho * (2 - eps) / (2 + eps);
        if (!fluid)
        {
            r.rho = r.rho > rho0 ? r.rho : rho0;
        }
    }
    else
    {
        r.rho = rhoHalf;
    }
    r.u = fluid ? u + dt * ace : u;
    r.x = box.wrap(x + (0.5 * dt) * (u + r.u) + shift);
    return r;
}

// Verlet (Monaghan 1994): leapfrog over two levels, or an Euler step that
// decouples them every verletCorrectorInterval steps; the shift as eq. 15.
SPH_HD inline ParticleUpdate verletUpdate(int kind, bool dynamicWalls, bool euler, double dt, double rho0,
                                          const Vector& x, const Vector& u, double rho, const Vector& uPrev,
                                          double rhoPrev, const Vector& ace, double arho, const Vector& shift,
                                          const PeriodicBox& box)
{
    const bool fluid = isFluidKind(kind);
    dynamicWalls = dynamicWalls && isBoundaryKind(kind);
    ParticleUpdate r;
    if (fluid)
    {
        r.u = (euler ? u : uPrev) + (euler ? dt : 2 * dt) * ace;
        r.x = box.wrap(x + dt * u + (0.5 * dt * dt) * ace + shift);
    }
    else
    {
        r.u = u;
        r.x = box.wrap(x + dt * u);
    }
    if (fluid || dynamicWalls)
    {
        r.rho = (euler ? rho : rhoPrev) + (euler ? dt : 2 * dt) * arho;
        if (!fluid)
        {
            r.rho = r.rho > rho0 ? r.rho : rho0;
        }
    }
    else
    {
        r.rho = rho;
    }
    return r;
}

// How often Verlet takes its Euler step. The leapfrog is unstable for
// viscous diffusion (Richardson's scheme): its parasitic mode grows by
// q + sqrt(1 + q^2) a step, q = dt / viscousLimit (the fastest viscous
// mode's decay over the step, about 1 at the limit), and an Euler step
// leaves q^2 of it. So the interval is verletCorrectorInterval, or shorter,
// the most steps over which that growth stays within what one Euler step
// removes. Without laminar viscosity (viscousLimit 0) it is the interval.
// Calibrated on the two-phase Poiseuille case (doc/sphSchemes.md).
inline int verletEulerInterval(int interval, double dt, double viscousLimit)
{
    if (!(viscousLimit > 0) || !(dt > 0))
    {
        return interval;
    }
    const double q = dt / viscousLimit;
    const double growth = std::log(q + std::sqrt(1 + q * q));
    const double steps = std::floor(-2 * std::log(q) / growth);
    return steps < 1 ? 1 : (steps < interval ? static_cast<int>(steps) : interval);
}

// A state the run must stop on: not finite, a non-positive density, or a
// position outside the box it may reach along the non-periodic axes.
SPH_HD inline bool isBadState(const Vector& x, const Vector& u, double rho, const PeriodicBox& box,
                              const Vector& allowedMin, const Vector& allowedMax)
{
    bool ok = std::isfinite(rho) && rho > 0;
    for (int a = 0; a < 3 && ok; ++a)
    {
        ok = std::isfinite(x[a]) && std::isfinite(u[a]);
        if (ok && !box.periodic[a])
        {
            ok = x[a] >= allowedMin[a] && x[a] <= allowedMax[a];
        }
    }
    return !ok;
}

// Monaghan's force and acoustic limits of one fluid particle (as
// DualSPHysics takes them): sqrt(h/|a|) and h/(c + sigma).
struct StepLimits
{
    double force;
    double acoustic;
};

SPH_HD inline StepLimits particleStepLimits(double h, const Vector& ace, double c, double sigma)
{
    const double a = mag(ace);
    return {a > 0 ? std::sqrt(h / a) : 1.7976931348623157e308, h / (c + sigma)};
}

} // namespace sph
