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

} // namespace

class MultiphaseMomentum : public ::testing::TestWithParam<std::tuple<bool, bool, TimeScheme>>
{
};

TEST_P(MultiphaseMomentum, isConservedInAPeriodicBox)
{
    const double dp = 0.05;
    SolverSettings s = multiphaseSettings(std::get<0>(GetParam()), std::get<1>(GetParam()), 1.3 * dp);
    s.timeScheme = std::get<2>(GetParam());
    s.smoothingLengthCoeffs.epsilon = 0.5;  // a clear difference of h between the phases
    s.periodic.periodic = {{true, true, false}};
    s.periodic.min = Vector(0, 0, 0);
    s.periodic.max = Vector(1, 1, 0);
    s.phases.n = 2;
    const double B = 1000 * 100 / 7.0;
    s.phases.phase[0] = phaseWithB(1000, 7, B, 0.1);
    s.phases.phase[1] = phaseWithB(1800, 7, B, 0.1);
    s.phaseNames = {"light", "heavy"};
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
    const double dp = 0.01, H = 0.2, W = 0.2;
    SolverSettings s = multiphaseSettings(std::get<0>(GetParam()), std::get<1>(GetParam()), 1.3 * dp);
    s.g = Vector(0, -9.81, 0);
    const double c0 = 10 * std::sqrt(9.81 * H) * 1.5;
    const double B = c0 * c0 * 1000 / 7;
    s.phases.n = 2;
    s.phases.phase[0] = phaseWithB(500, 7, B, 0.1);
    s.phases.phase[1] = phaseWithB(1000, 7, B, 0.1);
    s.phaseNames = {"light", "heavy"};
    SPHSystem sys(stratifiedTank(s, dp, W, H), s);
    const double uRef = std::sqrt(9.81 * H);
    double uPeak = 0;
    for (int k = 0; k < 10; ++k)
    {
        run(sys, 0.1);
        uPeak = std::max(uPeak, maxFluidSpeed(sys.fields()));
    }
    EXPECT_LT(uPeak, std::get<2>(GetParam()) * uRef) << "peak speed " << uPeak / uRef << " sqrt(g H)";
}

INSTANTIATE_TEST_SUITE_P(Solver, StratifiedTank,
                         ::testing::Values(std::make_tuple(true, false, 0.002), std::make_tuple(false, true, 0.01),
                                           std::make_tuple(true, true, 0.01)));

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
