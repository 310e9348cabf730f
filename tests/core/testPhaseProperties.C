// constant/phaseProperties: per-phase Tait (eq. 11) and the multiphase
// equation of state (eq. 13) with B matched to the heaviest phase, for the
// paper's 1:2 ratios and water-air 1:1000 with gamma 7 and 1.4.
#include "PhaseProperties.H"
#include "TaitEquationOfState.H"
#include "error.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

TEST(PhaseProperties, taitTakesEachPhasesOwnSoundSpeed)
{
    const PhaseProperties p(Dictionary::parse(
        "phases (light heavy);\nlight { rho0 1000; c0 20; gamma 7; }\nheavy { rho0 1800; c0 30; gamma 7; }\n", "pp"));
    EXPECT_EQ(p.equationOfState(), EquationOfStateChoice::tait);
    EXPECT_DOUBLE_EQ(p[0].B, 20.0 * 20 * 1000 / 7);
    EXPECT_DOUBLE_EQ(p[1].B, 30.0 * 30 * 1800 / 7);
    EXPECT_DOUBLE_EQ(p[1].c0, 30);
}

TEST(PhaseProperties, multiphaseTaitMatchesTheHeaviestB)
{
    const PhaseProperties p(Dictionary::parse("equationOfState multiphaseTait;\nphases (light heavy);\n"
                                              "light { rho0 1000; gamma 7; }\nheavy { rho0 1800; c0 30; gamma 7; }\n",
                                              "pp"));
    const double B = 30.0 * 30 * 1800 / 7;
    EXPECT_DOUBLE_EQ(p[0].B, B);
    EXPECT_DOUBLE_EQ(p[1].B, B);
    EXPECT_NEAR(p[0].c0, std::sqrt(B * 7 / 1000), 1e-12);
    EXPECT_DOUBLE_EQ(p[1].c0, 30);
    // The same pressure at each phase's reference density: zero; and the
    // same B: equal pressures for equal relative compressions.
    const TaitEquationOfState l(1000, 7, p[0].B), h(1800, 7, p[1].B);
    EXPECT_EQ(l.pressure(1000), 0.0);
    EXPECT_NEAR(l.pressure(1010), h.pressure(1818), 1e-9 * h.pressure(1818));
}

TEST(PhaseProperties, waterAirOneToThousand)
{
    const PhaseProperties p(Dictionary::parse("equationOfState multiphaseTait;\nphases (water air);\n"
                                              "water { rho0 1000; c0 50; gamma 7; }\nair { rho0 1; gamma 1.4; }\n",
                                              "pp"));
    const double B = 50.0 * 50 * 1000 / 7;
    EXPECT_DOUBLE_EQ(p[1].B, B);
    EXPECT_NEAR(p[1].c0, std::sqrt(B * 1.4 / 1), 1e-9);
    // A pressure both phases carry at an interface maps to each phase's density.
    const TaitEquationOfState water(1000, 7, p[0].B), air(1, 1.4, p[1].B);
    const double pi = 1000;
    EXPECT_NEAR(water.pressure(water.density(pi)), pi, 1e-8);
    EXPECT_NEAR(air.pressure(air.density(pi)), pi, 1e-8);
    EXPECT_GT(air.density(pi), 1.0);
}

TEST(PhaseProperties, errorsNameTheKeyword)
{
    try
    {
        PhaseProperties(Dictionary::parse("equationOfState multiphaseTait;\nphases (a b);\na { rho0 1; c0 10; }\nb\n{\n    rho0 2;\n}\n", "pp"));
        FAIL() << "the heaviest phase has no c0";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "c0");
        EXPECT_EQ(e.line(), 5);  // the dictionary of b
    }
    try
    {
        PhaseProperties(Dictionary::parse("equationOfState\n    stiffened;\nphases (a);\na { rho0 1; }\n", "pp"));
        FAIL() << "an unknown equation of state was accepted";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "equationOfState");
        EXPECT_NE(e.message().find("multiphaseTait"), std::string::npos) << e.message();
    }
}
