#pragma once
// Points inside any of the shapes.
#include "geometry/Shape.H"

namespace sph
{

class UnionShape : public Shape
{
public:
    // Throws std::invalid_argument for an empty list, a null shape or a mix
    // of 2-D and 3-D shapes.
    explicit UnionShape(std::vector<ShapePtr> shapes);

    bool inside(const Vector& p) const override;
    BoundBox bounds() const override;
    int dimensions() const override { return dimensions_; }

    const std::vector<ShapePtr>& shapes() const { return shapes_; }

private:
    std::vector<ShapePtr> shapes_;
    int dimensions_;
};

} // namespace sph
