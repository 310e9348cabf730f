#pragma once
// One open boundary (inlet or outlet) as geometry: a plane section of the
// fluid domain's boundary and the buffer of particles behind it. The buffer
// is the slab 0 < d <= depth along the outward normal n (from the fluid
// into the buffer), across the section |t . (x - origin)| <= halfWidth.
// Written for host and device: the classification of a particle and the
// mirror point its buffer state is extrapolated from.
#include "Vector.H"
#include "hostDevice.H"

namespace sph
{

enum class OpenBoundaryType : int { inlet = 0, outlet = 1 };

struct OpenBoundaryZone
{
    OpenBoundaryType type = OpenBoundaryType::inlet;
    Vector origin;        // centre of the section, on the boundary plane
    Vector normal;        // unit, outward from the fluid into the buffer
    Vector tangent1;      // unit, across the section
    Vector tangent2;      // unit, the second direction across (3-D)
    double halfWidth1 = 0;
    double halfWidth2 = 0;  // 3-D only
    double depth = 0;       // buffer thickness (layers * dp)
    int dimensions = 2;
    int phase = 0;          // the phase of the particles the buffer creates
    // Outlet: the prescribed pressure at the origin, plus rho0 g.(x - origin)
    // of each particle's phase when hydrostatic; or, with
    // extrapolatePressure, the fluid's pressure as at an inlet.
    double pressure = 0;
    bool hydrostatic = false;
    bool extrapolatePressure = false;
    // Inlet: the prescribed velocity ramps up linearly over rampTime (0: none).
    double rampTime = 0;

    // Signed distance along the outward normal: > 0 in the buffer.
    SPH_HD double distance(const Vector& x) const { return dot(normal, x - origin); }

    // Within the section (laterally), with a tolerance for particles on its edge.
    SPH_HD bool acrossSection(const Vector& x, double tolerance) const
    {
        const Vector r = x - origin;
        const double a = dot(tangent1, r);
        if (a < -halfWidth1 - tolerance || a > halfWidth1 + tolerance)
        {
            return false;
        }
        if (dimensions == 3)
        {
            const double b = dot(tangent2, r);
            return b >= -halfWidth2 - tolerance && b <= halfWidth2 + tolerance;
        }
        return true;
    }

    // In the buffer slab (0 < d <= depth), across the section.
    SPH_HD bool inBuffer(const Vector& x, double tolerance) const
    {
        const double d = distance(x);
        return d > 0 && d <= depth + tolerance && acrossSection(x, tolerance);
    }

    // The point in the fluid that mirrors x across the boundary plane.
    SPH_HD Vector mirror(const Vector& x) const { return x - (2 * distance(x)) * normal; }

    // The inlet velocity's factor at time t (ramp from rest).
    SPH_HD double ramp(double t) const { return rampTime > 0 && t < rampTime ? t / rampTime : 1.0; }
};

} // namespace sph
