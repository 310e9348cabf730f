#pragma once
// The buffer of an open boundary (OpenBoundaryZone) as a shape, so that
// sphParticles fills it on the case's lattice like any other region, with
// the same overlap checks: the slab 0 < d <= depth behind the boundary
// plane, across the section.
#include "OpenBoundaryZone.H"
#include "geometry/Shape.H"

namespace sph
{

class BufferZoneShape final : public Shape
{
public:
    BufferZoneShape(const OpenBoundaryZone& zone, double dp) : zone_(zone), tolerance_(1e-6 * dp) {}

    bool inside(const Vector& p) const override
    {
        // Points on the plane (d = 0) belong to the fluid side; the far face is in.
        const double d = zone_.distance(p);
        return d > tolerance_ && d <= zone_.depth + tolerance_ && zone_.acrossSection(p, tolerance_);
    }

    BoundBox bounds() const override
    {
        BoundBox b;
        for (const double a : {-zone_.halfWidth1, zone_.halfWidth1})
        {
            for (const double c : {-zone_.halfWidth2, zone_.halfWidth2})
            {
                for (const double d : {0.0, zone_.depth})
                {
                    Vector x = zone_.origin + a * zone_.tangent1 + c * zone_.tangent2 + d * zone_.normal;
                    if (zone_.dimensions == 2)
                    {
                        x.z = 0;
                    }
                    b.add(x);
                }
            }
        }
        return b;
    }

    int dimensions() const override { return zone_.dimensions; }

private:
    OpenBoundaryZone zone_;
    double tolerance_;
};

} // namespace sph
