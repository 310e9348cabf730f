#pragma once
// A simple polygon in the x-y plane, extruded over [zMin, zMax] in 3-D.
// Concave polygons (L-shapes, junctions) are fine; holes are not supported.
// The point-in-polygon test and the validity checks are Boost.Geometry's,
// kept out of this header so that users do not compile Boost.
#include "geometry/Shape.H"

namespace sph
{

class PolygonShape : public Shape
{
public:
    // points: the vertices in order, either orientation, z ignored; a last
    // point equal to the first is dropped (the ring is closed anyway).
    // zMin, zMax are ignored in 2-D.
    // Throws std::invalid_argument for fewer than 3 distinct vertices, a
    // self-intersecting outline, zero area, non-finite values or
    // zMin > zMax in 3-D.
    PolygonShape(const std::vector<Vector>& points, double zMin, double zMax, int dimensions);
    ~PolygonShape() override;

    bool inside(const Vector& p) const override;
    BoundBox bounds() const override;
    int dimensions() const override { return dimensions_; }

    // |area| of the outline.
    double area() const;

private:
    struct Impl;
    std::shared_ptr<const Impl> impl_;
    double zMin_, zMax_;
    int dimensions_;
    BoundBox bounds_;
    double tol_;
};

} // namespace sph
