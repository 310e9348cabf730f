// BoxShape, SphereShape, CylinderShape: inside/outside, the closed-set rule
// on faces, edges and vertices, bounds, and constructor checks.
#include "geometry/BoxShape.H"
#include "geometry/CylinderShape.H"
#include "geometry/SphereShape.H"

#include <gmock/gmock.h>
#include "invalidArgument.H"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

using namespace sph;
using ::testing::HasSubstr;

namespace
{


void expectVectorNear(const Vector& a, const Vector& b, double tol)
{
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

} // namespace


// BoundBox -------------------------------------------------------------------

TEST(BoundBox, DefaultIsEmptyAndGrows)
{
    BoundBox b;
    EXPECT_FALSE(b.valid());
    b.add(Vector(1, 2, 3));
    EXPECT_TRUE(b.valid());
    b.add(Vector(-1, 5, 3));
    EXPECT_EQ(b.min, Vector(-1, 2, 3));
    EXPECT_EQ(b.max, Vector(1, 5, 3));
    EXPECT_EQ(b.span(), Vector(2, 3, 0));
    EXPECT_EQ(b.centre(), Vector(0, 3.5, 3));
    EXPECT_TRUE(b.contains(Vector(1, 5, 3)));
    EXPECT_FALSE(b.contains(Vector(1.1, 5, 3)));
    EXPECT_TRUE(b.contains(Vector(1.1, 5, 3), 0.2));
}

TEST(BoundBox, UnitedAndIntersected)
{
    const BoundBox a{Vector(0, 0, 0), Vector(2, 2, 2)};
    const BoundBox b{Vector(1, 1, 1), Vector(3, 3, 3)};
    const BoundBox u = BoundBox::united(a, b);
    EXPECT_EQ(u.min, Vector(0, 0, 0));
    EXPECT_EQ(u.max, Vector(3, 3, 3));
    const BoundBox i = BoundBox::intersected(a, b);
    EXPECT_EQ(i.min, Vector(1, 1, 1));
    EXPECT_EQ(i.max, Vector(2, 2, 2));
    const BoundBox far{Vector(5, 5, 5), Vector(6, 6, 6)};
    EXPECT_FALSE(BoundBox::intersected(a, far).valid());
    EXPECT_EQ(BoundBox::united(BoundBox{}, a).max, a.max);
}


// BoxShape -------------------------------------------------------------------

TEST(BoxShape, InsideOutside3D)
{
    const BoxShape box(Vector(0, 0, 0), Vector(1, 2, 3), 3);
    EXPECT_EQ(box.dimensions(), 3);
    EXPECT_TRUE(box.inside(Vector(0.5, 1, 1.5)));
    EXPECT_FALSE(box.inside(Vector(-0.5, 1, 1.5)));
    EXPECT_FALSE(box.inside(Vector(0.5, 2.5, 1.5)));
    EXPECT_FALSE(box.inside(Vector(0.5, 1, 3.5)));
    EXPECT_FALSE(box.inside(Vector(0.5, 1, -0.01)));
}

TEST(BoxShape, FacesEdgesVerticesAreInside)
{
    const BoxShape box(Vector(0, 0, 0), Vector(1, 2, 3), 3);
    EXPECT_TRUE(box.inside(Vector(1, 1, 1)));     // face x = max
    EXPECT_TRUE(box.inside(Vector(0.5, 0, 1)));   // face y = min
    EXPECT_TRUE(box.inside(Vector(1, 2, 1.5)));   // edge
    EXPECT_TRUE(box.inside(Vector(0, 0, 0)));     // vertex
    EXPECT_TRUE(box.inside(Vector(1, 2, 3)));     // vertex
}

TEST(BoxShape, ToleranceIsRelativeToSize)
{
    const BoxShape box(Vector(0, 0, 0), Vector(1, 1, 1), 3);
    // 3*0.1 rounds to 0.30000000000000004: a lattice point on the face of a
    // box ending at 0.3 must still count.
    const BoxShape thin(Vector(0, 0, 0), Vector(0.3, 1, 1), 3);
    EXPECT_TRUE(thin.inside(Vector(3 * 0.1, 0.5, 0.5)));
    EXPECT_TRUE(box.inside(Vector(1 + 1e-12, 0.5, 0.5)));
    EXPECT_FALSE(box.inside(Vector(1 + 1e-7, 0.5, 0.5)));
    // The same relative offset on a box 1000 times larger.
    const BoxShape big(Vector(0, 0, 0), Vector(1000, 1000, 1000), 3);
    EXPECT_TRUE(big.inside(Vector(1000 + 1e-9, 500, 500)));
    EXPECT_FALSE(big.inside(Vector(1000 + 1e-4, 500, 500)));
}

TEST(BoxShape, LatticeCountWithRoundedCoordinates)
{
    // Coordinates accumulated by repeated addition carry rounding errors
    // (ten additions of 0.1 give 0.9999999999999999); the closed rule with
    // tolerance must still keep all 11 x 11 points of [0,1]^2.
    const BoxShape box(Vector(0, 0, 0), Vector(1, 1, 0), 2);
    int count = 0;
    double x = 0;
    for (int i = 0; i <= 10; ++i, x += 0.1)
    {
        double y = 0;
        for (int j = 0; j <= 10; ++j, y += 0.1)
        {
            count += box.inside(Vector(x, y, 0));
        }
    }
    EXPECT_EQ(count, 121);
}

TEST(BoxShape, TwoDIgnoresZ)
{
    const BoxShape box(Vector(0, 0, 5), Vector(1, 1, -5), 2);  // z range ignored, even reversed
    EXPECT_EQ(box.dimensions(), 2);
    EXPECT_TRUE(box.inside(Vector(0.5, 0.5, 0)));
    EXPECT_TRUE(box.inside(Vector(0.5, 0.5, 100)));
    EXPECT_FALSE(box.inside(Vector(1.5, 0.5, 0)));
    const BoundBox b = box.bounds();
    EXPECT_EQ(b.min, Vector(0, 0, 0));
    EXPECT_EQ(b.max, Vector(1, 1, 0));
}

TEST(BoxShape, Bounds)
{
    const BoxShape box(Vector(-1, 0, 2), Vector(1, 3, 4), 3);
    const BoundBox b = box.bounds();
    EXPECT_EQ(b.min, Vector(-1, 0, 2));
    EXPECT_EQ(b.max, Vector(1, 3, 4));
}

TEST(BoxShape, FlatBoxIsAllowed)
{
    const BoxShape plane(Vector(0, 0, 1), Vector(1, 1, 1), 3);
    EXPECT_TRUE(plane.inside(Vector(0.5, 0.5, 1)));
    EXPECT_FALSE(plane.inside(Vector(0.5, 0.5, 1.01)));
}

TEST(BoxShape, InvalidArguments)
{
    EXPECT_THAT(invalidArgument([] { BoxShape(Vector(2, 0, 0), Vector(1, 1, 1), 3); }),
                HasSubstr("min.x = 2 is greater than max.x = 1"));
    EXPECT_THAT(invalidArgument([] { BoxShape(Vector(0, 0, 3), Vector(1, 1, 1), 3); }),
                HasSubstr("min.z = 3 is greater than max.z = 1"));
    EXPECT_THAT(invalidArgument([] { BoxShape(Vector(0, 0, 0), Vector(1, 1, 1), 4); }),
                HasSubstr("dimensions = 4"));
    EXPECT_THAT(invalidArgument([] { BoxShape(Vector(0, std::nan(""), 0), Vector(1, 1, 1), 3); }),
                HasSubstr("min"));
    EXPECT_THAT(invalidArgument([] { BoxShape(Vector(0, 0, 0), Vector(1, std::numeric_limits<double>::infinity(), 1), 3); }),
                HasSubstr("not finite"));
}


// SphereShape ----------------------------------------------------------------

TEST(SphereShape, InsideOutside3D)
{
    const SphereShape s(Vector(1, 2, 3), 1.0, 3);
    EXPECT_TRUE(s.inside(Vector(1, 2, 3)));
    EXPECT_TRUE(s.inside(Vector(1.5, 2.5, 3.5)));     // distance 0.866
    EXPECT_FALSE(s.inside(Vector(1.6, 2.6, 3.6)));    // distance 1.039
    EXPECT_TRUE(s.inside(Vector(2, 2, 3)));           // on the surface
    EXPECT_TRUE(s.inside(Vector(1, 2, 2)));           // on the surface
    EXPECT_FALSE(s.inside(Vector(1, 2, 4.000001)));
    EXPECT_FALSE(s.inside(Vector(1.9, 2.0, 3.9)));    // inside the bounds, outside the ball
}

TEST(SphereShape, CircleIn2D)
{
    const SphereShape c(Vector(0, 0, 7), 2.0, 2);
    EXPECT_TRUE(c.inside(Vector(1.2, 1.5, 0)));       // 1.92 < 2
    EXPECT_TRUE(c.inside(Vector(1.2, 1.5, 50)));      // z ignored
    EXPECT_FALSE(c.inside(Vector(1.5, 1.5, 0)));      // 2.12 > 2
    EXPECT_TRUE(c.inside(Vector(0, -2, 0)));          // on the circle
    const BoundBox b = c.bounds();
    EXPECT_EQ(b.min, Vector(-2, -2, 0));
    EXPECT_EQ(b.max, Vector(2, 2, 0));
}

TEST(SphereShape, Bounds3D)
{
    const BoundBox b = SphereShape(Vector(1, 2, 3), 0.5, 3).bounds();
    EXPECT_EQ(b.min, Vector(0.5, 1.5, 2.5));
    EXPECT_EQ(b.max, Vector(1.5, 2.5, 3.5));
}

TEST(SphereShape, InvalidArguments)
{
    EXPECT_THAT(invalidArgument([] { SphereShape(Vector(), -1.0, 3); }), HasSubstr("radius = -1"));
    EXPECT_THAT(invalidArgument([] { SphereShape(Vector(), 0.0, 2); }), HasSubstr("radius = 0"));
    EXPECT_THAT(invalidArgument([] { SphereShape(Vector(), 1.0, 1); }), HasSubstr("dimensions = 1"));
    EXPECT_THAT(invalidArgument([] { SphereShape(Vector(std::nan(""), 0, 0), 1.0, 3); }), HasSubstr("centre"));
}


// CylinderShape --------------------------------------------------------------

class SkewCylinder : public ::testing::Test
{
protected:
    // Axis along (1,1,1) from the origin, length sqrt(3).
    const Vector p1{0, 0, 0};
    const Vector p2{1, 1, 1};
    const double r = 0.5;
    const CylinderShape cyl{p1, p2, r};
    const Vector axis = (p2 - p1) / mag(p2 - p1);
    // Two unit vectors normal to the axis.
    const Vector n1 = Vector(1, -1, 0) / std::sqrt(2.0);
    const Vector n2 = Vector(1, 1, -2) / std::sqrt(6.0);
};

TEST_F(SkewCylinder, DefaultIs3D)
{
    EXPECT_EQ(cyl.dimensions(), 3);
}

TEST_F(SkewCylinder, RadialInsideOutside)
{
    const Vector mid(0.5, 0.5, 0.5);
    EXPECT_TRUE(cyl.inside(mid));
    EXPECT_TRUE(cyl.inside(mid + 0.49 * n1));
    EXPECT_TRUE(cyl.inside(mid + 0.49 * n2));
    EXPECT_FALSE(cyl.inside(mid + 0.51 * n1));
    EXPECT_FALSE(cyl.inside(mid - 0.51 * n2));
    // On the lateral surface.
    EXPECT_TRUE(cyl.inside(mid + r * n1));
    EXPECT_TRUE(cyl.inside(mid + r * (0.6 * n1 + 0.8 * n2)));
    // (0.8, 0.2, 0.5) is 0.42 from the axis: in; (1, 0, 0.5) is 0.71: out,
    // although both are in the bounds.
    EXPECT_TRUE(cyl.inside(Vector(0.8, 0.2, 0.5)));
    EXPECT_FALSE(cyl.inside(Vector(1, 0, 0.5)));
}

TEST_F(SkewCylinder, FlatEndCaps)
{
    EXPECT_TRUE(cyl.inside(p1));
    EXPECT_TRUE(cyl.inside(p2));
    EXPECT_TRUE(cyl.inside(p2 + 0.4 * n1));           // on the cap
    EXPECT_TRUE(cyl.inside(p2 + r * n2));             // on the rim
    EXPECT_FALSE(cyl.inside(p2 + 0.01 * axis));       // just beyond the cap
    EXPECT_FALSE(cyl.inside(p1 - 0.01 * axis + 0.1 * n1));
    EXPECT_FALSE(cyl.inside(p2 + 0.01 * axis + 0.1 * n1)); // a capsule would keep this
}

TEST_F(SkewCylinder, BoundsAreTight)
{
    // Each end disc reaches r*sqrt(1 - 1/3) beyond its centre along x, y, z.
    const double ext = r * std::sqrt(2.0 / 3.0);
    const BoundBox b = cyl.bounds();
    expectVectorNear(b.min, Vector(-ext, -ext, -ext), 1e-14);
    expectVectorNear(b.max, Vector(1 + ext, 1 + ext, 1 + ext), 1e-14);
    // Rim points reach the bounds and never leave them.
    double maxX = -1;
    for (int k = 0; k < 3600; ++k)
    {
        const double a = 2 * M_PI * k / 3600;
        const Vector rim = p2 + r * (std::cos(a) * n1 + std::sin(a) * n2);
        EXPECT_TRUE(b.contains(rim, 1e-12));
        EXPECT_TRUE(cyl.inside(rim));
        maxX = std::max(maxX, rim.x);
    }
    EXPECT_NEAR(maxX, 1 + ext, 1e-6);
}

TEST(CylinderShape, AxisAlignedBounds)
{
    const CylinderShape c(Vector(0, 0, -1), Vector(0, 0, 2), 0.5);
    const BoundBox b = c.bounds();
    EXPECT_EQ(b.min, Vector(-0.5, -0.5, -1));
    EXPECT_EQ(b.max, Vector(0.5, 0.5, 2));
    EXPECT_TRUE(c.inside(Vector(0.5, 0, 2)));         // rim
    EXPECT_FALSE(c.inside(Vector(0.4, 0.4, 0)));      // 0.566 from the axis
}

TEST(CylinderShape, SlabIn2D)
{
    // A 45-degree slab from (0,0) to (2,2) of half-width 0.5.
    const CylinderShape slab(Vector(0, 0, 3), Vector(2, 2, -3), 0.5, 2);
    EXPECT_EQ(slab.dimensions(), 2);
    EXPECT_TRUE(slab.inside(Vector(1, 1, 0)));
    EXPECT_TRUE(slab.inside(Vector(1, 1, 9)));         // z ignored
    EXPECT_TRUE(slab.inside(Vector(1.3, 0.7, 0)));     // 0.42 from the axis
    EXPECT_FALSE(slab.inside(Vector(1.4, 0.6, 0)));    // 0.57
    const double h = 0.5 / std::sqrt(2.0);
    EXPECT_TRUE(slab.inside(Vector(2 + h, 2 - h, 0))); // corner
    EXPECT_TRUE(slab.inside(Vector(-h, h, 0)));        // corner
    EXPECT_FALSE(slab.inside(Vector(2.2, 2.2, 0)));    // square end: a capsule would keep it
    const BoundBox b = slab.bounds();
    expectVectorNear(b.min, Vector(-h, -h, 0), 1e-14);
    expectVectorNear(b.max, Vector(2 + h, 2 + h, 0), 1e-14);
}

TEST(CylinderShape, InvalidArguments)
{
    EXPECT_THAT(invalidArgument([] { CylinderShape(Vector(0, 0, 0), Vector(0, 0, 1), -0.5); }),
                HasSubstr("radius = -0.5"));
    EXPECT_THAT(invalidArgument([] { CylinderShape(Vector(1, 2, 3), Vector(1, 2, 3), 0.5); }),
                HasSubstr("point1 = (1 2 3) and point2 = (1 2 3) coincide"));
    // In 2-D only x and y count: an axis along z is a circle, not a slab.
    EXPECT_THAT(invalidArgument([] { CylinderShape(Vector(1, 2, 0), Vector(1, 2, 5), 0.5, 2); }),
                HasSubstr("SphereShape"));
    EXPECT_THAT(invalidArgument([] { CylinderShape(Vector(0, 0, 0), Vector(0, 0, 1), 0.5, 0); }),
                HasSubstr("dimensions = 0"));
}
