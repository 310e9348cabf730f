// precision float: the rates' pair terms in single precision, the state in
// double. The float loop is the one compiled for it (its key says so), it
// agrees with double to float accuracy on a disordered periodic two-phase
// box, it is not simply the double loop (the results differ), and momentum
// stays conserved to float round-off (the pair forces stay antisymmetric).
#include "SPHSystem.H"
#include "TaitEquationOfState.H"
#include "solverTestHelpers.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace sph;

namespace
{

SolverSettings periodicBox(PrecisionChoice precision, ViscosityChoice viscosity)
{
    SolverSettings s;
    s.features.dim = 2;
    s.features.viscosity = viscosity;
    s.features.momentum = MomentumChoice::multiphase;
    s.features.precision = precision;
    s.dimensions = 2;
    s.periodic.periodic = {{true, true, false}};
    s.periodic.min = Vector(0, 0, 0);
    s.periodic.max = Vector(1, 1, 0);
    s.phases.n = 2;
    s.phases.phase[0] = sph::testing::phaseWithB(1000, 7, TaitEquationOfState::bFromSoundSpeed(10, 1000, 7), 0.1, 1e-3);
    s.phases.phase[1] = sph::testing::phaseWithB(1500, 7, TaitEquationOfState::bFromSoundSpeed(10, 1500, 7), 0.1, 2e-3);
    s.phaseNames = {"a", "b"};
    return s;
}

ParticleFields disorderedParticles(const SolverSettings& s)
{
    return sph::testing::disorderedTwoPhaseBox(s, 11, 0.1, 1.3 * 0.05);
}

class FloatPrecision : public ::testing::TestWithParam<ViscosityChoice>
{
};

} // namespace

TEST_P(FloatPrecision, agreesWithDoubleToFloatAccuracy)
{
    const SolverSettings sd = periodicBox(PrecisionChoice::doublePrecision, GetParam());
    const SolverSettings sf = periodicBox(PrecisionChoice::floatPrecision, GetParam());
    SPHSystem d(disorderedParticles(sd), sd), f(disorderedParticles(sf), sf);
    EXPECT_NE(f.evaluator().key().name().find("precision:float"), std::string::npos) << f.evaluator().key().name();
    EXPECT_NE(d.evaluator().key().name().find("precision:double"), std::string::npos);

    // the same 20 fixed steps on both
    TimeStepLimits fixed;
    fixed.adjust = false;
    fixed.fixedDeltaT = 2e-4;
    for (long k = 1; k <= 20; ++k)
    {
        d.step(k, 0.0, fixed, [](double dt) { return dt; });
        f.step(k, 0.0, fixed, [](double dt) { return dt; });
    }
    const double uMax = sph::testing::maxFluidSpeed(d.fields());
    double du = 0, dx = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
    {
        du = std::max(du, mag(d.fields().U[i] - f.fields().U[i]) / uMax);
        dx = std::max(dx, mag(d.fields().position[i] - f.fields().position[i]) / 0.05);
    }
    EXPECT_LT(du, 1e-4) << "float pair terms drifted from double";
    EXPECT_LT(dx, 1e-6);
    EXPECT_GT(du, 1e-12) << "the float loop gave double's result: was it run?";

    const auto before = sph::testing::momentumAndScale(disorderedParticles(sf));
    const auto after = sph::testing::momentumAndScale(f.fields());
    EXPECT_NEAR(after.first.x, before.first.x, 1e-5 * before.second);
    EXPECT_NEAR(after.first.y, before.first.y, 1e-5 * before.second);
}

INSTANTIATE_TEST_SUITE_P(Solver, FloatPrecision,
                         ::testing::Values(ViscosityChoice::artificial, ViscosityChoice::laminarHarmonicCorrected));
