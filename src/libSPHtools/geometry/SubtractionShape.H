#pragma once
// Points inside base and inside none of the subtracted shapes.
//
// Boundary rule: a point on the boundary of a subtracted shape is removed,
// i.e. the subtracted shapes are taken as the closed sets that inside()
// describes, the same sets a generator fills. So for a wall made as
// "wall box minus fluid box" and fluid made from the same fluid box, every
// lattice point of the wall box ends up in exactly one of them: points on
// the fluid box's faces are fluid, and the wall gets exactly the layers
// outside it, with no particle duplicated and none missing. (Keeping the
// points on the subtracted boundary, "not strictly inside", would put them
// in both.) The result is therefore not closed on the subtracted faces; a
// wall whose first layer should sit on the fluid face needs a fluid box
// that stops one spacing short of it.
#include "geometry/Shape.H"

namespace sph
{

class SubtractionShape : public Shape
{
public:
    // subtracted may be empty (the result is base). Throws
    // std::invalid_argument for a null shape or a mix of 2-D and 3-D shapes.
    SubtractionShape(ShapePtr base, std::vector<ShapePtr> subtracted);

    bool inside(const Vector& p) const override;
    // base's bounds: a safe enclosure, not shrunk by the subtraction.
    BoundBox bounds() const override;
    int dimensions() const override { return dimensions_; }

    const ShapePtr& base() const { return base_; }
    const std::vector<ShapePtr>& subtracted() const { return subtracted_; }

private:
    ShapePtr base_;
    std::vector<ShapePtr> subtracted_;
    int dimensions_;
};

} // namespace sph
