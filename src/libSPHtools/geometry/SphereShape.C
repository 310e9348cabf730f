#include "geometry/SphereShape.H"

#include <cmath>
#include <stdexcept>

namespace sph
{

SphereShape::SphereShape(const Vector& centre, double radius, int dimensions)
:
    centre_(centre),
    radius_(radius),
    dimensions_(checkedDimensions(dimensions, "SphereShape")),
    tol_(relativeTolerance * radius)
{
    if (dimensions_ == 2)
    {
        centre_.z = 0;
    }
    checkFinite(centre_, "centre", "SphereShape");
    if (!(radius_ > 0) || !std::isfinite(radius_))
    {
        throw std::invalid_argument("SphereShape: radius = " + str(radius_) + " (must be positive)");
    }
}


bool SphereShape::inside(const Vector& p) const
{
    Vector d = p - centre_;
    if (dimensions_ == 2)
    {
        d.z = 0;
    }
    const double r = radius_ + tol_;
    return magSqr(d) <= r * r;
}


BoundBox SphereShape::bounds() const
{
    Vector ext(radius_, radius_, dimensions_ == 3 ? radius_ : 0.0);
    return BoundBox{centre_ - ext, centre_ + ext};
}

} // namespace sph
