// The pair terms against hand-computed values, and kernel sums on a lattice.
#include "ArtificialViscosity.H"
#include "CellList.H"
#include "ContinuityTerm.H"
#include "DensityDiffusionTerm.H"
#include "LaminarViscosity.H"
#include "PressureTerm.H"
#include "WendlandC2Kernel.H"
#include "WendlandC4Kernel.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace
{

std::vector<Vector> lattice2D(int n, double dp)
{
    std::vector<Vector> x;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            x.emplace_back((i + 0.5) * dp, (j + 0.5) * dp, 0);
    return x;
}

// At the centre of a lattice: sum W V, sum grad W V and the gradient's
// first moment sum (x_j - x_i) (grad_i W)^T V (ideally 1, 0 and I).
struct LatticeSums
{
    double sumW = 0;
    Vector sumGrad;
    double m[2][2] = {{0, 0}, {0, 0}};
};

template<class K>
LatticeSums latticeSums(double hByDp)
{
    const double dp = 0.01, h = hByDp * dp, V = dp * dp;
    const int n = 21;
    const auto x = lattice2D(n, dp);
    const std::size_t centre = static_cast<std::size_t>(n * (n / 2) + n / 2);
    LatticeSums s;
    for (const Vector& xj : x)
    {
        const Vector rij = x[centre] - xj;
        const double r = mag(rij);
        s.sumW += K::W(r, h) * V;
        const Vector g = K::gradFactor(r, h) * rij;
        s.sumGrad += V * g;
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b)
                s.m[a][b] += -rij[a] * g[b] * V;
    }
    return s;
}

} // namespace

TEST(PhysicsTerms, kernelSumsOnALattice)
{
    // To the discretisation error of a lattice at h = 1.3 dp (about 1 % and 3 %).
    const LatticeSums s = latticeSums<WendlandC2Kernel<2>>(1.3);
    EXPECT_NEAR(s.sumW, 1.0, 0.015);
    EXPECT_NEAR(s.sumGrad.x, 0.0, 1e-9);
    EXPECT_NEAR(s.sumGrad.y, 0.0, 1e-9);
    EXPECT_NEAR(s.m[0][0], 1.0, 0.03);
    EXPECT_NEAR(s.m[1][1], 1.0, 0.03);
    EXPECT_NEAR(s.m[0][1], 0.0, 1e-12);
}

// What the higher-order kernel is for: at the same h it sums closer to 1
// than C2 (0.85 % against 1.05 %), and at h = 2 dp to 0.04 % (C2: 0.12 %).
TEST(PhysicsTerms, wendlandC4SumsCloserToOneOnALattice)
{
    const LatticeSums c2 = latticeSums<WendlandC2Kernel<2>>(1.3), c4 = latticeSums<WendlandC4Kernel<2>>(1.3);
    EXPECT_LT(std::abs(c4.sumW - 1), std::abs(c2.sumW - 1));
    EXPECT_LT(std::abs(c4.m[0][0] - 1), std::abs(c2.m[0][0] - 1));
    const LatticeSums wide = latticeSums<WendlandC4Kernel<2>>(2.0);
    EXPECT_NEAR(wide.sumW, 1.0, 6e-4);
    EXPECT_NEAR(wide.m[0][0], 1.0, 2e-3);
    EXPECT_NEAR(wide.sumGrad.x, 0.0, 1e-9);
}

TEST(PhysicsTerms, continuityAndPressureOfAPair)
{
    const Vector gradW(-2, 1, 0), vij(0.5, 0.25, 0);
    EXPECT_DOUBLE_EQ(continuityTerm(3, vij, gradW), 3 * (-1 + 0.25));
    // eq. 8: -m (Pj/rhoj^2 + Pi/rhoi^2 + Pi) gradW
    const Vector a = pressureTermStandard(2, 100, 10, 400, 20, 0.5, gradW);
    const double s = -2 * (400.0 / 400 + 100.0 / 100 + 0.5);
    EXPECT_DOUBLE_EQ(a.x, s * -2);
    EXPECT_DOUBLE_EQ(a.y, s * 1);
    // eq. 12: -m ((Pi + Pj)/(rhoi rhoj) + Pi) gradW
    const Vector b = pressureTermMultiphase(2, 100, 10, 400, 20, 0.5, gradW);
    const double t = -2 * (500.0 / 200 + 0.5);
    EXPECT_DOUBLE_EQ(b.x, t * -2);
    EXPECT_DOUBLE_EQ(b.y, t);
}

TEST(PhysicsTerms, laminarViscosityOfAPairByHand)
{
    // Particles 1 dp apart in y, shearing in x.
    const double dp = 1e-4, h = 1.3 * dp, rho = 1000, m = rho * dp * dp, mu = 1e-3;
    const Vector rij(0, dp, 0), vij(1e-3, 0, 0);
    const double r = dp;
    const double F = WendlandC2Kernel<2>::gradFactor(r, h);
    const Vector gradW = F * rij;
    const Vector a = laminarViscosityTerm(m, mu, rho, rho, h, rij, r * r, gradW, vij);
    // 2 mu / rho^2 * m * (F r^2) / (r^2 + 0.01 h^2) * v
    const double expected = 2 * mu / (rho * rho) * m * (F * r * r) / (r * r + 0.01 * h * h) * 1e-3;
    EXPECT_DOUBLE_EQ(a.x, expected);
    EXPECT_LT(a.x, 0);  // slows the faster particle down
    EXPECT_EQ(a.y, 0);
}

TEST(PhysicsTerms, interfaceViscosityMeans)
{
    EXPECT_DOUBLE_EQ(interfaceViscosity<ViscosityMean::harmonic>(1, 3), 1.5);
    EXPECT_DOUBLE_EQ(interfaceViscosity<ViscosityMean::arithmetic>(1, 3), 2);
    EXPECT_DOUBLE_EQ(interfaceViscosity<ViscosityMean::harmonic>(2, 2), 2);
    EXPECT_EQ(interfaceViscosity<ViscosityMean::harmonic>(0, 0), 0);
}

TEST(PhysicsTerms, artificialViscosityOnlyWhenApproaching)
{
    const Vector rij(1e-3, 0, 0);
    const double h = 1.3e-3;
    // Approaching: v_ij . r_ij < 0
    const double pi = artificialViscosityPi(0.1, h, 20, 20, 1000, 1000, Vector(-1, 0, 0), rij, inverseSquareDistance(1e-6, h));
    const double mu = h * -1e-3 / (1e-6 + 0.01 * h * h);
    EXPECT_DOUBLE_EQ(pi, -0.1 * 20 * mu / 1000);
    EXPECT_GT(pi, 0);
    EXPECT_EQ(artificialViscosityPi(0.1, h, 20, 20, 1000, 1000, Vector(1, 0, 0), rij, inverseSquareDistance(1e-6, h)), 0.0);
}

TEST(PhysicsTerms, densityDiffusionMovesTowardsTheNeighbour)
{
    const Vector rij(1e-3, 0, 0);
    const double h = 1.3e-3;
    const Vector gradW = WendlandC2Kernel<2>::gradFactor(1e-3, h) * rij;
    // A denser neighbour raises rho_i; a lighter one lowers it.
    EXPECT_GT(densityDiffusionTerm(0.1 * h * 20, +1, 1e-3, 1000, rij, inverseSquareDistance(1e-6, h), gradW), 0);
    EXPECT_LT(densityDiffusionTerm(0.1 * h * 20, -1, 1e-3, 1000, rij, inverseSquareDistance(1e-6, h), gradW), 0);
    // Hydrostatic part: the particle above (g . r_ji < 0) is lighter.
    EXPECT_LT(HydrostaticDensity<double>(1000, 1e5, 7).difference(-9.81 * 0.01), 0);
    EXPECT_NEAR(HydrostaticDensity<double>(1000, 1e5, 7).difference(-9.81 * 0.01), 1000 * (std::pow(1 - 1000 * 9.81 * 0.01 / 1e5, 1.0 / 7) - 1), 1e-12);
}

// The series that stands in for the pow near x = 0 and the pow beyond it
// both give Tait's density difference, on either side of the switch, for
// water (gamma 7) and air (gamma 1.4), in double and in float (the
// reference through log1p and expm1: pow(1 + x, a) - 1 loses the digits
// that rounding 1 + x drops, 4e-5 of the result in float at x = 0.01).
TEST(PhysicsTerms, hydrostaticDensityFollowsTaitAcrossTheSeriesSwitch)
{
    for (const double gamma : {7.0, 1.4})
    {
        for (const double x : {-0.5, -0.0101, -0.0099, -1e-3, -1e-6, 0.0, 2e-5, 0.004, 0.0099, 0.0101, 0.3})
        {
            const double rho0 = 1000, B = 2e5, gDotR = x * B / rho0;
            const double exact = rho0 * std::expm1(std::log1p(x) / gamma);
            const double scale = rho0 * std::abs(x) / gamma;
            EXPECT_NEAR(HydrostaticDensity<double>(rho0, B, gamma).difference(gDotR), exact, 2e-11 * scale + 1e-300)
                << "gamma " << gamma << ", x " << x;
            EXPECT_NEAR(HydrostaticDensity<float>(float(rho0), float(B), float(gamma)).difference(float(gDotR)), exact,
                        1e-6 * scale + 1e-30)
                << "float, gamma " << gamma << ", x " << x;
        }
    }
}

TEST(CellList, periodicImagesGiveEveryParticleTheSameNeighbours)
{
    const double dp = 0.1, h = 1.3 * dp;
    const auto x = lattice2D(10, dp);
    PeriodicBox box;
    box.periodic = {{true, true, false}};
    box.min = Vector(0, 0, 0);
    box.max = Vector(1, 1, 0);
    CellList cells;
    cells.build(x, 2 * h, box, 2);
    int expected = -1;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        int count = 0;
        double sumW = 0;
        cells.forEachNeighbour(static_cast<int>(i), x[i], x, 2 * h, [&](int, const Vector& rij, double r2) {
            ++count;
            sumW += WendlandC2Kernel<2>::W(std::sqrt(r2), h);
            EXPECT_LE(std::abs(rij.x), 2 * h);
        });
        if (expected < 0)
        {
            expected = count;
        }
        EXPECT_EQ(count, expected) << "particle " << i;
    }
    EXPECT_EQ(expected, 20);  // |offset| < 2.6 dp on a square lattice: 21 points less the particle itself
}

TEST(CellList, findsExactlyTheNeighboursOfBruteForce)
{
    std::vector<Vector> x;
    unsigned s = 12345;
    for (int i = 0; i < 500; ++i)
    {
        s = s * 1103515245u + 12345u;
        const double a = (s >> 8) % 10000 / 10000.0;
        s = s * 1103515245u + 12345u;
        const double b = (s >> 8) % 10000 / 10000.0;
        s = s * 1103515245u + 12345u;
        x.emplace_back(a, b, (s >> 8) % 10000 / 10000.0);
    }
    PeriodicBox box;
    box.periodic = {{true, false, false}};
    box.min = Vector(0, 0, 0);
    box.max = Vector(1, 1, 1);
    CellList cells;
    const double R = 0.15;
    cells.build(x, R, box, 3);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        int found = 0, brute = 0;
        cells.forEachNeighbour(static_cast<int>(i), x[i], x, R, [&](int, const Vector&, double) { ++found; });
        for (std::size_t j = 0; j < x.size(); ++j)
        {
            if (j == i) continue;
            Vector d = x[i] - x[j];
            d.x -= std::round(d.x);  // nearest image in x
            brute += magSqr(d) < R * R;
        }
        EXPECT_EQ(found, brute) << i;
    }
}

TEST(CellList, tooShortAPeriodIsRefused)
{
    PeriodicBox box;
    box.periodic = {{true, false, false}};
    box.max = Vector(0.5, 1, 0);
    CellList cells;
    // five half-radius cells per period: 2.5 radii
    EXPECT_ANY_THROW(cells.build({Vector(0.1, 0.1, 0)}, 0.21, box, 2));
    EXPECT_NO_THROW(cells.build({Vector(0.1, 0.1, 0)}, 0.19, box, 2));
}
