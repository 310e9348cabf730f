// sphSample run as a user runs it, on a case written here: the files and
// their numbers, -dict, the time options, -dry-run, and bad input refused
// with FOAM FATAL IO ERROR while postProcessing/ stays as it was.
#include "CubicSplineKernel.H"
#include "LineSampler.H"
#include "TimeDirectory.H"
#include "WendlandC2Kernel.H"
#include "WendlandC4Kernel.H"
#include "samplingTestCase.H"
#include "../common/runCommand.H"

#include <array>
#include <functional>
#include <cstdio>
#include <map>
#include <sys/wait.h>

using namespace sph;
using namespace sphTest;

namespace
{

using sphTestCommon::RunResult;
using sphTestCommon::run;

std::map<std::string, std::string> snapshot(const fs::path& dir)
{
    std::map<std::string, std::string> files;
    if (fs::exists(dir))
    {
        for (const auto& e : fs::recursive_directory_iterator(dir))
        {
            files[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? slurp(e.path()) : "<dir>";
        }
    }
    return files;
}

const double dp = 0.1;
const double a = 2.5, b = -1.75, p0 = 1234.5;

// At time t: U_x = a + b y + t, p constant, in a 20 x 30 lattice periodic in x.
ParticleFields fieldsAt(double t)
{
    ParticleFields f;
    f.phaseNames = {"water"};
    addLattice(f, 20, 30, dp, Vector(), fluid, [&](const Vector& x, Vector& U, double&, double& p, int&) {
        U = Vector(a + b * x.y + t, 0, 0);
        p = x.x < 0.3 ? p0 : 0;
    });
    return f;
}

const char* goodSampleDict =
    "FoamFile { version 2.0; format ascii; class dictionary; object sampleDict; }\n"  // 1
    "type sets;\n"                                                                     // 2
    "setFormat raw;\n"                                                                 // 3
    "interpolationScheme cellPoint;\n"                                                 // 4
    "fields (p U);\n"                                                                  // 5
    "sets\n"                                                                           // 6
    "(\n"                                                                              // 7
    "    centre { type uniform; axis y; start (1 1 0); end (1 2 0); nPoints 11; }\n"   // 8
    "    edge { type uniform; axis x; start (1.97 1.5 0); end (2.02 1.5 0); nPoints 2; }\n"  // 9
    ");\n";                                                                            // 10

class SphSample : public ::testing::Test
{
protected:
    TempDir dir;

    void SetUp() override
    {
        for (const double t : {0.0, 0.5})
        {
            writeTimeDirectory(dir.str(), t == 0 ? "0" : "0.5", fieldsAt(t), TimeState{t, 1e-4, t == 0 ? 0 : 100},
                               FieldFormat());
        }
        write("constant/domain",
              "FoamFile { version 2.0; format ascii; class dictionary; object domain; }\n"
              "dimensions 2;\ndp 0.1;\nh0 0.13;\nmin (0 0 0);\nmax (2 3 0);\nperiodic (x);\nnParticles 600;\n");
        write("system/sphSchemes",
              "FoamFile { version 2.0; format ascii; class dictionary; object sphSchemes; }\n"
              "kernel cubicSpline;\ntimeScheme symplectic;\nviscosity { type artificial; alpha 0.01; }\n");
        write("system/sampleDict", goodSampleDict);
    }

    void write(const std::string& rel, const std::string& text) { writeText(dir.path() / rel, text); }

    RunResult sample(const std::string& options = "")
    {
        return run(std::string(SPH_SAMPLE_EXE) + " -case " + dir.str() + " " + options);
    }

    // A bad input: exit 1, FOAM FATAL IO ERROR at file, line and keyword,
    // and postProcessing/ exactly as the good run left it.
    void expectRefused(const std::string& rel, const std::string& text, int line, const std::string& keyword)
    {
        ASSERT_EQ(sample().status, 0);
        const auto before = snapshot(dir.path() / "postProcessing");
        ASSERT_FALSE(before.empty());
        write(rel, text);
        const RunResult r = sample();
        EXPECT_EQ(r.status, 1) << r.output;
        EXPECT_NE(r.output.find("FOAM FATAL IO ERROR"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("file: " + (dir.path() / rel).string() + " at line " + std::to_string(line) + "."),
                  std::string::npos)
            << r.output;
        EXPECT_NE(r.output.find("keyword: " + keyword + "\n"), std::string::npos) << r.output;
        EXPECT_EQ(snapshot(dir.path() / "postProcessing"), before);
    }
};

} // namespace

TEST_F(SphSample, WritesEveryTimeWithTheExpectedNumbers)
{
    const RunResult r = sample();
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Time = 0.5"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Kernel cubicSpline"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("FOAM Warning"), std::string::npos) << r.output;
    for (const double t : {0.0, 0.5})
    {
        const fs::path out = dir.path() / "postProcessing" / "sampleDict" / (t == 0 ? "0" : "0.5");
        // Linear in y, sampled at symmetry points of the lattice (x = 1 between
        // two columns, y on rows and midway): exact to round-off (see
        // testLineSampler.C), also with the cubic spline kernel.
        const auto U = readRaw(out / "centre_U.xy", 4);
        ASSERT_EQ(U.size(), 11u);
        for (std::size_t k = 0; k < 11; ++k)
        {
            const double y = 1 + 0.1 * static_cast<double>(k);
            EXPECT_NEAR(U[k][0], y, 1e-15);
            EXPECT_NEAR(U[k][1], a + b * y + t, 1e-12);
            EXPECT_EQ(U[k][2], 0.0);
            EXPECT_EQ(U[k][3], 0.0);
        }
        const auto p = readRaw(out / "centre_p.xy", 2);
        ASSERT_EQ(p.size(), 11u);
        for (const auto& row : p)
        {
            EXPECT_EQ(row[1], 0.0);  // no particle with p != 0 within reach of x = 1
        }
        // Near x = 2, periodic in x: the particles near x = 0 (p = p0) are
        // seen, as the in-process sampler with the same kernel sees them.
        const auto edge = readRaw(out / "edge_p.xy", 2);
        ASSERT_EQ(edge.size(), 2u);
        const ParticleFields f = fieldsAt(t);
        PeriodicBox box;
        box.periodic[0] = true;
        box.max = Vector(2, 3, 0);
        const RunState state{f, t, 0, "0", true, dir.str(), 2,
                             [](double r, double h) { return CubicSplineKernel<2>::W(r, h); }, 2.0, box};
        LineSampler s(Dictionary::parse(goodSampleDict, "sampleDict"));
        const auto expected = s.sample(state);
        EXPECT_GT(edge[0][1], 0.05 * p0);
        EXPECT_EQ(edge[0][1], expected[1].scalars[0][0]);
        EXPECT_EQ(edge[1][1], expected[1].scalars[0][1]);
        EXPECT_EQ(edge[1][0], 2.02);
    }
}

// The kernel keyword of sphSchemes reaches the sampler: with wendlandC4 the
// values near the periodic edge are that kernel's sums, not C2's or the
// cubic spline's.
TEST_F(SphSample, UsesTheRunsWendlandC4Kernel)
{
    write("system/sphSchemes",
          "FoamFile { version 2.0; format ascii; class dictionary; object sphSchemes; }\n"
          "kernel wendlandC4;\ntimeScheme symplectic;\nviscosity { type artificial; alpha 0.01; }\n");
    const RunResult r = sample("-time 0");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Kernel wendlandC4"), std::string::npos) << r.output;
    const auto edge = readRaw(dir.path() / "postProcessing/sampleDict/0/edge_p.xy", 2);
    ASSERT_EQ(edge.size(), 2u);
    PeriodicBox box;
    box.periodic[0] = true;
    box.max = Vector(2, 3, 0);
    const ParticleFields f = fieldsAt(0);  // RunState holds a reference
    const auto sampleWith = [&](std::function<double(double, double)> W) {
        const RunState state{f, 0, 0, "0", true, dir.str(), 2, std::move(W), 2.0, box};
        return LineSampler(Dictionary::parse(goodSampleDict, "sampleDict")).sample(state)[1].scalars[0][0];
    };
    const double c4 = sampleWith([](double x, double h) { return WendlandC4Kernel<2>::W(x, h); });
    const double c2 = sampleWith([](double x, double h) { return WendlandC2Kernel<2>::W(x, h); });
    EXPECT_EQ(edge[0][1], c4);
    EXPECT_NE(c4, c2);
}

TEST_F(SphSample, DictOptionAndTimeSelection)
{
    write("system/profiles", goodSampleDict);
    const RunResult r = sample("-dict system/profiles -latestTime");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir.path() / "postProcessing/profiles/0.5/centre_U.xy"));
    EXPECT_FALSE(fs::exists(dir.path() / "postProcessing/profiles/0"));
    EXPECT_FALSE(fs::exists(dir.path() / "postProcessing/sampleDict"));
    const RunResult t = sample("-time 0");
    ASSERT_EQ(t.status, 0) << t.output;
    EXPECT_TRUE(fs::exists(dir.path() / "postProcessing/sampleDict/0/edge_p.xy"));
    EXPECT_FALSE(fs::exists(dir.path() / "postProcessing/sampleDict/0.5"));
}

TEST_F(SphSample, DryRunWritesNothing)
{
    const RunResult r = sample("-dry-run");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Dry run"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir.path() / "postProcessing"));
}

TEST_F(SphSample, MalformedSampleDictIsRefused)
{
    std::string bad = goodSampleDict;
    bad.replace(bad.find("axis x"), 6, "axis q");
    expectRefused("system/sampleDict", bad, 9, "axis");
}

TEST_F(SphSample, UnknownFieldIsRefused)
{
    std::string bad = goodSampleDict;
    bad.replace(bad.find("(p U)"), 5, "(p T)");
    expectRefused("system/sampleDict", bad, 5, "fields");
}

TEST_F(SphSample, UnknownKernelIsRefused)
{
    expectRefused("system/sphSchemes", "kernel gaussian;\n", 1, "kernel");
}

TEST_F(SphSample, SyntaxErrorIsRefused)
{
    std::string bad = goodSampleDict;
    bad.replace(bad.find("nPoints 11;"), 11, "nPoints 11");
    const RunResult r0 = sample();
    ASSERT_EQ(r0.status, 0);
    const auto before = snapshot(dir.path() / "postProcessing");
    write("system/sampleDict", bad);
    const RunResult r = sample();
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("FOAM FATAL IO ERROR"), std::string::npos) << r.output;
    EXPECT_EQ(snapshot(dir.path() / "postProcessing"), before);
}

TEST_F(SphSample, MissingInputs)
{
    fs::remove(dir.path() / "system/sampleDict");
    RunResult r = sample();
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("sampleDict"), std::string::npos) << r.output;
    write("system/sampleDict", goodSampleDict);
    fs::remove(dir.path() / "constant/domain");
    r = sample();
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("sphParticles"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir.path() / "postProcessing"));
}
