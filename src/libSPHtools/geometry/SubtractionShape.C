#include "geometry/SubtractionShape.H"

#include <stdexcept>

namespace sph
{

namespace
{

// Base first, so that commonDimensions' "shape i" is subtracted shape i-1;
// null entries are reported here with the names the caller used.
std::vector<ShapePtr> allShapes(const ShapePtr& base, const std::vector<ShapePtr>& subtracted)
{
    if (!base)
    {
        throw std::invalid_argument("SubtractionShape: base is null");
    }
    for (std::size_t i = 0; i < subtracted.size(); ++i)
    {
        if (!subtracted[i])
        {
            throw std::invalid_argument("SubtractionShape: subtracted shape " + std::to_string(i) + " is null");
        }
    }
    std::vector<ShapePtr> all{base};
    all.insert(all.end(), subtracted.begin(), subtracted.end());
    return all;
}

} // namespace


SubtractionShape::SubtractionShape(ShapePtr base, std::vector<ShapePtr> subtracted)
:
    base_(std::move(base)),
    subtracted_(std::move(subtracted)),
    dimensions_(commonDimensions(allShapes(base_, subtracted_), "SubtractionShape"))
{}


bool SubtractionShape::inside(const Vector& p) const
{
    if (!base_->inside(p))
    {
        return false;
    }
    for (const auto& s : subtracted_)
    {
        if (s->inside(p))
        {
            return false;
        }
    }
    return true;
}


BoundBox SubtractionShape::bounds() const
{
    return base_->bounds();
}

} // namespace sph
