// UnionShape, IntersectionShape, SubtractionShape: truth tables, shared
// faces, bounds, the wall/fluid partition and constructor checks.
#include "geometry/BoxShape.H"
#include "geometry/IntersectionShape.H"
#include "geometry/SphereShape.H"
#include "geometry/SubtractionShape.H"
#include "geometry/UnionShape.H"

#include <gmock/gmock.h>
#include "invalidArgument.H"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

using namespace sph;
using ::testing::HasSubstr;

namespace
{


ShapePtr box2D(double x0, double y0, double x1, double y1)
{
    return std::make_shared<BoxShape>(Vector(x0, y0, 0), Vector(x1, y1, 0), 2);
}

// A = [0,2]^2 and B = [1,3]^2 overlap in [1,2]^2.
class Overlap : public ::testing::Test
{
protected:
    const ShapePtr a = box2D(0, 0, 2, 2);
    const ShapePtr b = box2D(1, 1, 3, 3);
    const Vector onlyA{0.5, 0.5, 0};
    const Vector onlyB{2.5, 2.5, 0};
    const Vector both{1.5, 1.5, 0};
    const Vector neither{2.5, 0.5, 0};
    // On B's face x = 1, inside A.
    const Vector onFaceOfB{1.0, 1.5, 0};
    // On the corner shared by both boundaries.
    const Vector sharedCorner{2.0, 1.0, 0};
};

} // namespace


TEST_F(Overlap, UnionTruthTable)
{
    const UnionShape u({a, b});
    EXPECT_TRUE(u.inside(onlyA));
    EXPECT_TRUE(u.inside(onlyB));
    EXPECT_TRUE(u.inside(both));
    EXPECT_FALSE(u.inside(neither));
    EXPECT_TRUE(u.inside(onFaceOfB));
    EXPECT_TRUE(u.inside(Vector(3, 3, 0)));
    EXPECT_EQ(u.dimensions(), 2);
    EXPECT_EQ(u.bounds().min, Vector(0, 0, 0));
    EXPECT_EQ(u.bounds().max, Vector(3, 3, 0));
}

TEST_F(Overlap, IntersectionTruthTable)
{
    const IntersectionShape i({a, b});
    EXPECT_FALSE(i.inside(onlyA));
    EXPECT_FALSE(i.inside(onlyB));
    EXPECT_TRUE(i.inside(both));
    EXPECT_FALSE(i.inside(neither));
    // Closed sets intersect in a closed set: shared boundaries are in.
    EXPECT_TRUE(i.inside(onFaceOfB));
    EXPECT_TRUE(i.inside(sharedCorner));
    EXPECT_TRUE(i.inside(Vector(2, 2, 0)));
    EXPECT_EQ(i.bounds().min, Vector(1, 1, 0));
    EXPECT_EQ(i.bounds().max, Vector(2, 2, 0));
}

TEST_F(Overlap, SubtractionTruthTable)
{
    const SubtractionShape s(a, {b});
    EXPECT_TRUE(s.inside(onlyA));
    EXPECT_FALSE(s.inside(onlyB));
    EXPECT_FALSE(s.inside(both));
    EXPECT_FALSE(s.inside(neither));
    // The subtracted shape takes its own boundary with it.
    EXPECT_FALSE(s.inside(onFaceOfB));
    EXPECT_FALSE(s.inside(sharedCorner));
    EXPECT_TRUE(s.inside(Vector(0.999, 1.5, 0)));
    // Base boundary away from B stays.
    EXPECT_TRUE(s.inside(Vector(0, 0, 0)));
    EXPECT_TRUE(s.inside(Vector(2, 0.5, 0)));
    // Bounds are the base's.
    EXPECT_EQ(s.bounds().min, Vector(0, 0, 0));
    EXPECT_EQ(s.bounds().max, Vector(2, 2, 0));
}

TEST_F(Overlap, SubtractionOfSeveralShapes)
{
    const ShapePtr hole = std::make_shared<SphereShape>(Vector(0.5, 0.5, 0), 0.25, 2);
    const SubtractionShape s(a, {b, hole});
    EXPECT_FALSE(s.inside(onlyA));                   // in the hole
    EXPECT_FALSE(s.inside(Vector(0.75, 0.5, 0)));    // on the hole's rim
    EXPECT_TRUE(s.inside(Vector(0.5, 0.8, 0)));
    EXPECT_FALSE(s.inside(both));
}

TEST_F(Overlap, NothingSubtracted)
{
    const SubtractionShape s(a, {});
    EXPECT_TRUE(s.inside(onlyA));
    EXPECT_TRUE(s.inside(Vector(2, 2, 0)));
    EXPECT_FALSE(s.inside(onlyB));
}

TEST_F(Overlap, NestedAndShared)
{
    // The same shape used twice, and composites of composites.
    const ShapePtr u = std::make_shared<UnionShape>(std::vector<ShapePtr>{a, b, a});
    const ShapePtr core = box2D(1.25, 1.25, 1.75, 1.75);
    const SubtractionShape ring(u, {core});
    EXPECT_TRUE(ring.inside(onlyA));
    EXPECT_TRUE(ring.inside(onlyB));
    EXPECT_FALSE(ring.inside(both));
    EXPECT_TRUE(ring.inside(Vector(1.1, 1.5, 0)));
    const IntersectionShape cut({u, box2D(0, 0, 3, 1)});
    EXPECT_TRUE(cut.inside(Vector(2.5, 1, 0)));
    EXPECT_FALSE(cut.inside(Vector(2.5, 0.5, 0)));
}

TEST(IntersectionShape, DisjointShapesGiveEmptyBounds)
{
    const IntersectionShape i({box2D(0, 0, 1, 1), box2D(2, 2, 3, 3)});
    EXPECT_FALSE(i.bounds().valid());
    EXPECT_FALSE(i.inside(Vector(0.5, 0.5, 0)));
    EXPECT_FALSE(i.inside(Vector(2.5, 2.5, 0)));
}

TEST(UnionShape, DisjointShapes)
{
    const UnionShape u({box2D(0, 0, 1, 1), box2D(2, 0, 3, 1)});
    EXPECT_TRUE(u.inside(Vector(0.5, 0.5, 0)));
    EXPECT_TRUE(u.inside(Vector(2.5, 0.5, 0)));
    EXPECT_FALSE(u.inside(Vector(1.5, 0.5, 0)));
    EXPECT_EQ(u.bounds().max, Vector(3, 1, 0));
}

TEST(SubtractionShape, WallMinusFluidPartitionsTheLattice)
{
    // Fluid [0,1]^2, walls three spacings thick around it: wall = outer box
    // minus the fluid box. Every lattice point of the outer box must be in
    // exactly one of fluid and wall, and the wall must be exactly the three
    // layers outside the fluid.
    const double dx = 0.1;
    const ShapePtr fluid = box2D(0, 0, 1, 1);
    const ShapePtr outer = box2D(-3 * dx, -3 * dx, 1 + 3 * dx, 1 + 3 * dx);
    const SubtractionShape wall(outer, {fluid});

    int nFluid = 0, nWall = 0, nBoth = 0, nNone = 0, nWallTooFar = 0;
    for (int i = -3; i <= 13; ++i)
    {
        for (int j = -3; j <= 13; ++j)
        {
            const Vector p(i * dx, j * dx, 0);
            const bool f = fluid->inside(p);
            const bool w = wall.inside(p);
            nFluid += f;
            nWall += w;
            nBoth += f && w;
            nNone += !f && !w;
            if (w && i >= 0 && i <= 10 && j >= 0 && j <= 10)
            {
                ++nWallTooFar;   // a wall point where the fluid is
            }
        }
    }
    EXPECT_EQ(nBoth, 0);
    EXPECT_EQ(nNone, 0);
    EXPECT_EQ(nFluid, 11 * 11);
    EXPECT_EQ(nWall, 17 * 17 - 11 * 11);
    EXPECT_EQ(nWallTooFar, 0);
}

TEST(CompositeShapes, ThreeDimensional)
{
    const ShapePtr cube = std::make_shared<BoxShape>(Vector(0, 0, 0), Vector(1, 1, 1), 3);
    const ShapePtr ball = std::make_shared<SphereShape>(Vector(1, 1, 1), 0.5, 3);
    const SubtractionShape s(cube, {ball});
    EXPECT_EQ(s.dimensions(), 3);
    EXPECT_TRUE(s.inside(Vector(0.2, 0.2, 0.2)));
    EXPECT_FALSE(s.inside(Vector(0.9, 0.9, 0.9)));
    EXPECT_TRUE(s.inside(Vector(0.9, 0.9, 0.1)));
    const IntersectionShape i({cube, ball});
    EXPECT_TRUE(i.inside(Vector(0.9, 0.9, 0.9)));
    EXPECT_FALSE(i.inside(Vector(1.2, 1.2, 1.2)));
    EXPECT_EQ(i.bounds().min, Vector(0.5, 0.5, 0.5));
    EXPECT_EQ(i.bounds().max, Vector(1, 1, 1));
}

TEST(CompositeShapes, InvalidArguments)
{
    const ShapePtr flat = box2D(0, 0, 1, 1);
    const ShapePtr solid = std::make_shared<BoxShape>(Vector(0, 0, 0), Vector(1, 1, 1), 3);
    EXPECT_THAT(invalidArgument([] { UnionShape(std::vector<ShapePtr>{}); }), HasSubstr("UnionShape: needs at least one shape"));
    EXPECT_THAT(invalidArgument([] { IntersectionShape(std::vector<ShapePtr>{}); }), HasSubstr("IntersectionShape: needs at least one shape"));
    EXPECT_THAT(invalidArgument([&] { UnionShape({flat, nullptr}); }), HasSubstr("shape 1 is null"));
    EXPECT_THAT(invalidArgument([&] { UnionShape({flat, solid}); }), HasSubstr("shape 1 is 3-D but shape 0 is 2-D"));
    EXPECT_THAT(invalidArgument([&] { IntersectionShape({solid, flat}); }), HasSubstr("shape 1 is 2-D but shape 0 is 3-D"));
    EXPECT_THAT(invalidArgument([&] { SubtractionShape(nullptr, {flat}); }), HasSubstr("base is null"));
    EXPECT_THAT(invalidArgument([&] { SubtractionShape(flat, {flat, nullptr}); }), HasSubstr("subtracted shape 1 is null"));
    EXPECT_THAT(invalidArgument([&] { SubtractionShape(solid, {flat}); }), HasSubstr("2-D"));
}
