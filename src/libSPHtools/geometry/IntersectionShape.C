#include "geometry/IntersectionShape.H"

namespace sph
{

IntersectionShape::IntersectionShape(std::vector<ShapePtr> shapes)
:
    shapes_(std::move(shapes)),
    dimensions_(commonDimensions(shapes_, "IntersectionShape"))
{}


bool IntersectionShape::inside(const Vector& p) const
{
    for (const auto& s : shapes_)
    {
        if (!s->inside(p))
        {
            return false;
        }
    }
    return true;
}


BoundBox IntersectionShape::bounds() const
{
    BoundBox b = shapes_.front()->bounds();
    for (std::size_t i = 1; i < shapes_.size(); ++i)
    {
        b = BoundBox::intersected(b, shapes_[i]->bounds());
    }
    return b;
}

} // namespace sph
