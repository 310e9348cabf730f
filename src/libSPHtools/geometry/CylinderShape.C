#include "geometry/CylinderShape.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph
{

CylinderShape::CylinderShape(const Vector& point1, const Vector& point2, double radius, int dimensions)
:
    p1_(point1),
    p2_(point2),
    radius_(radius),
    dimensions_(checkedDimensions(dimensions, "CylinderShape")),
    axis_(),
    length_(0),
    tol_(0)
{
    if (dimensions_ == 2)
    {
        p1_.z = 0;
        p2_.z = 0;
    }
    checkFinite(p1_, "point1", "CylinderShape");
    checkFinite(p2_, "point2", "CylinderShape");
    if (!(radius_ > 0) || !std::isfinite(radius_))
    {
        throw std::invalid_argument("CylinderShape: radius = " + str(radius_) + " (must be positive)");
    }
    length_ = mag(p2_ - p1_);
    if (!(length_ > 0))
    {
        throw std::invalid_argument
        (
            "CylinderShape: point1 = " + str(p1_) + " and point2 = " + str(p2_) + " coincide"
          + (dimensions_ == 2 ? std::string(" in the x-y plane (a 2-D circle is a SphereShape)") : std::string())
        );
    }
    axis_ = (p2_ - p1_) / length_;
    tol_ = relativeTolerance * std::sqrt(length_ * length_ + 4 * radius_ * radius_);
}


bool CylinderShape::inside(const Vector& p) const
{
    Vector d = p - p1_;
    if (dimensions_ == 2)
    {
        d.z = 0;
    }
    const double s = dot(d, axis_);
    if (s < -tol_ || s > length_ + tol_)
    {
        return false;
    }
    const double r = radius_ + tol_;
    return magSqr(d - s * axis_) <= r * r;
}


BoundBox CylinderShape::bounds() const
{
    // The end discs reach radius*sqrt(1 - axis_i^2) beyond the axis points
    // along axis i: exact for the cylinder, and for the 2-D slab the corners
    // reach radius*|normal_i| = the same value.
    BoundBox b;
    b.add(p1_);
    b.add(p2_);
    for (int i = 0; i < dimensions_; ++i)
    {
        const double ext = radius_ * std::sqrt(std::max(0.0, 1 - axis_[i] * axis_[i]));
        b.min[i] -= ext;
        b.max[i] += ext;
    }
    return b;
}

} // namespace sph
