// The multiphase model through the whole step: shifting and the variable
// smoothing length keep momentum in a periodic box, keep a stratified tank
// still, and a water-air tank (1:1000, gamma 7 and 1.4, the multiphase
// equation of state) stays still for 1 s.
#include "ParticleKind.H"
#include "SPHSystem.H"
#include "TaitEquationOfState.H"
#include "solverTestHelpers.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace sph;
using sph::testing::maxFluidSpeed;
using sph::testing::phaseWithB;
using sph::testing::run;

namespace
{

SolverSettings multiphaseSettings(bool shifting, bool variableH, double h0)
{
    SolverSettings s;
    s.features.dim = 2;
    s.features.viscosity = ViscosityChoice::artificial;
    s.features.momentum = MomentumChoice::multiphase;
    s.features.boundary = BoundaryChoice::dynamic;
    s.dimensions = 2;
    s.h0 = h0;
    s.shifting = shifting;
    s.variableSmoothingLength = variableH;
    return s;
}

// The unit periodic box of two phases (1000 and 1800 kg/m^3, c0 10 m/s,
// alpha 0.1) that the conservation tests step.
SolverSettings periodicTwoPhaseSettings(bool shifting, bool variableH, double h0)
{
    SolverSettings s = multiphaseSettings(shifting, variableH, h0);
    s.periodic.periodic = {{true, true, false}};
    s.periodic.min = Vector(0, 0, 0);
    s.periodic.max = Vector(1, 1, 0);
    s.phases.n = 2;
    const double B = 1000 * 100 / 7.0;
    s.phases.phase[0] = phaseWithB(1000, 7, B, 0.1);
    s.phases.phase[1] = phaseWithB(1800, 7, B, 0.1);
    s.phaseNames = {"light", "heavy"};
    return s;
}

// W x H tank, 3 wall layers below, at the sides and on top (closed: the
// instability cases are closed boxes, and a free surface would make h_var
// grow there, where the kernel is cut); phase 1 (heavy) below H/2, phase 0
// above, hydrostatic densities; walls take the phase of the fluid beside them.
ParticleFields stratifiedTank(const SolverSettings& s, double dp, double W, double H)
{
    ParticleFields f;
    f.phaseNames = s.phaseNames;
    const double g = -s.g.y;
    const double rhoL = s.phases[0].rho0, rhoH = s.phases[1].rho0;
    const int nx = static_cast<int>(std::lround(W / dp)), ny = static_cast<int>(std::lround(H / dp));
    for (int j = -3; j < ny + 3; ++j)
        for (int i = -3; i < nx + 3; ++i)
        {
            const Vector x((i + 0.5) * dp, (j + 0.5) * dp, 0);
            const bool wall = i < 0 || i >= nx || j < 0 || j >= ny;
            const int ph = x.y < H / 2 ? 1 : 0;
            const double p = x.y > H / 2 ? rhoL * g * (H - x.y) : rhoL * g * H / 2 + rhoH * g * (H / 2 - x.y);
            const PhaseConstants& c = s.phases[ph];
            const double rho = TaitEquationOfState(c.rho0, c.gamma, c.B).density(p);
            f.append(x, Vector(), rho, p, c.rho0 * dp * dp, s.h0, ph,
                     static_cast<int>(wall ? ParticleKind::wall : ParticleKind::fluid));
        }
    return f;
}

// The 1:2 tank's settings: 0.2 m x 0.2 m, dp 0.01 m, g = 9.81 m/s^2 down,
// 500 over 1000 kg/m^3, c0 fifteen times sqrt(g H).
const double tankDp = 0.01, tankH = 0.2, tankW = 0.2;

SolverSettings stratifiedTankSettings(bool shifting, bool variableH)
{
    SolverSettings s = multiphaseSettings(shifting, variableH, 1.3 * tankDp);
    s.g = Vector(0, -9.81, 0);
    const double c0 = 10 * std::sqrt(9.81 * tankH) * 1.5;
    const double B = c0 * c0 * 1000 / 7;
    s.phases.n = 2;
    s.phases.phase[0] = phaseWithB(500, 7, B, 0.1);
    s.phases.phase[1] = phaseWithB(1000, 7, B, 0.1);
    s.phaseNames = {"light", "heavy"};
    return s;
}

// The tank's largest fluid speed over 1 s, in units of sqrt(g H).
double peakSpeedOverOneSecond(const SolverSettings& s)
{
    SPHSystem sys(stratifiedTank(s, tankDp, tankW, tankH), s);
    double uPeak = 0;
    for (int k = 0; k < 10; ++k)
    {
        run(sys, 0.1);
        uPeak = std::max(uPeak, maxFluidSpeed(sys.fields()));
    }
    return uPeak / std::sqrt(9.81 * tankH);
}

} // namespace

class MultiphaseMomentum : public ::testing::TestWithParam<std::tuple<bool, bool, TimeScheme>>
{
};

TEST_P(MultiphaseMomentum, isConservedInAPeriodicBox)
{
    const double dp = 0.05;
    SolverSettings s = periodicTwoPhaseSettings(std::get<0>(GetParam()), std::get<1>(GetParam()), 1.3 * dp);
    s.timeScheme = std::get<2>(GetParam());
    s.smoothingLengthCoeffs.epsilon = 0.5;  // a clear difference of h between the phases
    SPHSystem sys(sph::testing::disorderedTwoPhaseBox(s, 11, 0.5, s.h0), s);
    const auto [before, scale] = sph::testing::momentumAndScale(sys.fields());
    run(sys, 0.05);
    const Vector after = sph::testing::momentumAndScale(sys.fields()).first;
    // h_ij = (h_i + h_j)/2 keeps each pair force antisymmetric; shifting moves
    // positions only.
    EXPECT_NEAR(after.x, before.x, 1e-12 * scale);
    EXPECT_NEAR(after.y, before.y, 1e-12 * scale);
    if (s.variableSmoothingLength)
    {
        // h really varies: the heavy phase's shorter than the light one's.
        double hHeavy = 0, hLight = 0;
        int nHeavy = 0, nLight = 0;
        for (std::size_t i = 0; i < sys.size(); ++i)
        {
            (sys.fields().phase[i] == 1 ? hHeavy : hLight) += sys.fields().h[i];
            ++(sys.fields().phase[i] == 1 ? nHeavy : nLight);
        }
        EXPECT_LT(hHeavy / nHeavy, 0.95 * s.h0);
        EXPECT_GT(hLight / nLight, 1.05 * s.h0);
    }
}

INSTANTIATE_TEST_SUITE_P(Solver, MultiphaseMomentum,
                         ::testing::Values(std::make_tuple(true, false, TimeScheme::symplectic),
                                           std::make_tuple(false, true, TimeScheme::symplectic),
                                           std::make_tuple(true, true, TimeScheme::verlet)));

// The 1:2 stratified tank of tests/solver/testSPHSystem.C, closed, over 1 s.
// Shifting alone keeps it as still as the standard model (measured 0.05 %
// of sqrt(g H)). The variable smoothing length without grad-h terms is not
// energy conserving: a still tank develops a slow circulation whose size
// grows with epsilon (doc/sphSchemes.md: measured peaks 0.16 % at epsilon
// 0.02, 0.7 % at 0.1, 1.4 % at 0.5); 0.1 is the default.
class StratifiedTank : public ::testing::TestWithParam<std::tuple<bool, bool, double>>
{
};

TEST_P(StratifiedTank, staysStill)
{
    const SolverSettings s = stratifiedTankSettings(std::get<0>(GetParam()), std::get<1>(GetParam()));
    const double peak = peakSpeedOverOneSecond(s);
    EXPECT_LT(peak, std::get<2>(GetParam())) << "peak speed " << peak << " sqrt(g H)";
}

INSTANTIATE_TEST_SUITE_P(Solver, StratifiedTank,
                         ::testing::Values(std::make_tuple(true, false, 0.002), std::make_tuple(false, true, 0.01),
                                           std::make_tuple(true, true, 0.01)));

// The same tank with a hydrostatic background split off the momentum
// equation's pressure (BackgroundPressure.H), at the upper (light) phase's
// density: the pair terms see p - p_b (0 in the light layer, up to 490 Pa
// at the bottom, instead of 0 to 1,470 Pa), each fluid particle gets
// -(rhoRef / rho) g besides g. Still to the same bound as without it; a
// wrong sign or a missing term would accelerate the fluid by g or more.
// (At the mean density, 750, p - p_b is negative in the light layer, down
// to -245 Pa, and the tank's spurious motion grew to 1 % of sqrt(g H):
// particles under tension.)
static SolverSettings backgroundTankSettings()
{
    SolverSettings s = stratifiedTankSettings(false, false);
    s.features.momentum = MomentumChoice::standard;
    s.backgroundPressure = true;
    s.background.rhoRef = 500;
    s.background.origin = Vector(0, tankH, 0);
    s.background.g = s.g;
    return s;
}

TEST(BackgroundPressure, keepsAStratifiedTankStill)
{
    const SolverSettings s = backgroundTankSettings();
    EXPECT_NEAR(backgroundPressureAt(s.background, Vector(0.1, 0, 0)), 500 * 9.81 * tankH, 1e-9);
    const double peak = peakSpeedOverOneSecond(s);
    EXPECT_LT(peak, 0.002) << "peak speed " << peak << " sqrt(g H)";
}

// The same tank with the background in two layers, 500 above the interface
// and 1000 below it (backgroundPressure's lower): p_b is the tank's whole
// hydrostatic field, continuous at the interface, so the pair terms see
// only the departures from it. Still to the same bound; a p_b and an
// acceleration that disagreed on the layers (one of them taking rhoRef
// below the interface) would push the heavy fluid by g/2.
TEST(BackgroundPressure, inTwoLayersKeepsAStratifiedTankStill)
{
    SolverSettings s = backgroundTankSettings();
    s.background.layered = true;
    s.background.rhoLower = 1000;
    s.background.lowerStart = Vector(0, tankH / 2, 0);
    const double g = 9.81;
    // the tank's hydrostatic field, and the accelerations on either side
    EXPECT_NEAR(backgroundPressureAt(s.background, Vector(0.05, 0.15, 0)), 500 * g * 0.05, 1e-9);
    EXPECT_NEAR(backgroundPressureAt(s.background, Vector(0.05, 0.1 + 1e-12, 0)), 500 * g * 0.1, 1e-6);
    EXPECT_NEAR(backgroundPressureAt(s.background, Vector(0.05, 0.1 - 1e-12, 0)), 500 * g * 0.1, 1e-6);
    EXPECT_NEAR(backgroundPressureAt(s.background, Vector(0.05, 0.0, 0)), 500 * g * 0.1 + 1000 * g * 0.1, 1e-9);
    EXPECT_NEAR(backgroundPressureAcceleration(s.background, Vector(0, 0.15, 0), 500).y, g, 1e-12);
    EXPECT_NEAR(backgroundPressureAcceleration(s.background, Vector(0, 0.05, 0), 1000).y, g, 1e-12);
    const double peak = peakSpeedOverOneSecond(s);
    EXPECT_LT(peak, 0.002) << "peak speed " << peak << " sqrt(g H)";
}

class WaterAirTank : public ::testing::TestWithParam<bool>
{
};

TEST_P(WaterAirTank, staysStillForOneSecond)
{
    // Water below, air above (1:1000), gamma 7 and 1.4, B of the air matched
    // to the water's (eq. 13): the air's sound speed is sqrt(1000 * 1.4 / 7)
    // = 14 times the water's, and sets the time step.
    const double dp = 0.01, H = 0.1, W = 0.1;
    // h_var is left out: at 1:1000 lambda would sit on its bounds (a factor
    // 4 in h across the interface), which stirs the tank (doc/sphSchemes.md).
    SolverSettings s = multiphaseSettings(GetParam(), false, 1.3 * dp);
    s.g = Vector(0, -9.81, 0);
    const double c0 = 10 * std::sqrt(9.81 * H) * 1.5;
    const double B = c0 * c0 * 1000 / 7;
    s.phases.n = 2;
    s.phases.phase[0] = phaseWithB(1, 1.4, B, 0.1);
    s.phases.phase[1] = phaseWithB(1000, 7, B, 0.1);
    s.phaseNames = {"air", "water"};
    SPHSystem sys(stratifiedTank(s, dp, W, H), s);
    run(sys, 1.0);
    const double uMax = maxFluidSpeed(sys.fields()), uRef = std::sqrt(9.81 * H);
    EXPECT_LT(uMax, 0.01 * uRef) << "max speed " << uMax << " m/s";
}

INSTANTIATE_TEST_SUITE_P(Solver, WaterAirTank, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "shifting" : "noShifting"; });

// XSPH advection through the whole step (XsphAdvection.H): it moves
// positions only, so momentum is kept as without it; its pair weight is
// symmetric, so the particles' mass-weighted displacement is still the
// momentum times the time (sum m_i dx_i = P t to round-off, whatever the
// smoothing does to each path); and it does change the paths.
TEST(XsphAdvection, movesTheCentreOfMassWithTheMomentumAndChangesThePaths)
{
    const double dp = 0.05;
    const SolverSettings s = periodicTwoPhaseSettings(false, false, 1.3 * dp);
    ParticleFields start = sph::testing::disorderedTwoPhaseBox(s, 11, 0.5, s.h0);
    start.extraVectors["x0"] = start.position;
    start.extraScalars["id"].resize(start.size());
    for (std::size_t i = 0; i < start.size(); ++i)
    {
        start.extraScalars["id"][i] = static_cast<double>(i);
    }
    // the shortest periodic image of a displacement
    const auto image = [](Vector d) {
        d.x -= std::round(d.x);
        d.y -= std::round(d.y);
        return d;
    };
    // final positions by id
    const auto endPositions = [&](const SPHSystem& sys) {
        std::vector<Vector> x(sys.size());
        for (std::size_t i = 0; i < sys.size(); ++i)
        {
            x[static_cast<std::size_t>(sys.fields().extraScalars.at("id")[i])] = sys.fields().position[i];
        }
        return x;
    };

    SolverSettings sx = s;
    sx.xsph = true;
    sx.xsphEpsilon = 1;
    SPHSystem with(start, sx), without(start, s);
    const auto [P, scale] = sph::testing::momentumAndScale(with.fields());
    const double t = run(with, 0.05);
    run(without, 0.05);
    const auto [Pend, scaleEnd] = sph::testing::momentumAndScale(with.fields());
    EXPECT_NEAR(Pend.x, P.x, 1e-12 * scale);
    EXPECT_NEAR(Pend.y, P.y, 1e-12 * scale);

    Vector moved;
    double mass = 0;
    const ParticleFields& f = with.fields();
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        moved += f.mass[i] * image(f.position[i] - f.extraVectors.at("x0")[i]);
        mass += f.mass[i];
    }
    const double travel = scale / mass * t;  // the displacement of the mean speed
    EXPECT_NEAR(moved.x, P.x * t, 1e-9 * mass * travel);
    EXPECT_NEAR(moved.y, P.y * t, 1e-9 * mass * travel);

    const std::vector<Vector> a = endPositions(with), b = endPositions(without);
    double largest = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        largest = std::max(largest, mag(image(a[i] - b[i])));
    }
    EXPECT_GT(largest, 1e-3 * dp) << "XSPH changed no path";
}
