#pragma once
// A hydrostatic background taken out of the pressure the momentum equation
// sees (not in the paper; doc/sphSchemes.md, backgroundPressure). Why: the
// pressure term sum m_j (p_i + p_j)/(rho_i rho_j) grad W (eqs. 8 and 12)
// carries, besides the gradient, a force proportional to the pressure level
// itself that pulls the particles back to their arrangement; under a level
// of a few per cent of B it holds rows of particles together against the
// shear (tutorials/twoPhase/shearWave, doc/validation.md). With
//     p_b(x) = level + rhoRef g . (x - origin)
// split off, -grad p / rho = -grad (p - p_b) / rho - (rhoRef / rho) g: the
// pair terms see p - p_b, and each fluid particle gets -(rhoRef / rho_i) g
// besides g. Exact in the continuum; it changes only the zeroth-order
// (arrangement) part of the SPH pressure force, which then scales with the
// departure from the background instead of the whole pressure.
#include "Vector.H"

namespace sph
{

struct BackgroundPressure
{
    double level = 0;    // p_b at origin [Pa]
    double rhoRef = 0;   // density of the hydrostatic part [kg/m^3]
    Vector origin;
    Vector g;            // gravity (constant/g)
};

// p_b at x.
SPH_HD inline double backgroundPressureAt(const BackgroundPressure& b, const Vector& x)
{
    return b.level + b.rhoRef * dot(b.g, x - b.origin);
}

// -grad p_b / rho_i: what the split-off background adds to a fluid particle's acceleration.
SPH_HD inline Vector backgroundPressureAcceleration(const BackgroundPressure& b, double rhoi)
{
    return (-b.rhoRef / rhoi) * b.g;
}

} // namespace sph
