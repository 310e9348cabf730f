// Open boundaries through the applications: sphParticles fills the buffers
// of constant/openBoundaries, sphFoam moves particles through them with a
// bounded particle count, a restart equals an uninterrupted run, and bad
// zone dictionaries stop with file, line and keyword before anything is
// written.
#include "../common/runCommand.H"
#include "FieldIO.H"
#include "ParticleKind.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{

using Result = sphTestCommon::RunResult;

const std::string bin = SPH_BIN_DIR;

// A 2-D channel 1 cm high and 2 cm long (dp 1 mm), at rest, fed at x = 0
// with the parabolic profile of mean speed 0.01 m/s, p = 0 at x = 2 cm.
class OpenBoundaryCaseTest : public ::testing::Test
{
public:
    fs::path dir;

    void SetUp() override
    {
        dir = fs::temp_directory_path()
            / ("sphOpen_" + std::to_string(::getpid()) + "_"
               + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant");
        write("constant/phaseProperties",
              "FoamFile { object phaseProperties; }\nphases (liquid);\n"
              "liquid { rho0 1000; nu 1e-4; c0 1; gamma 7; }\n");
        write("constant/g", "FoamFile { object g; }\ndimensions [0 1 -2 0 0 0 0];\nvalue (0 0 0);\n");
        write("system/sphParticlesDict",
              "FoamFile { object sphParticlesDict; }\ndimensions 2; dp 1e-3; hByDp 1.3;\n"
              "domain { min (0 0 0); max (0.02 0.01 0); }\n"
              "fluid { channel { shape { type box; min (0 0 0); max (0.02 0.01 0); } phase liquid; } }\n"
              "walls { bottom { shape { type box; min (-0.003 -0.003 0); max (0.023 0 0); } phase liquid; }\n"
              "        top { shape { type box; min (-0.003 0.01 0); max (0.023 0.013 0); } phase liquid; } }\n");
        write("constant/openBoundaries", zones());
        write("system/sphSchemes",
              "FoamFile { object sphSchemes; }\nkernel wendlandC2;\ntimeScheme symplectic;\nmomentum standard;\n"
              "viscosity { type laminar; laplacianCorrection yes; }\nboundary { type noSlip; }\n");
        write("system/controlDict", controlDict(0.3, 0.15));
    }
    void TearDown() override { fs::remove_all(dir); }

    static std::string zones(const std::string& inletExtra = "")
    {
        return "FoamFile { object openBoundaries; }\n"                                   // 1
               "inflow\n"                                                                // 2
               "{\n"                                                                     // 3
               "    type inlet; origin (0 0.005 0); normal (-1 0 0); width 0.01;\n"       // 4
               "    layers 3; phase liquid; U (\"0.06*(y/0.01)*(1 - y/0.01)\" 0 0);\n"   // 5
               "    rampTime 0.05;\n" + inletExtra +                                      // 6
               "}\n"
               "outflow { type outlet; origin (0.02 0.005 0); normal (1 0 0); width 0.01; layers 3; phase liquid; }\n";
    }

    static std::string controlDict(double endTime, double writeInterval)
    {
        return "FoamFile { object controlDict; }\napplication sphFoam;\nstartFrom latestTime;\nstopAt endTime;\n"
               "endTime " + std::to_string(endTime) + ";\ndeltaT 1e-4;\nwriteControl adjustableRunTime;\n"
               "writeInterval " + std::to_string(writeInterval) + ";\nwriteFormat binary;\nadjustTimeStep yes;\n"
               "maxCo 0.2;\nlogInterval 20;\n";
    }

    void write(const std::string& rel, const std::string& text) { std::ofstream(dir / rel) << text; }
    std::string read(const std::string& rel) const
    {
        std::ifstream in(dir / rel);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    Result run(const std::string& app, const std::string& args = "") const
    {
        return sphTestCommon::run(bin + "/" + app + " -case " + dir.string() + " " + args);
    }
    std::vector<int> kinds(const std::string& time) const
    {
        return sph::readField<int>((dir / time / "kind").string());
    }
};

long countKind(const std::vector<int>& kinds, sph::ParticleKind k)
{
    return std::count(kinds.begin(), kinds.end(), static_cast<int>(k));
}

} // namespace

TEST_F(OpenBoundaryCaseTest, sphParticlesFillsTheBuffers)
{
    const Result r = run("sphParticles");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("inflow              inlet"), std::string::npos) << r.output;
    const auto k = kinds("0");
    // 3 layers across 10 rows at each end; the walls run along the buffers.
    EXPECT_EQ(countKind(k, sph::ParticleKind::inlet), 30);
    EXPECT_EQ(countKind(k, sph::ParticleKind::outlet), 30);
    EXPECT_EQ(countKind(k, sph::ParticleKind::fluid), 200);
    const auto U = sph::readField<sph::Vector>((dir / "0" / "U").string());
    const auto x = sph::readField<sph::Vector>((dir / "0" / "position").string());
    for (std::size_t i = 0; i < k.size(); ++i)
    {
        if (k[i] == static_cast<int>(sph::ParticleKind::inlet))
        {
            EXPECT_LT(x[i].x, 0);
            EXPECT_NEAR(U[i].x, 0.06 * (x[i].y / 0.01) * (1 - x[i].y / 0.01), 1e-15);
        }
    }
}

// Particles cross both planes (1200 steps: the centreline moves 3 dp); the
// count stays within a few particles of the start, the buffers stay full.
TEST_F(OpenBoundaryCaseTest, particlesCrossBothPlanesWithABoundedCount)
{
    ASSERT_EQ(run("sphParticles").status, 0);
    const Result r = run("sphFoam");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto k0 = kinds("0"), k1 = kinds("0.3");
    EXPECT_NEAR(static_cast<double>(k1.size()), static_cast<double>(k0.size()), 0.03 * k0.size());
    EXPECT_EQ(countKind(k1, sph::ParticleKind::inlet), 30) << "the inlet buffer keeps its particles";
    EXPECT_NEAR(countKind(k1, sph::ParticleKind::outlet), 30, 6);
    EXPECT_NE(r.output.find("open boundaries: in inflow"), std::string::npos) << r.output;
    // Mass crossed: the inflow at 0.3 s, from the monitor file's last row.
    std::ifstream in(dir / "postProcessing/openBoundaries/0/massFlow.dat");
    std::string line, last;
    while (std::getline(in, line))
    {
        if (!line.empty() && line[0] != '#') last = line;
    }
    std::istringstream row(last);
    double t = 0, massIn = 0, flowIn = 0, massOut = 0;
    row >> t >> massIn >> flowIn >> massOut;
    EXPECT_DOUBLE_EQ(t, 0.3);
    // rho0 Ubar H (0.1 kg/s per m) over 0.3 s less the 0.05 s ramp's half:
    // 0.0275 kg; the crossing comes in particles of 1e-3 kg.
    EXPECT_NEAR(massIn, 0.0275, 0.004) << last;
    EXPECT_GT(massOut, 0.0) << last;
}

// Creation and removal follow the written state: a restart continues them
// exactly (the inlet velocity field travels with the fields).
TEST_F(OpenBoundaryCaseTest, restartEqualsAnUninterruptedRun)
{
    ASSERT_EQ(run("sphParticles").status, 0);
    const fs::path whole = dir.string() + "_whole";
    fs::remove_all(whole);
    fs::copy(dir, whole, fs::copy_options::recursive);
    Result r = sphTestCommon::run(bin + "/sphFoam -case " + whole.string());
    ASSERT_EQ(r.status, 0) << r.output;

    write("system/controlDict", controlDict(0.15, 0.15));
    ASSERT_EQ(run("sphFoam").status, 0);
    ASSERT_TRUE(fs::exists(dir / "0.15" / "UInlet")) << "the inlet velocity is written with the state";
    write("system/controlDict", controlDict(0.3, 0.15));
    r = run("sphFoam");
    ASSERT_EQ(r.status, 0) << r.output;

    const fs::path a = dir / "0.3", b = whole / "0.3";
    const auto ka = sph::readField<int>((a / "kind").string()), kb = sph::readField<int>((b / "kind").string());
    ASSERT_EQ(ka, kb) << "the same particles were created and removed";
    const auto xa = sph::readField<sph::Vector>((a / "position").string());
    const auto xb = sph::readField<sph::Vector>((b / "position").string());
    const auto ua = sph::readField<sph::Vector>((a / "U").string());
    const auto ub = sph::readField<sph::Vector>((b / "U").string());
    for (std::size_t i = 0; i < xa.size(); ++i)
    {
        ASSERT_NEAR(mag(xa[i] - xb[i]), 0.0, 1e-12) << "position of particle " << i;
        ASSERT_NEAR(mag(ua[i] - ub[i]), 0.0, 1e-10) << "U of particle " << i;
    }
    fs::remove_all(whole);
}

TEST_F(OpenBoundaryCaseTest, xsphWithOpenBoundariesIsWarnedAbout)
{
    ASSERT_EQ(run("sphParticles").status, 0);
    const char* warning = "FOAM Warning : xsph with open boundaries";
    Result r = run("sphFoam", "-dry-run");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find(warning), std::string::npos) << r.output;
    write("system/sphSchemes", read("system/sphSchemes") + "advectionVelocity { type xsph; epsilon 1; }\n");
    r = run("sphFoam", "-dry-run");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(warning), std::string::npos) << r.output;
}

TEST_F(OpenBoundaryCaseTest, anUnknownZoneTypeListsTheValidOnes)
{
    write("constant/openBoundaries", "FoamFile { object openBoundaries; }\n"
                                     "inflow\n{\n    type inflow;\n}\n");
    const Result r = run("sphParticles");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("    inlet\n    outlet"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("line 4"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "0")) << "nothing written";
}

TEST_F(OpenBoundaryCaseTest, aBufferThinnerThanTheKernelSupportIsAnError)
{
    std::string z = zones();
    z.replace(z.find("layers 3"), 8, "layers 2");
    write("constant/openBoundaries", z);
    const Result r = run("sphParticles");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("thinner than the kernel support"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("use layers >= 3"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("keyword: layers"), std::string::npos) << r.output;
}

TEST_F(OpenBoundaryCaseTest, aNormalOffTheLatticeIsAnError)
{
    std::string z = zones();
    z.replace(z.find("normal (-1 0 0)"), 15, "normal (-1 0.3 0)");
    write("constant/openBoundaries", z);
    const Result r = run("sphParticles");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("not along a lattice direction"), std::string::npos) << r.output;
}

TEST_F(OpenBoundaryCaseTest, aMisspeltZoneKeywordIsReported)
{
    write("constant/openBoundaries", zones("    rampTme 0.1;\n"));
    const Result r = run("sphParticles");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("keyword 'inflow.rampTme'"), std::string::npos) << r.output;
}

// steadyState stops the run once outflow = inflow over its window, writing
// the state, long before endTime.
TEST_F(OpenBoundaryCaseTest, steadyStateStopsTheRunOnceTheMassFlowsBalance)
{
    ASSERT_EQ(run("sphParticles").status, 0);
    write("system/controlDict", controlDict(5, 1) +
                                    "functions { equilibrium { type steadyState; interval 20; window 0.4; "
                                    "tolerance 0.15; minTime 0.3; } }\n");
    const Result r = run("sphFoam");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto at = r.output.find("steadyState equilibrium: steady at time ");
    ASSERT_NE(at, std::string::npos) << r.output;
    const double t = std::stod(r.output.substr(at + 40));
    EXPECT_GE(t, 0.4);
    EXPECT_LT(t, 3.0) << "steady well before endTime";
    EXPECT_NE(r.output.find("(steady state)"), std::string::npos) << "the state is written";
    EXPECT_FALSE(fs::exists(dir / "5")) << "the run stopped before endTime";
    EXPECT_TRUE(fs::exists(dir / "postProcessing/equilibrium/0/steadyState.dat"));
}

TEST_F(OpenBoundaryCaseTest, steadyStateWithoutOpenBoundariesOrMonitorsIsAnError)
{
    ASSERT_EQ(run("sphParticles").status, 0);
    write("system/controlDict", controlDict(0.01, 0.01) +
                                    "functions { equilibrium { type steadyState; window 0.4; massFlow no; } }\n");
    Result r = run("sphFoam");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("watches nothing"), std::string::npos) << r.output;
    // Without open boundaries (the buffers generated away with them).
    fs::remove(dir / "constant/openBoundaries");
    write("system/controlDict", controlDict(0.01, 0.01));
    r = run("sphFoam");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("hold inlet or outlet buffers but the case has no constant/openBoundaries"),
              std::string::npos) << r.output;
    ASSERT_EQ(run("sphParticles").status, 0);
    write("system/controlDict", controlDict(0.01, 0.01) + "functions { equilibrium { type steadyState; window 0.4; } }\n");
    r = run("sphFoam");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("massFlow needs open boundaries"), std::string::npos) << r.output;
}
