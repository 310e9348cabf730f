#include "geometry/UnionShape.H"

namespace sph
{

UnionShape::UnionShape(std::vector<ShapePtr> shapes)
:
    shapes_(std::move(shapes)),
    dimensions_(commonDimensions(shapes_, "UnionShape"))
{}


bool UnionShape::inside(const Vector& p) const
{
    for (const auto& s : shapes_)
    {
        if (s->inside(p))
        {
            return true;
        }
    }
    return false;
}


BoundBox UnionShape::bounds() const
{
    BoundBox b;
    for (const auto& s : shapes_)
    {
        b = BoundBox::united(b, s->bounds());
    }
    return b;
}

} // namespace sph
