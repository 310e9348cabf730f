// The neighbour walk both backends share (NeighbourGrid, through CellList
// on the host) finds exactly the pairs a brute-force search finds, with
// the right periodic image offsets, in 2-D and 3-D, through the row ranges
// (rows that do not wrap) and the wrapped cells alike.
#include "CellList.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

using namespace sph;

namespace
{

struct Pair
{
    int j;
    Vector rij;
};

// The nearest image of x_i - x_j along the periodic axes.
Vector nearestImage(Vector r, const PeriodicBox& box)
{
    for (int a = 0; a < 3; ++a)
    {
        if (box.periodic[static_cast<std::size_t>(a)])
        {
            const double L = box.max[a] - box.min[a];
            r[a] -= L * std::round(r[a] / L);
        }
    }
    return r;
}

// n particles at random in a 1 x 0.8 (x 0.6) box with these periodic axes.
std::vector<Vector> randomParticles(int dims, std::array<bool, 3> periodic, int n, unsigned seed, PeriodicBox& box)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    box.periodic = periodic;
    box.min = Vector(0, 0, 0);
    box.max = Vector(1, 0.8, dims == 3 ? 0.6 : 0);
    std::vector<Vector> x;
    for (int i = 0; i < n; ++i)
    {
        x.emplace_back(u(rng) * box.max.x, u(rng) * box.max.y, dims == 3 ? u(rng) * box.max.z : 0);
    }
    return x;
}

void expectSameAsBruteForce(int dims, std::array<bool, 3> periodic, int n, double radius, unsigned seed)
{
    PeriodicBox box;
    const std::vector<Vector> x = randomParticles(dims, periodic, n, seed, box);
    CellList cells;
    cells.build(x, radius, box, dims);
    for (int i = 0; i < n; ++i)
    {
        std::vector<Pair> found;
        cells.forEachNeighbour(i, x[static_cast<std::size_t>(i)], x, radius, [&](int j, const Vector& rij, double r2) {
            EXPECT_NEAR(r2, magSqr(rij), 1e-15);
            found.push_back({j, rij});
        });
        std::vector<Pair> expected;
        for (int j = 0; j < n; ++j)
        {
            const Vector r = nearestImage(x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(j)], box);
            if (j != i && magSqr(r) < radius * radius)
            {
                expected.push_back({j, r});
            }
        }
        auto byJ = [](const Pair& a, const Pair& b) { return a.j < b.j; };
        std::sort(found.begin(), found.end(), byJ);
        std::sort(expected.begin(), expected.end(), byJ);
        ASSERT_EQ(found.size(), expected.size()) << "particle " << i;
        for (std::size_t k = 0; k < found.size(); ++k)
        {
            EXPECT_EQ(found[k].j, expected[k].j);
            EXPECT_NEAR(mag(found[k].rij - expected[k].rij), 0, 1e-12);
        }
    }
}

} // namespace

TEST(NeighbourGrid, matchesBruteForce2DOpen)
{
    expectSameAsBruteForce(2, {{false, false, false}}, 600, 0.09, 1);
}

TEST(NeighbourGrid, matchesBruteForce2DPeriodicX)
{
    expectSameAsBruteForce(2, {{true, false, false}}, 600, 0.09, 2);
}

TEST(NeighbourGrid, matchesBruteForce2DPeriodicXY)
{
    expectSameAsBruteForce(2, {{true, true, false}}, 600, 0.09, 3);
}

TEST(NeighbourGrid, matchesBruteForce3DPeriodicYZ)
{
    expectSameAsBruteForce(3, {{false, true, true}}, 1500, 0.15, 4);
}

TEST(NeighbourGrid, matchesBruteForce3DPeriodicAll)
{
    expectSameAsBruteForce(3, {{true, true, true}}, 1500, 0.15, 5);
}

TEST(NeighbourGrid, anIdentityOrderNeedsNoIndexArray)
{
    // After the caller reorders its particles by cell, a grid without the
    // sorted array walks the same neighbours (the GPU backend's case).
    std::vector<Vector> x;
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 400; ++i) x.emplace_back(u(rng), u(rng), 0);
    PeriodicBox box;
    CellList cells;
    cells.build(x, 0.1, box, 2);
    std::vector<Vector> sorted;
    for (int k : cells.sorted()) sorted.push_back(x[static_cast<std::size_t>(k)]);
    cells.markReordered();
    NeighbourGrid g = cells.view();
    g.sorted = nullptr;
    for (int i = 0; i < 400; ++i)
    {
        std::set<int> a, b;
        cells.forEachNeighbour(i, sorted[static_cast<std::size_t>(i)], sorted, 0.1, [&](int j, const Vector&, double) { a.insert(j); });
        g.forEachNeighbour(i, sorted[static_cast<std::size_t>(i)], sorted.data(), 0.1, [&](int j, const Vector&, double) { b.insert(j); });
        EXPECT_EQ(a, b);
    }
}

namespace
{

struct Visit
{
    int j;
    Vector rij;
    double r2;
};

std::vector<Visit> visits(const NeighbourGrid& g, int i, const std::vector<Vector>& x, double radius)
{
    std::vector<Visit> v;
    g.forEachNeighbour(i, x[static_cast<std::size_t>(i)], x.data(), radius,
                       [&](int j, const Vector& rij, double r2) { v.push_back({j, rij, r2}); });
    return v;
}

// The same pairs in the same order with bit-identical r_ij and r^2.
void expectSameVisits(const std::vector<Visit>& a, const std::vector<Visit>& b, int i)
{
    ASSERT_EQ(a.size(), b.size()) << "particle " << i;
    for (std::size_t k = 0; k < a.size(); ++k)
    {
        EXPECT_EQ(a[k].j, b[k].j);
        EXPECT_EQ(a[k].r2, b[k].r2);
        for (int c = 0; c < 3; ++c) EXPECT_EQ(a[k].rij[c], b[k].rij[c]);
    }
}

// A grid with a neighbour list filled for listRadius walks the same pairs
// in the same order with bit-identical r_ij as the cells alone, for the
// list's radius and smaller ones, and for particles whose neighbours
// overflow the capacity (they go back to the cells).
void expectListWalksAsCells(int dims, std::array<bool, 3> periodic, int n, double listRadius, int capacity,
                            unsigned seed)
{
    PeriodicBox box;
    const std::vector<Vector> x = randomParticles(dims, periodic, n, seed, box);
    CellList cells;
    cells.build(x, listRadius, box, dims);
    const NeighbourGrid plain = cells.view();
    std::vector<int> entries(static_cast<std::size_t>(capacity) * static_cast<std::size_t>(n), -1);
    std::vector<int> count(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
    {
        count[static_cast<std::size_t>(i)] = plain.fillNeighbourList(i, x[static_cast<std::size_t>(i)], x.data(),
                                                                     listRadius, entries.data(), capacity, n);
    }
    NeighbourGrid listed = plain;
    listed.list.entries = entries.data();
    listed.list.count = count.data();
    listed.list.capacity = capacity;
    listed.list.stride = n;
    listed.list.radius = listRadius;
    int overflowed = 0, viaList = 0;
    for (int i = 0; i < n; ++i)
    {
        overflowed += count[static_cast<std::size_t>(i)] > capacity;
        viaList += listed.list.covers(i, listRadius);
        for (double radius : {listRadius, 0.7 * listRadius})
        {
            expectSameVisits(visits(plain, i, x, radius), visits(listed, i, x, radius), i);
        }
        EXPECT_EQ(count[static_cast<std::size_t>(i)], static_cast<int>(visits(plain, i, x, listRadius).size()));
    }
    // Both paths are exercised: most particles through the list, some not.
    EXPECT_GT(viaList, n / 2);
    EXPECT_GT(overflowed, 0);
    // A radius beyond the list's goes through the cells.
    EXPECT_FALSE(listed.list.covers(0, 1.01 * listRadius));
    // So does a point of no particle (i = -1: the open boundaries' mirror
    // points), with the neighbours of that point, not of any particle.
    const Vector point = 0.5 * (x[0] + x[1]);
    std::vector<int> a, b;
    plain.forEachNeighbour(-1, point, x.data(), listRadius, [&](int j, const Vector&, double) { a.push_back(j); });
    listed.forEachNeighbour(-1, point, x.data(), listRadius, [&](int j, const Vector&, double) { b.push_back(j); });
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b);
}

// A list filled at positions x0 with radius R serves positions x1 that
// moved by at most d (wrapped into the periodic box, so that some pairs
// change image) for the radius R - 2 d: the same pairs, in their own
// order, with bit-identical r_ij, as cells built at x1.
void expectListServesMovedParticles(int dims, std::array<bool, 3> periodic, int n, double listRadius, unsigned seed)
{
    PeriodicBox box;
    const std::vector<Vector> x0 = randomParticles(dims, periodic, n, seed, box);
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> u(-1, 1);
    const double d = 0.15 * listRadius / std::sqrt(static_cast<double>(dims));  // per axis: |move| <= 0.15 R
    std::vector<Vector> x1(x0.size());
    int wrapped = 0;
    for (std::size_t i = 0; i < x0.size(); ++i)
    {
        const Vector moved(x0[i].x + d * u(rng), x0[i].y + d * u(rng), dims == 3 ? x0[i].z + d * u(rng) : 0);
        x1[i] = box.wrap(moved);
        wrapped += mag(x1[i] - moved) > 0.5;
    }
    const double radius = (1 - 2 * 0.15) * listRadius;
    CellList old;
    old.build(x0, listRadius, box, dims);
    const int capacity = 4 * n;  // no overflow: an overflowing list does not serve moved particles
    std::vector<int> entries(static_cast<std::size_t>(capacity) * static_cast<std::size_t>(n), -1);
    std::vector<int> count(static_cast<std::size_t>(n));
    NeighbourGrid listed = old.view();
    for (int i = 0; i < n; ++i)
    {
        count[static_cast<std::size_t>(i)] = listed.fillNeighbourList(i, x0[static_cast<std::size_t>(i)], x0.data(),
                                                                      listRadius, entries.data(), capacity, n);
    }
    listed.list = NeighbourList{entries.data(), count.data(), capacity, n, listRadius};
    CellList fresh;
    fresh.build(x1, radius, box, dims);
    const NeighbourGrid cells = fresh.view();
    auto byJ = [](const Visit& a, const Visit& b) { return a.j < b.j; };
    long pairs = 0;
    for (int i = 0; i < n; ++i)
    {
        ASSERT_TRUE(listed.list.covers(i, radius));
        std::vector<Visit> a = visits(cells, i, x1, radius);
        std::vector<Visit> b = visits(listed, i, x1, radius);
        std::sort(a.begin(), a.end(), byJ);
        std::sort(b.begin(), b.end(), byJ);
        expectSameVisits(a, b, i);
        pairs += static_cast<long>(a.size());
    }
    EXPECT_GT(pairs, 5L * n);
    if (box.any())
    {
        EXPECT_GT(wrapped, 0);  // the image changes are exercised
    }
}

} // namespace

TEST(NeighbourList, servesMovedParticles2DOpen)
{
    expectListServesMovedParticles(2, {{false, false, false}}, 600, 0.12, 21);
}

TEST(NeighbourList, servesMovedParticles2DPeriodicXY)
{
    expectListServesMovedParticles(2, {{true, true, false}}, 600, 0.12, 22);
}

TEST(NeighbourList, servesMovedParticles3DPeriodicAll)
{
    expectListServesMovedParticles(3, {{true, true, true}}, 1500, 0.18, 23);
}

TEST(NeighbourList, walksAsTheCells2DOpen)
{
    expectListWalksAsCells(2, {{false, false, false}}, 600, 0.09, 24, 11);
}

TEST(NeighbourList, walksAsTheCells2DPeriodicXY)
{
    expectListWalksAsCells(2, {{true, true, false}}, 600, 0.09, 24, 12);
}

TEST(NeighbourList, walksAsTheCells3DPeriodicAll)
{
    expectListWalksAsCells(3, {{true, true, true}}, 1500, 0.15, 52, 13);
}

TEST(NeighbourList, walksAsTheCells3DPeriodicXOnly)
{
    expectListWalksAsCells(3, {{true, false, false}}, 1500, 0.15, 52, 14);
}

// The float records' positions (SplitPosition.H): whole again to 2^-48 of
// their size, and the separation of neighbours in float within one unit
// of the last place of each component of the double difference.
TEST(SplitPosition, separationIsTheDoubleDifferenceToAnUlp)
{
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(-3, 3), near(-0.01, 0.01);
    for (int k = 0; k < 20000; ++k)
    {
        const Vector a(u(rng), u(rng), k % 2 ? u(rng) : 0.0);
        // every tenth pair straddles zero along x
        const Vector b = a + Vector(k % 10 ? near(rng) : -2 * a.x + near(rng) * 1e-3, near(rng), near(rng));
        const SplitPosition sa(a), sb(b);
        for (int c = 0; c < 3; ++c)
        {
            EXPECT_NEAR(sa.value()[c], a[c], 4e-15 * std::abs(a[c]));
            const double exact = a[c] - b[c];
            const float got = separation(sa, sb)[c];
            EXPECT_LE(std::abs(double(got) - exact), std::abs(exact) * 1.2e-7 + 1e-30) << "pair " << k << ", axis " << c;
        }
    }
}

namespace
{

struct SplitPositions
{
    const SplitPosition* p;
    SplitPosition operator[](int j) const { return p[j]; }
};

// The list walked with split positions visits the pairs the double walk
// visits (but for a pair within float rounding of the radius), in the same
// order, with r_ij within an ulp of the double one rounded to float, the
// periodic images included; through the cells (an overflowing particle)
// the same.
void expectSplitWalkAsDouble(int dims, std::array<bool, 3> periodic, int n, double radius, int capacity, unsigned seed)
{
    PeriodicBox box;
    const std::vector<Vector> x = randomParticles(dims, periodic, n, seed, box);
    std::vector<SplitPosition> split;
    for (const Vector& xi : x) split.emplace_back(xi);
    CellList cells;
    cells.build(x, radius, box, dims);
    NeighbourGrid listed = cells.view();
    std::vector<int> entries(static_cast<std::size_t>(capacity) * static_cast<std::size_t>(n), -1);
    std::vector<int> count(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
    {
        count[static_cast<std::size_t>(i)] =
            listed.fillNeighbourList(i, x[static_cast<std::size_t>(i)], x.data(), radius, entries.data(), capacity, n);
    }
    listed.list = NeighbourList{entries.data(), count.data(), capacity, n, radius};
    long pairs = 0, images = 0;
    for (int i = 0; i < n; ++i)
    {
        const std::vector<Visit> want = visits(listed, i, x, radius);
        std::vector<int> j;
        std::vector<VectorT<float>> rij;
        std::vector<float> r2;
        listed.forEachNeighbour(i, split[static_cast<std::size_t>(i)], SplitPositions{split.data()}, radius,
                                [&](int jj, const auto& r, auto rr) {
                                    j.push_back(jj);
                                    rij.push_back(vectorCast<float>(r));
                                    r2.push_back(float(rr));
                                });
        std::size_t k = 0;
        for (const Visit& v : want)
        {
            if (k < j.size() && j[k] == v.j)
            {
                for (int c = 0; c < 3; ++c)
                {
                    EXPECT_LE(std::abs(double(rij[k][c]) - v.rij[c]), 1.2e-7 * std::abs(v.rij[c]) + 1e-30);
                }
                EXPECT_NEAR(r2[k], v.r2, 4e-7 * v.r2);
                images += mag(v.rij) < 0.5 * mag(x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(v.j)]);
                ++k;
                ++pairs;
            }
            else
            {
                EXPECT_NEAR(v.r2, radius * radius, 1e-6 * radius * radius) << "a pair well inside the radius missed";
            }
        }
        EXPECT_EQ(k, j.size()) << "particle " << i << ": pairs the double walk does not visit";
    }
    EXPECT_GT(pairs, 5L * n);
    if (box.any())
    {
        EXPECT_GT(images, 0);  // pairs across the periodic boundary are exercised
    }
}

} // namespace

TEST(NeighbourList, splitPositionsWalkAsDouble2DPeriodicX)
{
    expectSplitWalkAsDouble(2, {{true, false, false}}, 600, 0.09, 24, 41);
}

TEST(NeighbourList, splitPositionsWalkAsDouble3DOpen)
{
    expectSplitWalkAsDouble(3, {{false, false, false}}, 1500, 0.15, 52, 42);
}

TEST(NeighbourList, splitPositionsWalkAsDouble3DPeriodicAll)
{
    expectSplitWalkAsDouble(3, {{true, true, true}}, 1500, 0.15, 52, 43);
}
