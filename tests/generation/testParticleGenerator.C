// Lattice generation: counts, spacing, periodic tiling, phase assignment,
// walls, initial fields and every refused input.
#include "ParticleKind.H"
#include "PhaseProperties.H"
#include "TaitEquationOfState.H"
#include "error.H"
#include "generation/ParticleGenerator.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

using namespace sph;

namespace
{

const char* const twoPhases = R"X(
phases (light heavy);
light { rho0 [1 -3 0 0 0 0 0] 1000; c0 20; gamma 7; }
heavy { rho0 1800; c0 20; gamma 7; }
)X";

struct Generated
{
    ParticleFields f;
    int dims;
};

Generated generate(const std::string& text, const char* phases = twoPhases)
{
    const Dictionary dict = Dictionary::parse(text, "sphParticlesDict");
    const PhaseProperties props(Dictionary::parse(phases, "phaseProperties"));
    ParticleGenerator g(dict, props);
    return {g.generate(), g.dimensions()};
}

FatalIOError generationError(const std::string& text, const char* phases = twoPhases)
{
    try
    {
        generate(text, phases);
    }
    catch (const FatalIOError& e)
    {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return FatalIOError("", "", 0, "");
}

std::size_t count(const ParticleFields& f, ParticleKind k)
{
    return static_cast<std::size_t>(std::count(f.kind.begin(), f.kind.end(), static_cast<int>(k)));
}

const std::string box2D = R"X(
dimensions 2;
dp 0.1;
domain { min (0 0 0); max (1 2 0); }
fluid { water { shape { type box; min (0 0 0); max (1 2 0); } phase light; } }
)X";

} // namespace

TEST(ParticleGenerator, fillsABoxWithCellCentredPoints)
{
    const auto g = generate(box2D);
    ASSERT_EQ(g.f.size(), 200u);  // 10 x 20
    std::set<std::pair<long, long>> cells;
    for (const Vector& x : g.f.position)
    {
        // Every point sits at (i + 1/2) dp.
        const double i = x.x / 0.1 - 0.5, j = x.y / 0.1 - 0.5;
        EXPECT_NEAR(i, std::round(i), 1e-9);
        EXPECT_NEAR(j, std::round(j), 1e-9);
        EXPECT_EQ(x.z, 0.0);
        cells.insert({std::lround(i), std::lround(j)});
    }
    EXPECT_EQ(cells.size(), 200u);  // no duplicates
    for (std::size_t i = 0; i < g.f.size(); ++i)
    {
        EXPECT_DOUBLE_EQ(g.f.mass[i], 1000 * 0.1 * 0.1);
        EXPECT_DOUBLE_EQ(g.f.h[i], 1.3 * 0.1);
        EXPECT_DOUBLE_EQ(g.f.rho[i], 1000);
        EXPECT_EQ(g.f.kind[i], static_cast<int>(ParticleKind::fluid));
    }
}

TEST(ParticleGenerator, wallLayersSurroundTheDomain)
{
    const auto g = generate(box2D + "walls { tank { layers 3; sides (all); } }");
    EXPECT_EQ(count(g.f, ParticleKind::fluid), 200u);
    EXPECT_EQ(count(g.f, ParticleKind::wall), 16u * 26u - 200u);
    double yMin = 1e9;
    for (std::size_t i = 0; i < g.f.size(); ++i)
    {
        yMin = std::min(yMin, g.f.position[i].y);
    }
    EXPECT_NEAR(yMin, -0.25, 1e-12);  // three layers below y = 0
}

TEST(ParticleGenerator, movingWallCarriesItsVelocity)
{
    const auto g = generate(box2D + "walls { lid { layers 2; sides (yMax); U (1 0 0); } bottom { layers 2; sides (yMin); } }");
    EXPECT_EQ(count(g.f, ParticleKind::movingWall), 20u);
    EXPECT_EQ(count(g.f, ParticleKind::wall), 20u);
    for (std::size_t i = 0; i < g.f.size(); ++i)
    {
        if (g.f.kind[i] == static_cast<int>(ParticleKind::movingWall))
        {
            EXPECT_GT(g.f.position[i].y, 2.0);
            EXPECT_EQ(g.f.U[i], Vector(1, 0, 0));
        }
    }
}

TEST(ParticleGenerator, periodicDirectionTilesExactly)
{
    const auto g = generate(R"X(
dimensions 2; dp 0.05;
domain { min (-0.5 0 0); max (0.5 0.2 0); periodic (x); }
fluid { w { shape { type box; min (-1 0 0); max (1 0.2 0); } phase light; } }
walls { w { layers 3; sides (all); } }
)X");
    // The fluid box is wider than the domain: one period is kept.
    EXPECT_EQ(count(g.f, ParticleKind::fluid), 20u * 4u);
    EXPECT_EQ(count(g.f, ParticleKind::wall), 20u * 6u);  // walls only on y sides
    double xMin = 1e9, xMax = -1e9;
    for (const Vector& x : g.f.position)
    {
        xMin = std::min(xMin, x.x);
        xMax = std::max(xMax, x.x);
    }
    // The image of the last column sits exactly dp after the first.
    EXPECT_NEAR(xMin + 1.0 - xMax, 0.05, 1e-12);
}

TEST(ParticleGenerator, phaseByExpressionFollowsTheInterface)
{
    const auto g = generate(R"X(
A 0.15;
dimensions 2; dp 0.01;
domain { min (0 0 0); max (1 2 0); }
fluid { tank { shape { type box; min (0 0 0); max (1 2 0); }
    phase { heavy "y > 1 - $A*sin(2*pi*x)"; light "1"; } } }
)X");
    std::size_t heavy = 0;
    for (std::size_t i = 0; i < g.f.size(); ++i)
    {
        const Vector& x = g.f.position[i];
        const bool above = x.y > 1 - 0.15 * std::sin(2 * M_PI * x.x);
        EXPECT_EQ(g.f.phase[i], above ? 1 : 0) << "at " << x.x << " " << x.y;
        heavy += g.f.phase[i] == 1;
        EXPECT_DOUBLE_EQ(g.f.mass[i], (above ? 1800 : 1000) * 1e-4);
    }
    EXPECT_EQ(heavy, 10000u);  // the sine is antisymmetric about x = 0.5
}

TEST(ParticleGenerator, hydrostaticPressureGivesTaitDensity)
{
    const auto g = generate(box2D.substr(0, box2D.find("phase light")) + R"X(phase light;
    p "1000*9.81*(2 - y)"; U ("0.5*sign(y - 1)" "0" "0"); } }
)X");
    const TaitEquationOfState eos(1000, 7, TaitEquationOfState::bFromSoundSpeed(20, 1000, 7));
    for (std::size_t i = 0; i < g.f.size(); ++i)
    {
        const Vector& x = g.f.position[i];
        EXPECT_NEAR(g.f.p[i], 1000 * 9.81 * (2 - x.y), 1e-9);
        EXPECT_NEAR(g.f.rho[i], eos.density(g.f.p[i]), 1e-9);
        EXPECT_NEAR(eos.pressure(g.f.rho[i]), g.f.p[i], 1e-6);
        EXPECT_GT(g.f.rho[i], 1000);
        EXPECT_EQ(g.f.U[i].x, x.y > 1 ? 0.5 : -0.5);
    }
}

TEST(ParticleGenerator, threeDimensionalShapesAndSubtraction)
{
    const auto g = generate(R"X(
dimensions 3; dp 0.1;
domain { min (0 0 0); max (1 1 1); }
fluid { w { shape { type subtraction; base { type box; min (0 0 0); max (1 1 1); }
                    subtract ( { type sphere; centre (0.5 0.5 0.5); radius 0.3; } ); }
            phase light; } }
)X");
    std::size_t inBall = 0;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
            for (int k = 0; k < 10; ++k)
            {
                const double x = (i + 0.5) * 0.1 - 0.5, y = (j + 0.5) * 0.1 - 0.5, z = (k + 0.5) * 0.1 - 0.5;
                inBall += x * x + y * y + z * z <= 0.09 + 1e-12;
            }
    EXPECT_EQ(g.f.size(), 1000u - inBall);
    for (const Vector& x : g.f.position)
    {
        EXPECT_GT(mag(x - Vector(0.5, 0.5, 0.5)), 0.3 - 1e-9);
    }
}

TEST(ParticleGenerator, twoFluidRegionsByShape)
{
    const auto g = generate(R"X(
dimensions 2; dp 0.1;
domain { min (0 0 0); max (1 1 0); }
fluid
{
    bottom { shape { type box; min (0 0 0); max (1 0.5 0); } phase heavy; }
    top    { shape { type box; min (0 0.5 0); max (1 1 0); } phase light; }
}
)X");
    EXPECT_EQ(g.f.size(), 100u);
    for (std::size_t i = 0; i < g.f.size(); ++i)
    {
        EXPECT_EQ(g.f.phase[i], g.f.position[i].y < 0.5 ? 1 : 0);
    }
}

TEST(ParticleGenerator, jitterMovesFluidOffTheLatticeReproducibly)
{
    const std::string text = R"X(
dimensions 2; dp 0.1;
domain { min (0 0 0); max (1 1 0); }
fluid
{
    bottom { shape { type box; min (0 0 0); max (1 0.5 0); } phase heavy; jitter 0.2;
             U ("y" 0 0); p "1000*(1 - y)"; }
    top    { shape { type box; min (0 0.5 0); max (1 1 0); } phase light; }
}
walls { w { layers 2; sides (yMin); phase heavy; } }
)X";
    const auto a = generate(text), b = generate(text);
    ASSERT_EQ(a.f.size(), 120u);  // 100 fluid + 2 wall layers of 10
    ASSERT_EQ(b.f.size(), a.f.size());
    for (std::size_t i = 0; i < a.f.size(); ++i)
    {
        // the same disorder every time
        ASSERT_EQ(a.f.position[i].x, b.f.position[i].x);
        ASSERT_EQ(a.f.position[i].y, b.f.position[i].y);
    }
    double largest = 0;
    std::set<long> distinctOffsets;
    for (std::size_t i = 0; i < a.f.size(); ++i)
    {
        const Vector& x = a.f.position[i];
        const double ci = std::floor(x.x / 0.1), cj = std::floor(x.y / 0.1);
        const Vector centre{(ci + 0.5) * 0.1, (cj + 0.5) * 0.1, 0};
        const Vector d = x - centre;
        const bool jittered = a.f.kind[i] == static_cast<int>(ParticleKind::fluid) && a.f.phase[i] == 1;
        if (!jittered)
        {
            EXPECT_NEAR(d.x, 0, 1e-12);  // the other region and the walls stay on the lattice
            EXPECT_NEAR(d.y, 0, 1e-12);
            continue;
        }
        EXPECT_LE(std::abs(d.x), 0.02 + 1e-12);
        EXPECT_LE(std::abs(d.y), 0.02 + 1e-12);
        EXPECT_EQ(d.z, 0.0);
        EXPECT_LT(x.y, 0.5);  // inside its own cell: below the interface
        largest = std::max(largest, std::max(std::abs(d.x), std::abs(d.y)));
        distinctOffsets.insert(std::lround(d.x * 1e6));
        // the initial values at the particle's own position
        EXPECT_DOUBLE_EQ(a.f.U[i].x, x.y);
        EXPECT_DOUBLE_EQ(a.f.p[i], 1000 * (1 - x.y));
    }
    EXPECT_GT(largest, 0.015);           // the offsets fill their range
    EXPECT_GT(distinctOffsets.size(), 40u);  // and differ from point to point

    // the summary says which region is jittered
    const Dictionary dict = Dictionary::parse(text, "sphParticlesDict");
    const PhaseProperties props(Dictionary::parse(twoPhases, "phaseProperties"));
    ParticleGenerator g(dict, props);
    std::ostringstream summary;
    g.printSummary(summary, g.generate());
    const std::string out = summary.str();
    EXPECT_NE(out.find("bottom"), std::string::npos) << out;
    EXPECT_NE(out.find("(jittered by up to 0.2 dp)"), std::string::npos) << out;
    EXPECT_EQ(out.find("jittered"), out.rfind("jittered")) << out;  // only that region
}

// ---- refused inputs: each names the keyword and its line

struct BadGeneration
{
    const char* name;
    std::string text;
    std::string keyword;
    int line;
    const char* mentions;
};

class BadGenerationTest : public ::testing::TestWithParam<BadGeneration>
{
};

TEST_P(BadGenerationTest, namesKeywordAndLine)
{
    const BadGeneration& c = GetParam();
    const FatalIOError e = generationError(c.text);
    EXPECT_EQ(e.keyword(), c.keyword) << e.report();
    EXPECT_EQ(e.line(), c.line) << e.report();
    EXPECT_EQ(e.file(), "sphParticlesDict") << e.report();
    EXPECT_NE(e.message().find(c.mentions), std::string::npos) << e.report();
}

static const std::string head = "dimensions 2;\ndp 0.1;\ndomain { min (0 0 0); max (1 1 0); }\n";  // lines 1-3
static const std::string water = "fluid { w { shape { type box; min (0 0 0); max (1 1 0); } phase light; } }\n";

INSTANTIATE_TEST_SUITE_P(
    Generator, BadGenerationTest,
    ::testing::Values(
        BadGeneration{"negativeDp", "dimensions 2;\ndp -0.1;\n", "dp", 2, "positive"},
        BadGeneration{"zeroDp", "dimensions 2;\ndp 0;\n", "dp", 2, "positive"},
        BadGeneration{"badDimensions", "dimensions 4;\n", "dimensions", 1, "2 or 3"},
        BadGeneration{"periodicNotWhole",
                      "dimensions 2;\ndp 0.3;\ndomain\n{\n    min (0 0 0);\n    max (1 1 0);\n    periodic (x);\n}\n" + water,
                      "periodic", 7, "whole number"},
        BadGeneration{"unknownPeriodicAxis", "dimensions 2;\ndp 0.1;\ndomain { min (0 0 0); max (1 1 0);\nperiodic (q); }\n" + water,
                      "periodic", 4, "q"},
        BadGeneration{"emptyRegion",
                      head + "fluid\n{\n    w\n    {\n        shape { type sphere; centre (0.5 0.5 0); radius 0.01; }\n        phase light;\n    }\n}\n",
                      "shape", 8, "no particle"},
        BadGeneration{"overlap",
                      head + "fluid\n{\n    a { shape { type box; min (0 0 0); max (1 0.6 0); } phase light; }\n"
                             "    b { shape { type box; min (0 0.4 0); max (1 1 0); } phase heavy; }\n}\n",
                      "shape", 7, "overlap"},
        BadGeneration{"wallOverlapsFluid",
                      head + water + "walls\n{\n    inner { shape { type box; min (0 0 0); max (1 0.2 0); } }\n}\n",
                      "shape", 7, "overlap"},
        BadGeneration{"unknownPhase", head + "fluid { w { shape { type box; min (0 0 0); max (1 1 0); }\nphase mercury; } }\n",
                      "phase", 5, "mercury"},
        BadGeneration{"missingPhase", head + "fluid\n{\n    w\n    {\n        shape { type box; min (0 0 0); max (1 1 0); }\n    }\n}\n",
                      "phase", 7, "phase"},
        BadGeneration{"unknownShape", head + "fluid { w {\nshape\n{\ntype blob;\n}\nphase light; } }\n", "type", 7, "blob"},
        BadGeneration{"badExpression",
                      head + "fluid { w { shape { type box; min (0 0 0); max (1 1 0); } phase light;\np \"1000*(1 - yy)\"; } }\n",
                      "p", 5, "yy"},
        BadGeneration{"fluidOutsideDomain",
                      head + "fluid { w {\nshape { type box; min (0 0 0); max (1 2 0); }\nphase light; } }\n",
                      "shape", 5, "outside the domain"},
        BadGeneration{"wallSideAcrossPeriodic",
                      "dimensions 2;\ndp 0.1;\ndomain { min (0 0 0); max (1 1 0); periodic (x); }\n" + water
                          + "walls { w { layers 2;\nsides (xMin); } }\n",
                      "sides", 6, "periodic"},
        BadGeneration{"wallWithoutShapeOrLayers", head + water + "walls { w {\nphase light; } }\n", "shape", 5, "either"},
        BadGeneration{"negativeRadius",
                      head + "fluid { w { shape {\ntype sphere; centre (0.5 0.5 0); radius -1; } phase light; } }\n",
                      "radius", 5, "positive"},
        BadGeneration{"noPhaseRuleHolds",
                      head + "fluid { w { shape { type box; min (0 0 0); max (1 1 0); }\nphase { heavy \"y > 0.5\"; } } }\n",
                      "phase", 5, "catch-all"},
        BadGeneration{"domainInverted", "dimensions 2;\ndp 0.1;\ndomain { min (0 0 0);\nmax (-1 1 0); }\n", "max", 4, "exceed"},
        BadGeneration{"jitterHalfASpacing",
                      head + "fluid { w { shape { type box; min (0 0 0); max (1 1 0); } phase light;\njitter 0.5; } }\n",
                      "jitter", 5, "[0, 0.5)"},
        BadGeneration{"negativeJitter",
                      head + "fluid { w { shape { type box; min (0 0 0); max (1 1 0); } phase light;\njitter -0.1; } }\n",
                      "jitter", 5, "[0, 0.5)"},
        BadGeneration{"jitteredWall", head + water + "walls { w { layers 2; sides (yMin);\njitter 0.1; } }\n", "jitter", 6,
                      "walls stay on the lattice"}),
    [](const ::testing::TestParamInfo<BadGeneration>& i) { return std::string(i.param.name); });

TEST(ParticleGenerator, pressureWithoutSoundSpeedIsRefused)
{
    const FatalIOError e = generationError(head + "fluid { w { shape { type box; min (0 0 0); max (1 1 0); } phase light;\np 100; } }\n",
                                           "phases (light); light { rho0 1000; }");
    EXPECT_EQ(e.keyword(), "p");
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(e.message().find("c0"), std::string::npos);
}
