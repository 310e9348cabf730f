#include "geometry/BoxShape.H"

#include <stdexcept>

namespace sph
{

namespace
{
const char* const axisName[] = {"x", "y", "z"};
}


BoxShape::BoxShape(const Vector& min, const Vector& max, int dimensions)
:
    min_(min),
    max_(max),
    dimensions_(checkedDimensions(dimensions, "BoxShape")),
    tol_(0)
{
    if (dimensions_ == 2)
    {
        min_.z = 0;
        max_.z = 0;
    }
    checkFinite(min_, "min", "BoxShape");
    checkFinite(max_, "max", "BoxShape");
    for (int i = 0; i < dimensions_; ++i)
    {
        if (min_[i] > max_[i])
        {
            throw std::invalid_argument
            (
                std::string("BoxShape: min.") + axisName[i] + " = " + str(min_[i])
              + " is greater than max." + axisName[i] + " = " + str(max_[i])
            );
        }
    }
    tol_ = relativeTolerance * mag(max_ - min_);
}


bool BoxShape::inside(const Vector& p) const
{
    for (int i = 0; i < dimensions_; ++i)
    {
        if (p[i] < min_[i] - tol_ || p[i] > max_[i] + tol_)
        {
            return false;
        }
    }
    return true;
}


BoundBox BoxShape::bounds() const
{
    return BoundBox{min_, max_};
}

} // namespace sph
