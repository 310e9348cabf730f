#pragma once
// A finite cylinder of the given radius around the segment point1-point2,
// with flat end caps.
//
// In 2-D (z ignored) the same definition, points within radius of the axis
// and between the two end planes, gives the rectangle swept by the segment
// with half-width radius, in any direction: a slab with square ends, not a
// capsule. A 2-D "cylinder" whose axis is along z, i.e. a circle, is a
// SphereShape in 2-D; here point1 and point2 must differ in x or y.
#include "geometry/Shape.H"

namespace sph
{

class CylinderShape : public Shape
{
public:
    // Throws std::invalid_argument for radius <= 0, coincident axis points
    // (in x-y for 2-D) or non-finite points.
    CylinderShape(const Vector& point1, const Vector& point2, double radius, int dimensions = 3);

    bool inside(const Vector& p) const override;
    BoundBox bounds() const override;
    int dimensions() const override { return dimensions_; }

    const Vector& point1() const { return p1_; }
    const Vector& point2() const { return p2_; }
    double radius() const { return radius_; }

private:
    Vector p1_, p2_;
    double radius_;
    int dimensions_;
    // Unit axis from p1_ to p2_ and the axis length.
    Vector axis_;
    double length_;
    double tol_;
};

} // namespace sph
