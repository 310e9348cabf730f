#pragma once
// An axis-aligned box [min, max]; a rectangle in 2-D, where z is ignored.
#include "geometry/Shape.H"

namespace sph
{

class BoxShape : public Shape
{
public:
    // Throws std::invalid_argument when min exceeds max in a used component
    // (z is not used in 2-D) or a corner is not finite. min == max is
    // allowed: a flat box selects a plane or a line of lattice points.
    BoxShape(const Vector& min, const Vector& max, int dimensions);

    bool inside(const Vector& p) const override;
    BoundBox bounds() const override;
    int dimensions() const override { return dimensions_; }

    const Vector& min() const { return min_; }
    const Vector& max() const { return max_; }

private:
    Vector min_, max_;
    int dimensions_;
    double tol_;
};

} // namespace sph
