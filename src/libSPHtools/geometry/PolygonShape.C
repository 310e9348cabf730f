#include "geometry/PolygonShape.H"

// Boost 1.74's geometry headers pull in headers that Boost itself has since
// deprecated; without this each translation unit prints a #pragma message.
#ifndef BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#endif
// GCC 12 reports a -Wmaybe-uninitialized inside Boost 1.74's is_valid (a
// rescale factor that every path sets) once it is inlined into this file;
// the warning is placed at the Boost line, so it is silenced there only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#pragma GCC diagnostic pop

#include <cmath>
#include <stdexcept>

namespace sph
{

namespace bg = boost::geometry;

struct PolygonShape::Impl
{
    using Point = bg::model::d2::point_xy<double>;
    using Polygon = bg::model::polygon<Point>;
    Polygon polygon;
    double area = 0;
};


PolygonShape::PolygonShape(const std::vector<Vector>& points, double zMin, double zMax, int dimensions)
:
    zMin_(zMin),
    zMax_(zMax),
    dimensions_(checkedDimensions(dimensions, "PolygonShape")),
    tol_(0)
{
    const std::string name = "PolygonShape";
    std::vector<Vector> ring;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        const Vector q(points[i].x, points[i].y, 0);
        checkFinite(q, "point " + std::to_string(i), name);
        // Repeated consecutive vertices add nothing; dropping them here lets
        // the vertex count below mean distinct vertices.
        if (ring.empty() || q != ring.back())
        {
            ring.push_back(q);
        }
    }
    if (ring.size() > 1 && ring.front() == ring.back())
    {
        ring.pop_back();
    }
    if (ring.size() < 3)
    {
        throw std::invalid_argument
        (
            name + ": needs at least 3 distinct points, got " + std::to_string(ring.size())
        );
    }
    if (dimensions_ == 3)
    {
        if (!std::isfinite(zMin_) || !std::isfinite(zMax_) || zMin_ > zMax_)
        {
            throw std::invalid_argument
            (
                name + ": zMin = " + str(zMin_) + ", zMax = " + str(zMax_) + " (need finite zMin <= zMax)"
            );
        }
    }
    else
    {
        zMin_ = 0;
        zMax_ = 0;
    }

    auto impl = std::make_shared<Impl>();
    for (const Vector& q : ring)
    {
        bg::append(impl->polygon.outer(), Impl::Point(q.x, q.y));
        bounds_.add(q);
    }
    bounds_.min.z = zMin_;
    bounds_.max.z = zMax_;
    // Orientation and closure as Boost wants them (clockwise, closed), so
    // that callers may give the vertices either way round.
    bg::correct(impl->polygon);

    // Self-intersection first: a symmetric bow-tie also has zero area, and
    // "the edges cross" is the message that helps there.
    if (bg::intersects(impl->polygon))
    {
        throw std::invalid_argument(name + ": the outline intersects itself (edges cross)");
    }
    const double diag = mag(bounds_.span());
    impl->area = std::abs(bg::area(impl->polygon));
    if (!(impl->area > 1e-12 * diag * diag))
    {
        throw std::invalid_argument
        (
            name + ": area = " + str(impl->area) + " (points are collinear or coincide)"
        );
    }
    std::string reason;
    const bool valid = bg::is_valid(impl->polygon, reason);
    if (!valid)
    {
        throw std::invalid_argument(name + ": not a valid simple polygon: " + reason);
    }

    tol_ = relativeTolerance * diag;
    impl_ = std::move(impl);
}


PolygonShape::~PolygonShape() = default;


bool PolygonShape::inside(const Vector& p) const
{
    const Vector q(p.x, p.y, dimensions_ == 3 ? p.z : 0.0);
    if (!bounds_.contains(q, tol_))
    {
        return false;
    }
    const Impl::Point pt(q.x, q.y);
    // covered_by is the closed test (boundary included); the distance
    // fallback widens it by the tolerance for points a rounding error
    // outside an edge.
    return bg::covered_by(pt, impl_->polygon) || bg::distance(pt, impl_->polygon) <= tol_;
}


BoundBox PolygonShape::bounds() const
{
    return bounds_;
}


double PolygonShape::area() const
{
    return impl_->area;
}

} // namespace sph
