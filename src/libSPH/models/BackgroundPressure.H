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
//
// Optionally in two layers: below the point lowerStart (further along g)
// the background continues with rhoLower, so that two fluids at rest, one
// over the other, can have their whole hydrostatic field split off (one
// rhoRef leaves rho_upper - rhoRef or rhoRef - rho_lower times g times the
// depth, and its sign: under tension the particles clump).
#include "Vector.H"

namespace sph
{

struct BackgroundPressure
{
    double level = 0;    // p_b at origin [Pa]
    double rhoRef = 0;   // density of the hydrostatic part [kg/m^3]
    Vector origin;
    Vector g;            // gravity (constant/g)
    bool layered = false;    // a second, lower layer
    double rhoLower = 0;     // its density [kg/m^3]
    Vector lowerStart;       // a point on its top
};

// g . (x - origin): how far below the origin x lies, times |g|.
SPH_HD inline double backgroundDepth(const BackgroundPressure& b, const Vector& x)
{
    return dot(b.g, x - b.origin);
}

// Whether x lies in the lower layer.
SPH_HD inline bool inLowerBackgroundLayer(const BackgroundPressure& b, const Vector& x)
{
    return b.layered && backgroundDepth(b, x) > backgroundDepth(b, b.lowerStart);
}

// p_b at x: level + rhoRef g.(x - origin), and below lowerStart continued with rhoLower.
SPH_HD inline double backgroundPressureAt(const BackgroundPressure& b, const Vector& x)
{
    const double d = backgroundDepth(b, x);
    if (inLowerBackgroundLayer(b, x))
    {
        const double top = backgroundDepth(b, b.lowerStart);
        return b.level + b.rhoRef * top + b.rhoLower * (d - top);
    }
    return b.level + b.rhoRef * d;
}

// -grad p_b / rho_i at x: what the split-off background adds to a fluid particle's acceleration.
SPH_HD inline Vector backgroundPressureAcceleration(const BackgroundPressure& b, const Vector& x, double rhoi)
{
    return (-(inLowerBackgroundLayer(b, x) ? b.rhoLower : b.rhoRef) / rhoi) * b.g;
}

} // namespace sph
