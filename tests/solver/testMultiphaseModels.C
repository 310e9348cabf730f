// Particle shifting (eqs. 14-16) and the variable smoothing length
// (eqs. 17-22): the functions against hand values, the passes on periodic
// lattices (uniform, one particle displaced, randomly perturbed, two phases);
// XSPH advection's smoothing sum, computed in the same pass.
#include "CellList.H"
#include "DistributionPasses.H"
#include "ParticleKind.H"
#include "ParticleShifting.H"
#include "VariableSmoothingLength.H"
#include "WendlandC2Kernel.H"
#include "XsphAdvection.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace sph;
using K2 = WendlandC2Kernel<2>;

namespace
{

// A periodic n x n lattice of spacing dp with the arrays the passes read.
struct Lattice
{
    double dp;
    int n;
    std::vector<Vector> x, u;
    std::vector<double> rho, m, h;
    std::vector<int> phase, kind;
    PeriodicBox box;
    CellList cells;

    Lattice(int n_, double dp_, double rho0 = 1000) : dp(dp_), n(n_)
    {
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
            {
                x.emplace_back((i + 0.5) * dp, (j + 0.5) * dp, 0);
                u.emplace_back();
                rho.push_back(rho0);
                m.push_back(rho0 * dp * dp);
                h.push_back(1.3 * dp);
                phase.push_back(0);
                kind.push_back(static_cast<int>(ParticleKind::fluid));
            }
        box.periodic = {{true, true, false}};
        box.min = Vector(0, 0, 0);
        box.max = Vector(n * dp, n * dp, 0);
    }

    RateInputs inputs()
    {
        for (auto& xi : x)
        {
            xi = box.wrap(xi);
        }
        cells.build(x, 2 * *std::max_element(h.begin(), h.end()), box, 2);
        RateInputs in;
        in.n = static_cast<int>(x.size());
        in.x = x.data();
        in.u = u.data();
        in.rho = rho.data();
        in.m = m.data();
        in.h = h.data();
        in.phase = phase.data();
        in.kind = kind.data();
        return in;
    }

    std::size_t at(int i, int j) const { return static_cast<std::size_t>(j * n + i); }
};

} // namespace

TEST(ParticleShifting, displacementByHand)
{
    ShiftingCoefficients k;  // A = 2, bound 0.1 h, threshold 1.5
    const double h = 0.013, speed = 0.5, dt = 1e-4;
    const Vector gradC(3, -4, 0);  // |grad C| = 5 per metre
    const Vector dr = shiftingDisplacement(k, h, speed, dt, gradC, 2.0);
    // -2 * 0.013 * 0.5 * 1e-4 * (3, -4)
    EXPECT_NEAR(dr.x, -3.9e-6, 1e-18);
    EXPECT_NEAR(dr.y, 5.2e-6, 1e-18);
    EXPECT_EQ(dr.z, 0.0);
}

TEST(ParticleShifting, freeSurfaceParticlesAreNotShifted)
{
    ShiftingCoefficients k;
    const Vector gradC(100, 0, 0);
    EXPECT_EQ(mag(shiftingDisplacement(k, 0.01, 1, 1e-3, gradC, 1.49)), 0.0);
    EXPECT_GT(mag(shiftingDisplacement(k, 0.01, 1, 1e-3, gradC, 1.51)), 0.0);
}

TEST(ParticleShifting, displacementIsBoundedPerStep)
{
    ShiftingCoefficients k;
    k.maxDisplacement = 0.05;
    const double h = 0.01;
    const Vector gradC(0, 1e6, 0);  // would move the particle 2e3 h
    const Vector dr = shiftingDisplacement(k, h, 1, 1e-3, gradC, 2);
    EXPECT_NEAR(mag(dr), 0.05 * h, 1e-15);
    EXPECT_LT(dr.y, 0);  // still down the gradient
}

TEST(ParticleShifting, uniformLatticeHasNoGradientAndFullDivergence)
{
    Lattice L(12, 0.01);
    const RateInputs in = L.inputs();
    std::vector<Vector> gradC(L.x.size());
    std::vector<double> divR(L.x.size());
    shiftingGradientPass<K2>(L.cells, L.x, in, 1.3 * L.dp, {gradC.data(), divR.data()});
    for (std::size_t i = 0; i < L.x.size(); ++i)
    {
        EXPECT_NEAR(mag(gradC[i]), 0.0, 1e-9) << i;
        // div r = 2 up to the lattice's discretisation error (< 3 %)
        EXPECT_NEAR(divR[i], 2.0, 0.06) << i;
    }
}

// correctVelocity: grad u from the shifting pass on a periodic shear wave
// u_x = U sin(k y) is the exact U k cos(k y) in its d/dy column (within the
// kernel's smoothing at k h = 0.34) and nothing elsewhere, and a shift dr
// changes the velocity by (dr . grad) u.
TEST(ParticleShifting, velocityGradientOfAShearWaveMovesTheVelocityWithTheShift)
{
    Lattice L(24, 0.01);
    const double U = 0.5, k = 2 * M_PI / (24 * L.dp);
    for (std::size_t i = 0; i < L.x.size(); ++i)
    {
        L.u[i] = Vector(U * std::sin(k * L.x[i].y), 0, 0);
    }
    const RateInputs in = L.inputs();
    std::vector<Vector> gradC(L.x.size());
    std::vector<double> divR(L.x.size());
    std::vector<VelocityGradient> gradU(L.x.size());
    shiftingGradientPass<K2>(L.cells, L.x, in, 1.3 * L.dp, {gradC.data(), divR.data(), nullptr, gradU.data()});
    for (std::size_t i = 0; i < L.x.size(); ++i)
    {
        const double exact = U * k * std::cos(k * L.x[i].y);
        EXPECT_NEAR(gradU[i].y.x, exact, 0.05 * U * k) << i;
        EXPECT_NEAR(mag(gradU[i].x), 0.0, 1e-9 * U * k) << i;
        EXPECT_NEAR(gradU[i].y.y, 0.0, 1e-9 * U * k) << i;
        const Vector dr(0.3 * L.dp, 0.1 * L.dp, 0);
        const Vector du = shiftedVelocityChange(dr, gradU[i]);
        EXPECT_NEAR(du.x, 0.1 * L.dp * gradU[i].y.x, 1e-9 * L.dp * U * k) << i;
        EXPECT_NEAR(du.y, 0.0, 1e-9 * L.dp * U * k) << i;
    }
}

TEST(ParticleShifting, aDisplacedParticleIsPushedBackTowardsItsSite)
{
    Lattice L(12, 0.01);
    const std::size_t c = L.at(6, 6);
    L.x[c] += Vector(0.25 * L.dp, 0.1 * L.dp, 0);
    const RateInputs in = L.inputs();
    std::vector<Vector> gradC(L.x.size());
    std::vector<double> divR(L.x.size());
    shiftingGradientPass<K2>(L.cells, L.x, in, 1.3 * L.dp, {gradC.data(), divR.data()});
    ShiftingCoefficients k;
    const Vector dr = shiftingDisplacement(k, L.h[c], 1.0, 1e-3, gradC[c], divR[c]);
    const Vector offset(0.25 * L.dp, 0.1 * L.dp, 0);
    // Back towards the lattice site, nearly along the offset.
    EXPECT_LT(dot(dr, offset), -0.9 * mag(dr) * mag(offset));
    // The neighbour it approached is pushed away from it.
    const std::size_t e = L.at(7, 6);
    const Vector de = shiftingDisplacement(k, L.h[e], 1.0, 1e-3, gradC[e], divR[e]);
    EXPECT_GT(de.x, 0);
}

TEST(ParticleShifting, iteratedShiftsEvenOutARandomlyPerturbedLattice)
{
    // Shifting alone (fixed |v| dt) applied to a lattice perturbed by up to
    // 0.2 dp: the spread of the concentration C = sum V W falls.
    Lattice L(16, 0.01);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> d(-0.2, 0.2);
    for (auto& xi : L.x)
    {
        xi += Vector(d(rng) * L.dp, d(rng) * L.dp, 0);
    }
    const auto spreadOfC = [&](const RateInputs&) {
        std::vector<double> C(L.x.size());
        const double h = 1.3 * L.dp;
        for (std::size_t i = 0; i < L.x.size(); ++i)
        {
            C[i] = L.dp * L.dp * K2::W(0, h);
            L.cells.forEachNeighbour(static_cast<int>(i), L.x[i], L.x, 2 * h, [&](int, const Vector&, double r2) {
                C[i] += L.dp * L.dp * K2::W(std::sqrt(r2), h);
            });
        }
        const auto mm = std::minmax_element(C.begin(), C.end());
        return *mm.second - *mm.first;
    };
    RateInputs in = L.inputs();
    const double before = spreadOfC(in);
    ShiftingCoefficients k;
    std::vector<Vector> gradC(L.x.size());
    std::vector<double> divR(L.x.size());
    for (int it = 0; it < 60; ++it)
    {
        shiftingGradientPass<K2>(L.cells, L.x, in, 1.3 * L.dp, {gradC.data(), divR.data()});
        for (std::size_t i = 0; i < L.x.size(); ++i)
        {
            L.x[i] += shiftingDisplacement(k, L.h[i], 1.0, 0.01 * L.dp, gradC[i], divR[i]);
        }
        in = L.inputs();
    }
    const double after = spreadOfC(in);
    EXPECT_LT(after, 0.5 * before) << "before " << before << ", after " << after;
}

TEST(VariableSmoothingLength, bandwidthFactorByHand)
{
    SmoothingLengthCoefficients c;  // k 1, bounds 0.5 and 2
    c.epsilon = 0.5;
    const double logG = std::log(1000.0);
    EXPECT_NEAR(bandwidthFactor(c, 1000, logG), 1.0, 1e-15);
    EXPECT_NEAR(bandwidthFactor(c, 4000, logG), 0.5, 1e-15);   // 4^-0.5
    EXPECT_NEAR(bandwidthFactor(c, 250, logG), 2.0, 1e-15);    // 0.25^-0.5
    EXPECT_NEAR(bandwidthFactor(c, 1e6, logG), 0.5, 1e-15);    // bounded below
    EXPECT_NEAR(bandwidthFactor(c, 1, logG), 2.0, 1e-15);      // bounded above
    c.k = 1.2;
    c.epsilon = 0;
    EXPECT_NEAR(bandwidthFactor(c, 1800, logG), 1.2, 1e-15);   // epsilon 0: lambda = k
}

TEST(VariableSmoothingLength, pilotDensityOfAUniformLatticeIsItsDensity)
{
    Lattice L(12, 0.01, 1800);
    const RateInputs in = L.inputs();
    std::vector<double> rhoHat(L.x.size());
    pilotDensityPass<K2>(L.cells, L.x, in, 1.3 * L.dp, rhoHat.data());
    for (double r : rhoHat)
    {
        EXPECT_NEAR(r, 1800, 0.015 * 1800);  // the kernel sum of a lattice (1 %)
    }
}

TEST(VariableSmoothingLength, twoPhasesGetTheirOwnLengthsAndKeepTheGeometricMean)
{
    // Light (1000) over heavy (1800) on one lattice: the same spacing, masses
    // in the density ratio. Far from the interface lambda = (rho/g)^-0.5 with
    // g = sqrt(1000 * 1800); the log lambda sum is N log k exactly.
    Lattice L(16, 0.01);
    for (int j = 0; j < L.n / 2; ++j)
        for (int i = 0; i < L.n; ++i)
        {
            L.m[L.at(i, j)] = 1800 * L.dp * L.dp;
            L.rho[L.at(i, j)] = 1800;
            L.phase[L.at(i, j)] = 1;
        }
    const RateInputs in = L.inputs();
    std::vector<double> rhoHat(L.x.size());
    const double h0 = 1.3 * L.dp;
    pilotDensityPass<K2>(L.cells, L.x, in, h0, rhoHat.data());
    double sumLog = 0;
    for (double r : rhoHat)
    {
        sumLog += std::log(r);
    }
    const double logG = sumLog / static_cast<double>(rhoHat.size());
    SmoothingLengthCoefficients c;
    c.epsilon = 0.5;
    double sumLogLambda = 0;
    for (double r : rhoHat)
    {
        sumLogLambda += std::log(bandwidthFactor(c, r, logG));
    }
    EXPECT_NEAR(sumLogLambda, 0.0, 1e-9);
    // The rows at the interfaces mix the two: g is near, not at, sqrt(1000 * 1800).
    const double g = std::sqrt(1000.0 * 1800.0);
    EXPECT_NEAR(std::exp(logG), g, 0.03 * g);
    const double lambdaHeavy = bandwidthFactor(c, rhoHat[L.at(3, 4)], logG);
    const double lambdaLight = bandwidthFactor(c, rhoHat[L.at(3, 12)], logG);
    EXPECT_NEAR(lambdaHeavy, std::pow(1800 / g, -0.5), 0.01);
    EXPECT_NEAR(lambdaLight, std::pow(1000 / g, -0.5), 0.01);
    EXPECT_LT(lambdaHeavy, 1.0);
    EXPECT_GT(lambdaLight, 1.0);
}

TEST(ParticleShifting, tangentialAtAnInterfaceRemovesTheNormalPart)
{
    ShiftingCoefficients k;
    k.tangentialAtInterface = true;
    const Vector gradC(3, -4, 0), normal(0, 2, 0);  // interface normal along y
    const Vector dr = shiftingDisplacement(k, 0.013, 0.5, 1e-4, gradC, 2.0, normal);
    EXPECT_NEAR(dr.x, -3.9e-6, 1e-18);
    EXPECT_NEAR(dr.y, 0.0, 1e-20);
    // away from an interface (no normal) the shift is whole
    EXPECT_NEAR(shiftingDisplacement(k, 0.013, 0.5, 1e-4, gradC, 2.0).y, 5.2e-6, 1e-18);
}

TEST(ParticleShifting, interfaceNormalPointsToTheOtherPhase)
{
    Lattice L(12, 0.01);
    for (int j = 0; j < L.n / 2; ++j)
        for (int i = 0; i < L.n; ++i)
            L.phase[L.at(i, j)] = 1;
    const RateInputs in = L.inputs();
    std::vector<Vector> gradC(L.x.size()), normal(L.x.size());
    std::vector<double> divR(L.x.size());
    shiftingGradientPass<K2>(L.cells, L.x, in, 1.3 * L.dp, {gradC.data(), divR.data(), normal.data()});
    EXPECT_GT(normal[L.at(4, 5)].y, 0);   // phase 1 below y = 0.06: the other phase is above
    EXPECT_LT(normal[L.at(4, 6)].y, 0);
    EXPECT_NEAR(normal[L.at(4, 5)].x, 0, 1e-9);
    EXPECT_EQ(mag(normal[L.at(4, 3)]), 0.0);  // beyond the kernel from both interfaces
}

// XSPH advection (XsphAdvection.H): the smoothing sum by hand, nothing for
// a uniform flow, little for a smooth shear wave, most of a particle-scale
// (checkerboard) velocity, walls left out, and no net displacement.
TEST(XsphAdvection, termAndDisplacementByHand)
{
    const Vector t = xsphTerm(2.0, 900, 1100, 3.0, Vector(1, -2, 0));
    // 2 * 2 / 2000 * 3 = 0.006 times u_j - u_i
    EXPECT_NEAR(t.x, 0.006, 1e-15);
    EXPECT_NEAR(t.y, -0.012, 1e-15);
    const Vector d = xsphDisplacement(0.5, 1e-3, Vector(4, 0, 0));
    EXPECT_NEAR(d.x, 2e-3, 1e-15);
    EXPECT_EQ(d.y, 0.0);
}

namespace
{

// The XSPH sums of a lattice's velocity field (the shifting pass with only
// the xsph output asked for besides its two required ones).
std::vector<Vector> xsphSums(Lattice& L)
{
    const RateInputs in = L.inputs();
    std::vector<Vector> gradC(L.x.size()), sum(L.x.size());
    std::vector<double> divR(L.x.size());
    shiftingGradientPass<K2>(L.cells, L.x, in, 1.3 * L.dp, {gradC.data(), divR.data(), nullptr, nullptr, sum.data()});
    return sum;
}

} // namespace

TEST(XsphAdvection, uniformFlowIsNotSmoothed)
{
    Lattice L(12, 0.01);
    for (auto& u : L.u)
    {
        u = Vector(0.3, -0.1, 0);
    }
    for (const Vector& s : xsphSums(L))
    {
        EXPECT_NEAR(mag(s), 0.0, 1e-14);
    }
}

TEST(XsphAdvection, keepsASmoothShearWaveAndRemovesMostOfAParticleScaleMode)
{
    // u_x = U sin(k y), k h = 0.34: the sum is the kernel average minus u_i,
    // of order (k h)^2 U; the checkerboard U (-1)^(i+j) is the shortest
    // wave the lattice carries, and its average is nearly -u_i away from u_i.
    Lattice L(24, 0.01);
    const double U = 0.5, k = 2 * M_PI / (24 * L.dp);
    for (std::size_t i = 0; i < L.x.size(); ++i)
    {
        L.u[i] = Vector(U * std::sin(k * L.x[i].y), 0, 0);
    }
    for (const Vector& s : xsphSums(L))
    {
        EXPECT_LT(mag(s), 0.05 * U);
    }
    for (int j = 0; j < L.n; ++j)
        for (int i = 0; i < L.n; ++i)
        {
            L.u[L.at(i, j)] = Vector(U * ((i + j) % 2 ? -1 : 1), 0, 0);
        }
    const std::vector<Vector> sum = xsphSums(L);
    for (std::size_t i = 0; i < L.x.size(); ++i)
    {
        // opposite to u_i and more than half of it: epsilon = 1 removes most of the mode
        EXPECT_LT(sum[i].x / L.u[i].x, -0.5) << i;
        EXPECT_GT(sum[i].x / L.u[i].x, -1.5) << i;
        EXPECT_NEAR(sum[i].y, 0.0, 1e-12) << i;
    }
}

TEST(XsphAdvection, wallsAreLeftOutAndTheNetDisplacementIsZero)
{
    // Random velocities; the bottom rows are walls moving fast: they add
    // nothing to the fluid's sums, and sum_i m_i (sum of i) is zero.
    Lattice L(12, 0.01);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> d(-1, 1);
    for (auto& u : L.u)
    {
        u = Vector(d(rng), d(rng), 0);
    }
    std::vector<Vector> before = xsphSums(L);
    for (int i = 0; i < L.n; ++i)
    {
        L.kind[L.at(i, 0)] = static_cast<int>(ParticleKind::wall);
        L.u[L.at(i, 0)] = Vector(10, 0, 0);
    }
    const std::vector<Vector> withWalls = xsphSums(L);
    Vector net;
    for (int j = 0; j < L.n; ++j)
        for (int i = 0; i < L.n; ++i)
        {
            const std::size_t s = L.at(i, j);
            if (j == 0)
            {
                EXPECT_EQ(mag(withWalls[s]), 0.0);  // walls get no sum
                continue;
            }
            net += L.m[s] * withWalls[s];
            // rows beyond the wall row's reach see the same sums as before
            if (j >= 4 && j <= L.n - 4)
            {
                EXPECT_NEAR(withWalls[s].x, before[s].x, 1e-12) << s;
            }
        }
    EXPECT_LT(mag(net), 1e-12 * L.m[0] * L.x.size());
    // without walls too
    Vector netAll;
    for (std::size_t s = 0; s < L.x.size(); ++s)
    {
        netAll += L.m[s] * before[s];
    }
    EXPECT_LT(mag(netAll), 1e-12 * L.m[0] * L.x.size());
}
