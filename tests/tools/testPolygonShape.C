// PolygonShape: concave outlines, the closed-set rule on edges and vertices,
// extrusion in 3-D and the rejection of bad outlines.
#include "geometry/PolygonShape.H"

#include <gmock/gmock.h>
#include "invalidArgument.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

using namespace sph;
using ::testing::HasSubstr;

namespace
{


// An L: [0,2]x[0,2] without the notch (1,2]x(1,2], counter-clockwise.
std::vector<Vector> lShape()
{
    return {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
}

// A channel y in [0,1], x in [0,4], with a branch of horizontal width 1
// leaving its top wall at 45 degrees up to the right, to y = 2: the concave
// outline of a T-junction-like domain.
std::vector<Vector> junction()
{
    return
    {
        {0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {2.5, 1, 0},
        {3.5, 2, 0}, {2.5, 2, 0}, {1.5, 1, 0}, {0, 1, 0}
    };
}

} // namespace


TEST(PolygonShape, LShapeInsideOutside)
{
    const PolygonShape l(lShape(), 0, 0, 2);
    EXPECT_EQ(l.dimensions(), 2);
    EXPECT_DOUBLE_EQ(l.area(), 3.0);
    EXPECT_TRUE(l.inside(Vector(0.5, 0.5, 0)));
    EXPECT_TRUE(l.inside(Vector(1.5, 0.5, 0)));
    EXPECT_TRUE(l.inside(Vector(0.5, 1.5, 0)));
    EXPECT_FALSE(l.inside(Vector(1.5, 1.5, 0)));     // the notch
    EXPECT_FALSE(l.inside(Vector(2.5, 0.5, 0)));
    EXPECT_FALSE(l.inside(Vector(-0.1, 0.5, 0)));
    EXPECT_FALSE(l.inside(Vector(2, 2, 0)));         // bounds corner, outside
    EXPECT_TRUE(l.inside(Vector(0.5, 0.5, 42)));     // z ignored in 2-D
}

TEST(PolygonShape, LShapeEdgesAndVerticesAreInside)
{
    const PolygonShape l(lShape(), 0, 0, 2);
    for (const Vector& v : lShape())
    {
        EXPECT_TRUE(l.inside(v)) << v.x << " " << v.y;
    }
    EXPECT_TRUE(l.inside(Vector(1, 1, 0)));          // re-entrant vertex
    EXPECT_TRUE(l.inside(Vector(1.5, 1, 0)));        // edge of the notch
    EXPECT_TRUE(l.inside(Vector(1, 1.5, 0)));        // edge of the notch
    EXPECT_TRUE(l.inside(Vector(0, 1.3, 0)));        // outer edge
    EXPECT_TRUE(l.inside(Vector(1.5, 1 + 1e-12, 0))); // within tolerance
    EXPECT_FALSE(l.inside(Vector(1.5, 1 + 1e-7, 0))); // beyond it, into the notch
    EXPECT_FALSE(l.inside(Vector(1 + 1e-7, 1.5, 0)));
}

TEST(PolygonShape, OrientationAndClosureDoNotMatter)
{
    std::vector<Vector> cw = lShape();
    std::reverse(cw.begin(), cw.end());
    std::vector<Vector> closed = lShape();
    closed.push_back(closed.front());
    const PolygonShape a(lShape(), 0, 0, 2), b(cw, 0, 0, 2), c(closed, 0, 0, 2);
    EXPECT_DOUBLE_EQ(b.area(), 3.0);
    EXPECT_DOUBLE_EQ(c.area(), 3.0);
    for (double x = -0.25; x <= 2.25; x += 0.25)
    {
        for (double y = -0.25; y <= 2.25; y += 0.25)
        {
            const Vector p(x, y, 0);
            EXPECT_EQ(a.inside(p), b.inside(p)) << x << " " << y;
            EXPECT_EQ(a.inside(p), c.inside(p)) << x << " " << y;
        }
    }
}

TEST(PolygonShape, LShapeLatticeCount)
{
    // 21 x 21 lattice points of spacing 0.1 over [0,2]^2, coordinates
    // accumulated with rounding errors; the notch (1,2]x(1,2] holds 10 x 10
    // of them, everything else (edges included) is in: 441 - 100.
    const PolygonShape l(lShape(), 0, 0, 2);
    int count = 0;
    double x = 0;
    for (int i = 0; i <= 20; ++i, x += 0.1)
    {
        double y = 0;
        for (int j = 0; j <= 20; ++j, y += 0.1)
        {
            count += l.inside(Vector(x, y, 0));
        }
    }
    EXPECT_EQ(count, 341);
}

TEST(PolygonShape, FortyFiveDegreeJunction)
{
    const PolygonShape j(junction(), 0, 0, 2);
    EXPECT_DOUBLE_EQ(j.area(), 5.0);                 // channel 4 + parallelogram 1
    EXPECT_TRUE(j.inside(Vector(1, 0.5, 0)));        // channel
    EXPECT_TRUE(j.inside(Vector(3.9, 0.9, 0)));
    EXPECT_TRUE(j.inside(Vector(2.5, 1.5, 0)));      // branch centre line
    EXPECT_TRUE(j.inside(Vector(2.0, 1.0, 0)));      // branch mouth: interior
    EXPECT_TRUE(j.inside(Vector(2.0, 1.5, 0)));      // on the left 45-degree wall
    EXPECT_TRUE(j.inside(Vector(3.0, 1.5, 0)));      // on the right 45-degree wall
    EXPECT_FALSE(j.inside(Vector(1.9, 1.5, 0)));     // left of the branch
    EXPECT_FALSE(j.inside(Vector(3.1, 1.5, 0)));     // right of the branch
    EXPECT_FALSE(j.inside(Vector(1.0, 1.5, 0)));
    EXPECT_FALSE(j.inside(Vector(3.7, 1.5, 0)));
    EXPECT_TRUE(j.inside(Vector(1.5, 1, 0)));        // re-entrant corners
    EXPECT_TRUE(j.inside(Vector(2.5, 1, 0)));
    EXPECT_TRUE(j.inside(Vector(1.0, 1.0, 0)));      // top channel wall
    EXPECT_FALSE(j.inside(Vector(1.0, 1.0 + 1e-6, 0)));
    EXPECT_TRUE(j.inside(Vector(3.0, 2.0, 0)));      // branch outlet
    EXPECT_FALSE(j.inside(Vector(3.0, 2.0001, 0)));
    // Just off the slanted wall, along its normal (-1,1)/sqrt(2).
    const double d = 1e-6 / std::sqrt(2.0);
    EXPECT_FALSE(j.inside(Vector(2.0 - d, 1.5 + d, 0)));
    EXPECT_TRUE(j.inside(Vector(2.0 + d, 1.5 - d, 0)));

    const BoundBox b = j.bounds();
    EXPECT_EQ(b.min, Vector(0, 0, 0));
    EXPECT_EQ(b.max, Vector(4, 2, 0));
}

TEST(PolygonShape, ExtrudedIn3D)
{
    const PolygonShape l(lShape(), -1, 0.5, 3);
    EXPECT_EQ(l.dimensions(), 3);
    EXPECT_TRUE(l.inside(Vector(0.5, 0.5, 0)));
    EXPECT_TRUE(l.inside(Vector(0.5, 0.5, 0.5)));    // top face
    EXPECT_TRUE(l.inside(Vector(0.5, 0.5, -1)));     // bottom face
    EXPECT_TRUE(l.inside(Vector(1, 1, 0.5)));        // re-entrant edge on the top face
    EXPECT_FALSE(l.inside(Vector(0.5, 0.5, 0.6)));
    EXPECT_FALSE(l.inside(Vector(0.5, 0.5, -1.1)));
    EXPECT_FALSE(l.inside(Vector(1.5, 1.5, 0)));
    const BoundBox b = l.bounds();
    EXPECT_EQ(b.min, Vector(0, 0, -1));
    EXPECT_EQ(b.max, Vector(2, 2, 0.5));
}

TEST(PolygonShape, TwoDBoundsAreInThePlane)
{
    const PolygonShape l(lShape(), -1, 5, 2);
    const BoundBox b = l.bounds();
    EXPECT_EQ(b.min, Vector(0, 0, 0));
    EXPECT_EQ(b.max, Vector(2, 2, 0));
}

TEST(PolygonShape, TooFewPoints)
{
    EXPECT_THAT(invalidArgument([] { PolygonShape({{0, 0, 0}, {1, 0, 0}}, 0, 0, 2); }),
                HasSubstr("needs at least 3 distinct points, got 2"));
    // A closed ring of two distinct points is still two points.
    EXPECT_THAT(invalidArgument([] { PolygonShape({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}, 0, 0, 2); }),
                HasSubstr("got 2"));
    EXPECT_THAT(invalidArgument([] { PolygonShape({}, 0, 0, 2); }), HasSubstr("got 0"));
}

TEST(PolygonShape, SelfIntersectingRejected)
{
    // Bow-ties: symmetric (zero signed area) and not.
    EXPECT_THAT(invalidArgument([] { PolygonShape({{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}, 0, 0, 2); }),
                HasSubstr("intersects itself"));
    EXPECT_THAT(invalidArgument([] { PolygonShape({{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 1, 0}}, 0, 0, 2); }),
                HasSubstr("intersects itself"));
    // A star drawn in one stroke.
    std::vector<Vector> star;
    for (int k = 0; k < 5; ++k)
    {
        const double a = 2 * M_PI * (2 * k) / 5;
        star.emplace_back(std::cos(a), std::sin(a), 0);
    }
    EXPECT_THAT(invalidArgument([&] { PolygonShape(star, 0, 0, 2); }), HasSubstr("intersects itself"));
}

TEST(PolygonShape, ZeroAreaRejected)
{
    EXPECT_THAT(invalidArgument([] { PolygonShape({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 0, 0, 2); }),
                HasSubstr("area = 0"));
}

TEST(PolygonShape, OtherInvalidArguments)
{
    EXPECT_THAT(invalidArgument([] { PolygonShape(lShape(), 1, 0, 3); }),
                HasSubstr("zMin = 1, zMax = 0"));
    EXPECT_THAT(invalidArgument([] { PolygonShape({{0, 0, 0}, {1, std::nan(""), 0}, {0, 1, 0}}, 0, 0, 2); }),
                HasSubstr("point 1"));
    EXPECT_THAT(invalidArgument([] { PolygonShape(lShape(), 0, 1, 5); }), HasSubstr("dimensions = 5"));
    // zMin > zMax does not matter in 2-D.
    EXPECT_NO_THROW(PolygonShape(lShape(), 1, 0, 2));
}
