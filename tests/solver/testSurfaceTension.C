// Surface tension (continuum surface force, SurfaceTension.H): the
// curvature of a lattice disk is 1/R (weighted by |n|) and the net force
// presses it in with 2 pi sigma; a
// square drop relaxes towards a circle with the Laplace pressure jump
// sigma/R inside; without the option nothing changes.
#include "CellList.H"
#include "DistributionPasses.H"
#include "GeometryInputs.H"
#include "ParticleKind.H"
#include "SPHSystem.H"
#include "TaitEquationOfState.H"
#include "WendlandC2Kernel.H"
#include "solverTestHelpers.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace sph;
using sph::testing::phaseWithB;

namespace
{

SolverSettings dropSettings(double dp, double sigma, double L)
{
    SolverSettings s;
    s.features.dim = 2;
    s.features.viscosity = ViscosityChoice::laminarHarmonic;
    s.features.momentum = MomentumChoice::multiphase;
    s.features.boundary = BoundaryChoice::dynamic;
    s.dimensions = 2;
    s.dp = dp;
    s.h0 = 1.3 * dp;
    s.periodic.periodic = {{true, true, false}};
    s.periodic.min = Vector(0, 0, 0);
    s.periodic.max = Vector(L, L, 0);
    s.phases.n = 2;
    const double c0 = 15, B = 1000 * c0 * c0 / 7;
    s.phases.phase[0] = phaseWithB(1000, 7, B, 0, 0.02);
    s.phases.phase[1] = phaseWithB(1000, 7, B, 0, 0.02);
    s.phaseNames = {"drop", "outside"};
    s.surfaceTension = sigma > 0;
    s.surfaceTensionSigma = sigma;
    return s;
}

// The periodic box L x L on a lattice of dp; phase 0 where inDrop(x).
template<class Inside>
ParticleFields box(const SolverSettings& s, double dp, double L, Inside inDrop)
{
    ParticleFields f;
    f.phaseNames = s.phaseNames;
    const int n = static_cast<int>(std::lround(L / dp));
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            const Vector x((i + 0.5) * dp, (j + 0.5) * dp, 0);
            const int ph = inDrop(x) ? 0 : 1;
            f.append(x, Vector(), 1000, 0, 1000 * dp * dp, s.h0, ph, static_cast<int>(ParticleKind::fluid));
        }
    return f;
}

} // namespace

TEST(SurfaceTension, curvatureOfADiskIsOneOverRAndTheForcePressesItIn)
{
    using K = WendlandC2Kernel<2>;
    const double dp = 0.01, L = 1, R = 0.25, sigma = 2;
    const Vector c(0.5, 0.5, 0);
    const SolverSettings s = dropSettings(dp, sigma, L);
    ParticleFields f = box(s, dp, L, [&](const Vector& x) { return mag(x - c) < R; });
    CellList cells;
    cells.build(f.position, K::support * s.h0, s.periodic, 2);
    const RateInputs in = geometryInputs(f);
    std::vector<Vector> normal(f.size()), ace(f.size());
    surfaceTensionPass<K>(cells, f.position, in, s.h0, sigma, 2, normal.data(), ace.data());
    // The curvature weighted by |n| (the weight of each particle in the
    // force; on a lattice's staircase circle the local values scatter, large
    // at the steps' corners and zero along them), and the net inward force:
    // sum_i V_i rho_i a_i . (-r^) = sigma int kappa |n| dV = sigma 2 pi R / R.
    double sumKappa = 0, sumWeight = 0, inward = 0;
    int count = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        if (magSqr(normal[i]) == 0 || std::abs(mag(f.position[i] - c) - R) > 3 * s.h0)
        {
            continue;
        }
        // a = sigma kappa n / rho
        const double kappa = dot(ace[i], normal[i]) * 1000 / (sigma * magSqr(normal[i]));
        sumKappa += kappa * mag(normal[i]);
        sumWeight += mag(normal[i]);
        inward -= f.mass[i] * dot(ace[i], f.position[i] - c) / mag(f.position[i] - c);
        ++count;
    }
    ASSERT_GT(count, 100);
    std::cout << "measured: weighted mean curvature " << sumKappa / sumWeight << " (1/R = " << 1 / R
              << "), net inward force " << inward << " N/m (2 pi sigma = " << 2 * M_PI * sigma << ")\n";
    EXPECT_NEAR(sumKappa / sumWeight, 1 / R, 0.1 / R) << "weighted mean curvature";
    EXPECT_NEAR(inward, 2 * M_PI * sigma, 0.1 * 2 * M_PI * sigma) << "net inward force per unit depth";
    // Far from the interface there is no force.
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        if (std::abs(mag(f.position[i] - c) - R) > 3 * s.h0)
        {
            ASSERT_EQ(mag(ace[i]), 0.0) << "particle " << i;
        }
    }
}

// A square drop (side 0.2 m, 16 x 16 particles) in a periodic box relaxes
// towards a circle; its pressure rises by the Laplace jump sigma/R of the
// circle of the same area. Without surface tension it stays a square at
// rest.
TEST(SurfaceTension, aSquareDropRelaxesWithTheLaplacePressureJump)
{
    const double dp = 0.0125, L = 0.5, a = 0.2, sigma = 50;
    const Vector c(0.25, 0.25, 0);
    auto inSquare = [&](const Vector& x) { return std::abs(x.x - c.x) < a / 2 && std::abs(x.y - c.y) < a / 2; };
    const SolverSettings s = dropSettings(dp, sigma, L);
    SPHSystem sys(box(s, dp, L, inSquare), s);
    const double R = a / std::sqrt(M_PI);
    // The jump averaged over 0.3-0.6 s (the relaxed drop still rings at the
    // capillary period, about 0.4 s), every 20 steps.
    TimeStepLimits limits;
    limits.maxCo = 0.2;
    double t = 0, sumJump = 0, corner = 0;
    long n = 0;
    int samples = 0, nIn = 0, nOut = 0;
    while (t < 0.6)
    {
        t += sys.step(++n, t, limits, [](double dt) { return dt; }).deltaT;
        if (t < 0.3 || n % 20 != 0)
        {
            continue;
        }
        const ParticleFields f = sys.fieldsForWrite();
        double pIn = 0, pOut = 0;
        nIn = nOut = 0;
        corner = 0;
        for (std::size_t i = 0; i < f.size(); ++i)
        {
            const double r = mag(f.position[i] - c);
            if (f.phase[i] == 0 && r < 0.5 * R)
            {
                pIn += f.p[i];
                ++nIn;
            }
            if (f.phase[i] == 1 && r > 1.6 * R)
            {
                pOut += f.p[i];
                ++nOut;
            }
            if (f.phase[i] == 0)
            {
                corner = std::max(corner, r);
            }
        }
        sumJump += pIn / std::max(1, nIn) - pOut / std::max(1, nOut);
        ++samples;
    }
    ASSERT_GT(nIn, 10);
    ASSERT_GT(nOut, 100);
    ASSERT_GT(samples, 10);
    const double jump = sumJump / samples;
    std::cout << "measured: pressure jump " << jump << " Pa (sigma/R = " << sigma / R << "), farthest drop particle "
              << corner << " m (R = " << R << ")\n";
    EXPECT_NEAR(jump, sigma / R, 0.15 * sigma / R) << "Laplace: sigma/R = " << sigma / R;
    // The corners (at 0.141 m from the centre) have come in towards R = 0.113 m.
    EXPECT_LT(corner, 0.13) << "farthest drop particle";
}

TEST(SurfaceTension, offLeavesTheSquareAtRest)
{
    const double dp = 0.0125, L = 0.5, a = 0.2;
    const Vector c(0.25, 0.25, 0);
    auto inSquare = [&](const Vector& x) { return std::abs(x.x - c.x) < a / 2 && std::abs(x.y - c.y) < a / 2; };
    const SolverSettings s = dropSettings(dp, 0, L);
    SPHSystem sys(box(s, dp, L, inSquare), s);
    sph::testing::run(sys, 0.05);
    EXPECT_LT(sph::testing::maxFluidSpeed(sys.fields()), 1e-12);
}

// A circular drop set oscillating in its second mode (the initial velocity
// field of Morris 2000 and Adami et al. 2010) oscillates with Rayleigh's
// frequency of a 2-D drop in another fluid, omega^2 = n (n^2 - 1) sigma /
// ((rho_in + rho_out) R^3), n = 2: the period from the zero crossings of
// the drop's second-moment anisotropy Ixx - Iyy.
TEST(SurfaceTension, anOscillatingDropHasRayleighsPeriod)
{
    const double dp = 0.0125, L = 0.5, R = 0.1, sigma = 50, V0 = 0.5, r0 = 0.05;
    const Vector c(0.25, 0.25, 0);
    SolverSettings s = dropSettings(dp, sigma, L);
    for (int k = 0; k < 2; ++k)
    {
        s.phases.phase[k].mu = 1000 * 1e-3;  // light damping
    }
    ParticleFields f = box(s, dp, L, [&](const Vector& x) { return mag(x - c) < R; });
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        const Vector d = f.position[i] - c;
        const double r = std::max(mag(d), 1e-12), e = std::exp(-r / r0);
        f.U[i] = Vector(V0 * d.x / r0 * (1 - d.y * d.y / (r0 * r)) * e, -V0 * d.y / r0 * (1 - d.x * d.x / (r0 * r)) * e, 0);
    }
    SPHSystem sys(f, s);
    TimeStepLimits limits;
    limits.maxCo = 0.2;
    double t = 0, previous = 0;
    long n = 0;
    std::vector<double> crossings;
    auto anisotropy = [&]() {
        const ParticleFields& g = sys.fields();
        double a = 0;
        for (std::size_t i = 0; i < g.size(); ++i)
        {
            if (g.phase[i] == 0)
            {
                const Vector d = g.position[i] - c;
                a += d.x * d.x - d.y * d.y;
            }
        }
        return a;
    };
    previous = anisotropy();
    while (t < 1.2 && crossings.size() < 3)
    {
        t += sys.step(++n, t, limits, [](double dt) { return dt; }).deltaT;
        const double a = anisotropy();
        if ((a > 0) != (previous > 0))
        {
            crossings.push_back(t);
        }
        previous = a;
    }
    ASSERT_GE(crossings.size(), 3u) << "the drop did not oscillate";
    const double period = crossings[2] - crossings[0];  // two half periods
    const double omega = std::sqrt(6 * sigma / (2000 * R * R * R));
    std::cout << "measured: period " << period << " s (Rayleigh " << 2 * M_PI / omega << " s)\n";
    EXPECT_NEAR(period, 2 * M_PI / omega, 0.15 * 2 * M_PI / omega) << "Rayleigh: " << 2 * M_PI / omega << " s";
}
