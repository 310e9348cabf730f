#pragma once
// Points inside every one of the shapes. Being an intersection of closed
// sets it is closed: a point on a shared face is inside.
#include "geometry/Shape.H"

namespace sph
{

class IntersectionShape : public Shape
{
public:
    // Throws std::invalid_argument for an empty list, a null shape or a mix
    // of 2-D and 3-D shapes. Shapes that do not overlap are accepted: the
    // result is empty and bounds() is invalid.
    explicit IntersectionShape(std::vector<ShapePtr> shapes);

    bool inside(const Vector& p) const override;
    // The overlap of the shapes' bounds (invalid when they do not overlap).
    BoundBox bounds() const override;
    int dimensions() const override { return dimensions_; }

    const std::vector<ShapePtr>& shapes() const { return shapes_; }

private:
    std::vector<ShapePtr> shapes_;
    int dimensions_;
};

} // namespace sph
