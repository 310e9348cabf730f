// Short runs of the particle system without files: a still two-layer tank
// stays still, momentum is conserved in a periodic box, mass is constant,
// and a broken state stops the step with the particle named.
#include "ParticleKind.H"
#include "SPHSystem.H"
#include "TaitEquationOfState.H"
#include "TimeSchemeUpdates.H"
#include "solverTestHelpers.H"
#include "error.H"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

using namespace sph;
using sph::testing::maxFluidSpeed;
using sph::testing::run;

namespace
{

PhaseConstants phase(double rho0, double c0, double nu, double alpha)
{
    PhaseConstants p = sph::testing::phaseWithB(rho0, 7, TaitEquationOfState::bFromSoundSpeed(c0, rho0, 7), alpha, nu);
    p.c0 = c0;  // exactly the given one, not its round trip through B
    return p;
}

SolverSettings settings2D(ViscosityChoice v, MomentumChoice m, BoundaryChoice b)
{
    SolverSettings s;
    s.features.dim = 2;
    s.features.viscosity = v;
    s.features.momentum = m;
    s.features.boundary = b;
    s.dimensions = 2;
    return s;
}

// A tank W x H with 3 wall layers; heavy fluid below H/2, light above, at rest
// with hydrostatic densities.
ParticleFields twoLayerTank(const SolverSettings& s, double dp, double W, double H)
{
    ParticleFields f;
    f.phaseNames = s.phaseNames;
    const double g = -s.g.y;
    const int nx = static_cast<int>(std::lround(W / dp)), ny = static_cast<int>(std::lround(H / dp));
    for (int j = -3; j < ny + 3; ++j)
    {
        for (int i = -3; i < nx + 3; ++i)
        {
            const Vector x((i + 0.5) * dp, (j + 0.5) * dp, 0);
            const bool wall = i < 0 || i >= nx || j < 0;
            if (j >= ny)
            {
                continue;  // open top
            }
            const int ph = x.y < H / 2 ? 1 : 0;
            const PhaseConstants& c = s.phases[ph];
            const double rhoL = s.phases[0].rho0, rhoH = s.phases[1].rho0;
            double p = x.y > H / 2 ? rhoL * g * (H - x.y) : rhoL * g * H / 2 + rhoH * g * (H / 2 - x.y);
            if (wall && x.y < 0)
            {
                p = rhoL * g * H / 2 + rhoH * g * (H / 2 - x.y);
            }
            const double rho = TaitEquationOfState(c.rho0, c.gamma, c.B).density(p);
            f.append(x, Vector(), rho, p, c.rho0 * dp * dp, 1.3 * dp, ph,
                     static_cast<int>(wall ? ParticleKind::wall : ParticleKind::fluid));
        }
    }
    return f;
}

} // namespace

class StillTank : public ::testing::TestWithParam<std::tuple<MomentumChoice, BoundaryChoice>>
{
};

TEST_P(StillTank, twoLayersStayStill)
{
    SolverSettings s = settings2D(ViscosityChoice::artificial, std::get<0>(GetParam()), std::get<1>(GetParam()));
    s.g = Vector(0, -9.81, 0);
    const double H = 0.2, W = 0.2, dp = 0.01;
    const double c0 = 10 * std::sqrt(9.81 * H) * 1.5;
    s.phases.n = 2;
    s.phases.phase[0] = phase(500, c0, 0, 0.1);   // light, on top
    s.phases.phase[1] = phase(1000, c0, 0, 0.1);  // heavy, below
    s.phaseNames = {"light", "heavy"};
    SPHSystem sys(twoLayerTank(s, dp, W, H), s);
    // Mass and particle count by phase and kind: a step that reorders the
    // particles, or drops or relabels one, changes them.
    auto inventory = [](const ParticleFields& f) {
        std::map<std::pair<int, int>, std::pair<std::size_t, double>> byPhaseAndKind;
        for (std::size_t i = 0; i < f.size(); ++i)
        {
            auto& entry = byPhaseAndKind[{f.phase[i], f.kind[i]}];
            ++entry.first;
            entry.second += f.mass[i];
        }
        return byPhaseAndKind;
    };
    const auto before = inventory(sys.fields());
    ASSERT_EQ(before.size(), 4u) << "two phases, each with fluid and wall particles";
    run(sys, 0.3);
    const double uRef = std::sqrt(9.81 * H);
    // Measured: at most 0.3 % of sqrt(g H) at t = 0.3 s for every variant
    // here; eq. 12 with eq. 7's continuity grew to 36 % (an interface
    // instability), a wrong pressure term or wall does likewise.
    EXPECT_LT(maxFluidSpeed(sys.fields()), 0.01 * uRef);
    const auto after = inventory(sys.fields());
    ASSERT_EQ(after.size(), before.size());
    for (const auto& [key, countAndMass] : before)
    {
        // Particles are neither made, lost nor relabelled; only the
        // summation order of the masses may change.
        EXPECT_EQ(after.at(key).first, countAndMass.first) << "phase " << key.first << ", kind " << key.second;
        EXPECT_NEAR(after.at(key).second, countAndMass.second, 1e-13 * countAndMass.second)
            << "phase " << key.first << ", kind " << key.second;
    }
    // No particle left the tank.
    for (std::size_t i = 0; i < sys.size(); ++i)
    {
        EXPECT_GT(sys.fields().position[i].y, -0.031);
    }
}

INSTANTIATE_TEST_SUITE_P(Solver, StillTank,
                         ::testing::Values(std::make_tuple(MomentumChoice::multiphase, BoundaryChoice::dynamic),
                                           std::make_tuple(MomentumChoice::standard, BoundaryChoice::dynamic),
                                           std::make_tuple(MomentumChoice::multiphase, BoundaryChoice::noSlip),
                                           std::make_tuple(MomentumChoice::standard, BoundaryChoice::noSlip)));

class PeriodicMomentum : public ::testing::TestWithParam<std::tuple<ViscosityChoice, MomentumChoice, TimeScheme>>
{
};

TEST_P(PeriodicMomentum, isConservedWithoutWalls)
{
    SolverSettings s = settings2D(std::get<0>(GetParam()), std::get<1>(GetParam()), BoundaryChoice::dynamic);
    s.timeScheme = std::get<2>(GetParam());
    const double dp = 0.05;
    s.periodic.periodic = {{true, true, false}};
    s.periodic.min = Vector(0, 0, 0);
    s.periodic.max = Vector(1, 1, 0);
    s.phases.n = 2;
    s.phases.phase[0] = phase(1000, 10, 1e-3, 0.1);
    s.phases.phase[1] = phase(1500, 10, 2e-3, 0.1);
    s.phaseNames = {"a", "b"};
    SPHSystem sys(sph::testing::disorderedTwoPhaseBox(s, 7, 0.1, 1.3 * dp), s);
    const auto before = sph::testing::momentumAndScale(sys.fields());
    run(sys, 0.05);
    const auto after = sph::testing::momentumAndScale(sys.fields());
    EXPECT_NEAR(after.first.x, before.first.x, 1e-12 * before.second);
    EXPECT_NEAR(after.first.y, before.first.y, 1e-12 * before.second);
}

INSTANTIATE_TEST_SUITE_P(
    Solver, PeriodicMomentum,
    ::testing::Values(std::make_tuple(ViscosityChoice::artificial, MomentumChoice::standard, TimeScheme::symplectic),
                      std::make_tuple(ViscosityChoice::laminarHarmonic, MomentumChoice::multiphase, TimeScheme::symplectic),
                      std::make_tuple(ViscosityChoice::laminarArithmetic, MomentumChoice::standard, TimeScheme::verlet)));

TEST(SPHSystem, brokenStateNamesTheParticle)
{
    SolverSettings s = settings2D(ViscosityChoice::artificial, MomentumChoice::standard, BoundaryChoice::dynamic);
    s.phases.n = 1;
    s.phases.phase[0] = phase(1000, 10, 0, 0.1);
    s.phaseNames = {"water"};
    ParticleFields f;
    f.phaseNames = s.phaseNames;
    for (int i = 0; i < 10; ++i)
    {
        f.append(Vector(0.01 * i, 0, 0), Vector(), 1000, 0, 0.1, 0.013, 0, 0);
    }
    f.U[3] = Vector(NAN, 0, 0);
    SPHSystem sys(f, s);
    TimeStepLimits limits;
    try
    {
        sys.step(1, 0.0, limits, [](double dt) { return dt; });
        FAIL() << "a NaN velocity went through";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(e.message().find("Particle"), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("fluid"), std::string::npos) << e.message();
    }
}

TEST(SPHSystem, unsupportedCombinationListsTheSupportedOnes)
{
    FeatureKey k;
    k.dim = 4;
    try
    {
        makeRateEvaluator(k);
        FAIL();
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(e.message().find("2D kernel:wendlandC2"), std::string::npos);
        EXPECT_NE(e.message().find("3D kernel:wendlandC4"), std::string::npos);
    }
    EXPECT_EQ(supportedFeatureKeys().size(), 720u);  // 2 dimensions x 3 kernels x 120 (both precisions)
}

// 3-D: a still water column in a box of dynamic-boundary walls, and momentum
// in a triply periodic box, through the 3-D particle loops.
// The still column's largest fluid speed after 0.15 s, as a share of sqrt(g H).
static double stillTank3DSpeed(KernelChoice kernel)
{
    SolverSettings s = settings2D(ViscosityChoice::artificial, MomentumChoice::standard, BoundaryChoice::dynamic);
    s.features.dim = 3;
    s.features.kernel = kernel;
    s.dimensions = 3;
    s.g = Vector(0, 0, -9.81);
    const double dp = 0.02, H = 0.12;
    const int n = static_cast<int>(std::lround(H / dp));
    const double c0 = 10 * std::sqrt(9.81 * H) * 1.5;
    s.phases.n = 1;
    s.phases.phase[0] = phase(1000, c0, 0, 0.1);
    s.phaseNames = {"water"};
    ParticleFields f;
    f.phaseNames = s.phaseNames;
    const TaitEquationOfState eos(1000, 7, s.phases[0].B);
    for (int k = -3; k < n; ++k)
        for (int j = -3; j < n + 3; ++j)
            for (int i = -3; i < n + 3; ++i)
            {
                const Vector x((i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp);
                const bool wall = i < 0 || j < 0 || k < 0 || i >= n || j >= n;
                const double p = 1000 * 9.81 * (H - x.z);
                f.append(x, Vector(), eos.density(p), p, 1000 * dp * dp * dp, 1.3 * dp, 0,
                         static_cast<int>(wall ? ParticleKind::wall : ParticleKind::fluid));
            }
    SPHSystem sys(f, s);
    EXPECT_EQ(sys.evaluator().key().dim, 3);
    EXPECT_EQ(sys.evaluator().key().kernel, kernel);
    run(sys, 0.15);
    return maxFluidSpeed(sys.fields()) / std::sqrt(9.81 * H);
}

TEST(SPHSystem3D, stillTankStaysStill)
{
    // Measured 0.06 % of sqrt(g H); a 3-D kernel normalised as 2-D, or a
    // missing z neighbour layer, sends the column flying.
    EXPECT_LT(stillTank3DSpeed(KernelChoice::wendlandC2), 0.02);
}

TEST(SPHSystem3D, stillTankStaysStillWithTheWendlandC4Kernel)
{
    // The 3-D C4 normalisation (495/(256 pi h^3)) through the solver's loops.
    EXPECT_LT(stillTank3DSpeed(KernelChoice::wendlandC4), 0.02);
}

TEST(SPHSystem3D, momentumIsConservedInAPeriodicBox)
{
    SolverSettings s = settings2D(ViscosityChoice::laminarHarmonic, MomentumChoice::multiphase, BoundaryChoice::dynamic);
    s.features.dim = 3;
    s.dimensions = 3;
    s.periodic.periodic = {{true, true, true}};
    s.periodic.min = Vector(0, 0, 0);
    s.periodic.max = Vector(0.4, 0.4, 0.4);
    s.phases.n = 1;
    s.phases.phase[0] = phase(1000, 10, 1e-3, 0);
    s.phaseNames = {"a"};
    ParticleFields f;
    f.phaseNames = s.phaseNames;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    const double dp = 0.05;
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i)
            {
                f.append(Vector((i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp), Vector(u(rng), u(rng), u(rng)), 1000, 0,
                         1000 * dp * dp * dp, 1.3 * dp, 0, 0);
            }
    SPHSystem sys(f, s);
    const auto [before, scale] = sph::testing::momentumAndScale(sys.fields());
    run(sys, 0.02);
    const Vector after = sph::testing::momentumAndScale(sys.fields()).first;
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_NEAR(after[a], before[a], 1e-12 * scale) << "component " << a;
    }
}

// Density diffusion in a still tank, through the whole loop: Fourtakas et
// al.'s form removes the hydrostatic part of the density difference,
// Molteni and Colagrossi's acts on all of it. Over 0.3 s both stay below
// 0.12 % of sqrt(g H) (measured: 0.078 and 0.113 %); a sign error in the
// term would pump the column within a few hundred steps.
class DiffusionTank : public ::testing::TestWithParam<std::tuple<DiffusionChoice, double>>
{
};

TEST_P(DiffusionTank, staysStill)
{
    SolverSettings s = settings2D(ViscosityChoice::artificial, MomentumChoice::standard, BoundaryChoice::dynamic);
    s.features.diffusion = std::get<0>(GetParam());
    s.densityDiffusionDelta = 0.1;
    s.g = Vector(0, -9.81, 0);
    const double H = 0.2, W = 0.2, dp = 0.01;
    const double c0 = 10 * std::sqrt(9.81 * H) * 1.5;
    s.phases.n = 2;
    s.phases.phase[0] = phase(1000, c0, 0, 0.1);
    s.phases.phase[1] = phase(1000, c0, 0, 0.1);
    s.phaseNames = {"top", "bottom"};
    SPHSystem sys(twoLayerTank(s, dp, W, H), s);
    run(sys, 0.3);
    EXPECT_LT(maxFluidSpeed(sys.fields()), std::get<1>(GetParam()) * std::sqrt(9.81 * H));
}

INSTANTIATE_TEST_SUITE_P(Solver, DiffusionTank,
                         ::testing::Values(std::make_tuple(DiffusionChoice::fourtakas, 0.005),
                                           std::make_tuple(DiffusionChoice::molteni, 0.005)));

// The search radius is the support with the neighbourListSkin slack; a short
// period keeps what slack it can (2.5 radii must fit the period).
TEST(SearchRadius, followsTheSkinAndThePeriod)
{
    SolverSettings s;
    s.dimensions = 2;
    s.neighbourListSkin = 0.2;
    EXPECT_DOUBLE_EQ(searchRadiusFor(s, 2.0, 0.01), 1.2 * 2.0 * 0.01);
    s.neighbourListSkin = 0;
    EXPECT_DOUBLE_EQ(searchRadiusFor(s, 2.0, 0.01), 2.0 * 0.01);
    s.neighbourListSkin = 0.2;
    s.periodic.periodic[0] = true;
    s.periodic.min = Vector(0, 0, 0);
    s.periodic.max = Vector(0.055, 1, 0);
    EXPECT_DOUBLE_EQ(searchRadiusFor(s, 2.0, 0.01), (1 - 1e-12) * 0.055 / 2.5);
}

// Verlet's Euler steps: the interval given, or shorter where the step is a
// sizeable part of the viscous limit (the leapfrog's parasitic mode grows
// under diffusion).
TEST(VerletEulerInterval, shortensOnlyNearTheViscousLimit)
{
    EXPECT_EQ(verletEulerInterval(40, 1e-4, 0), 40) << "no laminar viscosity";
    EXPECT_EQ(verletEulerInterval(40, 1e-8, 1e-4), 40) << "far below the viscous limit";
    // The two-phase Poiseuille case at maxCo 0.2 (q = 0.565): every second
    // step, which runs it as accurately as the symplectic scheme; 10 drifted
    // by 11 % and 40 blew up (doc/sphSchemes.md).
    EXPECT_EQ(verletEulerInterval(40, 2.26244e-4, 4.0e-4), 2);
    // At maxCo 0.1 (q = 0.28): 9; 10 was still accurate there, 40 was not.
    EXPECT_EQ(verletEulerInterval(40, 1.13e-4, 4.0e-4), 9);
    // At the limit itself every step is an Euler step.
    EXPECT_EQ(verletEulerInterval(40, 4e-4, 4e-4), 1);
    // Never longer than asked.
    EXPECT_EQ(verletEulerInterval(5, 1.13e-4, 4.0e-4), 5);
}
