// sphFoam run as a user runs it: restart equals an uninterrupted run, bad
// input exits 1 naming file, line and keyword without touching results, an
// unstable run stops with the particle named and its last good state written,
// stopAt writeNow and SIGTERM write and stop.
#include "../common/runCommand.H"
#include "FieldIO.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>
#include <thread>

namespace fs = std::filesystem;

namespace
{

using Result = sphTestCommon::RunResult;
using sphTestCommon::slurp;

Result shell(const std::string& command)
{
    return sphTestCommon::run(command);
}

std::map<std::string, std::string> snapshot(const fs::path& dir)
{
    return sphTestCommon::snapshot(dir, false);
}

const std::string bin = SPH_BIN_DIR;

// A small two-layer channel: periodic in x, no-slip walls, body force.
class SolverCaseTest : public ::testing::Test
{
public:  // the helpers below drive the fixture
    fs::path dir;

    void SetUp() override
    {
        dir = fs::temp_directory_path()
            / ("sphSolver_" + std::to_string(::getpid()) + "_"
               + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant");
        write("constant/phaseProperties",
              "FoamFile { object phaseProperties; }\nphases (top bottom);\n"
              "top { rho0 500; nu 0.5e-6; c0 0.05; gamma 7; }\nbottom { rho0 1000; nu 1e-6; c0 0.05; gamma 7; }\n");
        write("constant/g", "FoamFile { object g; }\ndimensions [0 1 -2 0 0 0 0];\nvalue (0 0 0);\n");
        write("constant/bodyForce", "FoamFile { object bodyForce; }\ndimensions [0 1 -2 0 0 0 0];\nvalue (1e-4 0 0);\n");
        write("system/sphParticlesDict",
              "FoamFile { object sphParticlesDict; }\ndimensions 2; dp 1e-4; hByDp 1.4142135623730951;\n"
              "domain { min (-0.5e-3 -0.5e-3 0); max (0.5e-3 0.5e-3 0); periodic (x); }\n"
              "fluid { b { shape { type box; min (-0.5e-3 -0.5e-3 0); max (0.5e-3 0 0); } phase bottom; }\n"
              "        t { shape { type box; min (-0.5e-3 0 0); max (0.5e-3 0.5e-3 0); } phase top; } }\n"
              "walls { lo { layers 3; sides (yMin); phase bottom; } hi { layers 3; sides (yMax); phase top; } }\n");
        write("system/sphSchemes", schemes());
        write("system/controlDict", controlDict(0.02, 0.01));
        const Result r = run("sphParticles");
        ASSERT_EQ(r.status, 0) << r.output;
    }
    void TearDown() override { fs::remove_all(dir); }

    static std::string schemes()
    {
        return "FoamFile { object sphSchemes; }\n"       // 1
               "kernel wendlandC2;\n"                    // 2
               "timeScheme symplectic;\n"                // 3
               "momentum multiphase;\n"                  // 4
               "viscosity\n"                             // 5
               "{\n"                                     // 6
               "    type laminar;\n"                     // 7
               "    laplacianCorrection yes;\n"          // 8
               "}\n"                                     // 9
               "boundary { type noSlip; }\n";            // 10
    }

    static std::string controlDict(double endTime, double writeInterval, const std::string& extra = "")
    {
        return "FoamFile { object controlDict; }\napplication sphFoam;\nstartFrom latestTime;\nstopAt endTime;\n"
               "endTime " + std::to_string(endTime) + ";\ndeltaT 1e-4;\nwriteControl adjustableRunTime;\n"
               "writeInterval " + std::to_string(writeInterval) + ";\nwriteFormat binary;\nadjustTimeStep yes;\nmaxCo 0.2;\n"
               + extra;
    }

    void write(const std::string& rel, const std::string& text) { std::ofstream(dir / rel) << text; }
    Result run(const std::string& app, const std::string& args = "")
    {
        return shell(bin + "/" + app + " -case " + dir.string() + " " + args);
    }
};

} // namespace

// Runs the case to 0.02 s in one go (in a copy) and in two runs with a
// restart at 0.01 s, and compares the two states at 0.02 s.
static void expectRestartEqualsUninterrupted(SolverCaseTest& t)
{
    const fs::path& dir = t.dir;
    // Uninterrupted to 0.02 s, in a copy.
    const fs::path whole = dir.string() + "_whole";
    fs::remove_all(whole);
    fs::copy(dir, whole, fs::copy_options::recursive);
    Result r = shell(bin + "/sphFoam -case " + whole.string());
    ASSERT_EQ(r.status, 0) << r.output;

    // Stopped at 0.01 s, then restarted from the latest time to 0.02 s.
    t.write("system/controlDict", SolverCaseTest::controlDict(0.01, 0.01));
    r = t.run("sphFoam");
    ASSERT_EQ(r.status, 0) << r.output;
    t.write("system/controlDict", SolverCaseTest::controlDict(0.02, 0.01));
    r = t.run("sphFoam");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Reading particle fields from " + dir.string() + "/0.01"), std::string::npos) << r.output;

    // Equal to round-off: the restarted run's clock starts from the written
    // time without the uninterrupted run's summation compensation, which
    // moves later step lengths by an ulp or so.
    auto close = [](const std::vector<double>& a, const std::vector<double>& b, const char* what) {
        ASSERT_EQ(a.size(), b.size()) << what;
        double scale = 0;
        for (double v : a) scale = std::max(scale, std::abs(v));
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            ASSERT_NEAR(a[i], b[i], 1e-10 * scale) << what << " of particle " << i;
        }
    };
    auto components = [](const std::vector<sph::Vector>& v) {
        std::vector<double> c;
        for (const auto& x : v) { c.push_back(x.x); c.push_back(x.y); c.push_back(x.z); }
        return c;
    };
    const fs::path a = dir / "0.02", b = whole / "0.02";
    close(components(sph::readField<sph::Vector>((a / "position").string())),
          components(sph::readField<sph::Vector>((b / "position").string())), "position");
    close(components(sph::readField<sph::Vector>((a / "U").string())),
          components(sph::readField<sph::Vector>((b / "U").string())), "U");
    close(sph::readField<double>((a / "rho").string()), sph::readField<double>((b / "rho").string()), "rho");
    EXPECT_EQ(sph::readField<int>((a / "phase").string()), sph::readField<int>((b / "phase").string()));
    const sph::Dictionary ta = sph::Dictionary::read((a / "uniform/time").string());
    const sph::Dictionary tb = sph::Dictionary::read((b / "uniform/time").string());
    EXPECT_EQ(ta.get<long>("index"), tb.get<long>("index"));
    EXPECT_EQ(ta.get<double>("value"), tb.get<double>("value"));
    fs::remove_all(whole);
}

TEST_F(SolverCaseTest, restartEqualsAnUninterruptedRun)
{
    expectRestartEqualsUninterrupted(*this);
}

// h (from the positions at a step's start) and the shift are functions of
// the written state, so the multiphase model restarts exactly too.
TEST_F(SolverCaseTest, restartWithShiftingAndVariableHEqualsAnUninterruptedRun)
{
    write("system/sphSchemes", schemes() + "shifting { type fickian; }\nsmoothingLength { type variable; epsilon 0.3; }\n");
    expectRestartEqualsUninterrupted(*this);
    const auto h = sph::readField<double>((dir / "0.02" / "h").string());
    EXPECT_GT(*std::max_element(h.begin(), h.end()), *std::min_element(h.begin(), h.end()) * 1.01) << "h did not vary";
}

TEST_F(SolverCaseTest, malformedSchemesLeaveResultsUntouched)
{
    ASSERT_EQ(run("sphFoam").status, 0);
    const auto before = snapshot(dir);
    write("system/sphSchemes", schemes().replace(schemes().find("type laminar;"), 13, "type laminr;"));
    const auto edited = snapshot(dir);
    const Result r = run("sphFoam");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("FOAM FATAL IO ERROR"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("file: " + (dir / "system/sphSchemes").string() + " at line 7."), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("keyword: type"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("artificial"), std::string::npos) << "valid names listed:\n" << r.output;
    EXPECT_EQ(snapshot(dir), edited);
    EXPECT_EQ(before.size(), edited.size());
}

TEST_F(SolverCaseTest, backgroundPressureNamesWhatItCannotBeCombinedWith)
{
    const std::string background = "backgroundPressure { type hydrostatic; referenceDensity 750; }\n";
    write("system/sphSchemes", schemes() + background);
    const auto before = snapshot(dir);
    Result r = run("sphFoam");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("FOAM FATAL IO ERROR"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("needs boundary { type dynamic; }"), std::string::npos) << r.output;
    // dynamic walls, but g along the periodic x
    std::string dynamic = schemes();
    dynamic.replace(dynamic.find("type noSlip;"), 12, "type dynamic;");
    write("system/sphSchemes", dynamic + background);
    write("constant/g", "FoamFile { object g; }\ndimensions [0 1 -2 0 0 0 0];\nvalue (1 -9.81 0);\n");
    r = run("sphFoam");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("keyword: referenceDensity"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("periodic direction x"), std::string::npos) << r.output;
    EXPECT_EQ(before.size(), snapshot(dir).size());
}

TEST_F(SolverCaseTest, backgroundPressureInTwoLayersIsReadAndChecked)
{
    std::string dynamic = schemes();
    dynamic.replace(dynamic.find("type noSlip;"), 12, "type dynamic;");
    write("constant/g", "FoamFile { object g; }\ndimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n");
    // the lower layer's start above the origin
    write("system/sphSchemes", dynamic + "backgroundPressure { type hydrostatic; referenceDensity 500; origin (0 0 0); "
                                         "lower { start (0 1e-3 0); referenceDensity 1000; } }\n");
    const auto before = snapshot(dir);
    Result r = run("sphFoam");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("keyword: start"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("must lie below the origin"), std::string::npos) << r.output;
    EXPECT_EQ(snapshot(dir), before);
    write("system/sphSchemes", dynamic + "backgroundPressure { type hydrostatic; referenceDensity 500; origin (0 1e-3 0); "
                                         "lower { start (0 0 0); referenceDensity 1000; } }\n");
    r = run("sphFoam", "-dry-run");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("continued with 1000 below (0 0 0)"), std::string::npos) << r.output;
}

TEST_F(SolverCaseTest, missingSemicolonInControlDict)
{
    write("system/controlDict", controlDict(0.02, 0.01).replace(controlDict(0.02, 0.01).find("maxCo 0.2;"), 10, "maxCo 0.2\n"));
    const auto before = snapshot(dir);
    const Result r = run("sphFoam");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("FOAM FATAL IO ERROR"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("keyword: maxCo"), std::string::npos) << r.output;
    EXPECT_EQ(snapshot(dir), before);
}

TEST_F(SolverCaseTest, dryRunNamesTheCompiledLoopAndWritesNothing)
{
    const auto before = snapshot(dir);
    const Result r = run("sphFoam", "-dry-run");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Particle loop compiled for: 2D kernel:wendlandC2 viscosity:laminar (harmonic interface mean, "
                            "Laplacian corrected) momentum:multiphase densityDiffusion:none boundary:noSlip"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(snapshot(dir), before);
}

TEST_F(SolverCaseTest, withoutABoundaryDictionaryTheWallsAreDynamic)
{
    std::string noBoundary = schemes();
    noBoundary.erase(noBoundary.find("boundary {"));
    write("system/sphSchemes", noBoundary);
    const Result r = run("sphFoam", "-dry-run");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("densityDiffusion:none boundary:dynamic"), std::string::npos) << r.output;
}

TEST_F(SolverCaseTest, neighbourListSkinIsPrintedAndChecked)
{
    write("system/sphSchemes", schemes() + "neighbourListSkin 0.2;\nneighbourListReuse yes;\n");
    Result r = run("sphFoam", "-dry-run");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(", skin 0.2 of the support, lists reused over steps"), std::string::npos) << r.output;
    write("system/sphSchemes", schemes() + "neighbourListSkin -0.1;\n");
    const auto before = snapshot(dir);
    r = run("sphFoam");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("FOAM FATAL IO ERROR"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("keyword: neighbourListSkin"), std::string::npos) << r.output;
    EXPECT_EQ(snapshot(dir), before);
}

TEST_F(SolverCaseTest, runsOnTheCpuBackendAndSaysSo)
{
    const Result r = run("sphFoam", "-device cpu -dry-run");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Backend: OpenMP, "), std::string::npos) << r.output;
}

TEST_F(SolverCaseTest, anUnknownDeviceListsTheValidOnes)
{
    const auto before = snapshot(dir);
    const Result r = run("sphFoam", "-device gpu");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("valid devices: cpu cuda auto"), std::string::npos) << r.output;
    EXPECT_EQ(snapshot(dir), before);

    write("system/controlDict", controlDict(0.02, 0.01, "device gpu;\n"));
    const Result d = run("sphFoam");
    EXPECT_EQ(d.status, 1) << d.output;
    EXPECT_NE(d.output.find("FOAM FATAL IO ERROR"), std::string::npos) << d.output;
    EXPECT_NE(d.output.find("keyword: device"), std::string::npos) << d.output;
}

TEST_F(SolverCaseTest, deviceCudaWithoutAGpuIsAClearError)
{
    // Where a GPU is present the CUDA backend runs instead (tests/gpu
    // compares it with the CPU); here the request must fail plainly.
    if (std::system("nvidia-smi -L > /dev/null 2>&1") == 0)
    {
        GTEST_SKIP() << "a GPU is present";
    }
    const auto before = snapshot(dir);
    const Result r = run("sphFoam", "-device cuda");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("device cuda:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Use -device cpu"), std::string::npos) << r.output;
    EXPECT_EQ(snapshot(dir), before);
}

TEST_F(SolverCaseTest, dryRunCatchesAMisspeltSampledField)
{
    write("system/controlDict", controlDict(0.02, 0.01,
                                            "functions\n{\n    profile\n    {\n        type sets;\n"
                                            "        fields (Ux);\n        sets { c { type uniform; axis y; start (0 -5e-4 0); "
                                            "end (0 5e-4 0); nPoints 5; } }\n    }\n}\n"));
    const auto before = snapshot(dir);
    const Result r = run("sphFoam", "-dry-run");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("keyword: fields"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Ux"), std::string::npos) << r.output;
    EXPECT_EQ(snapshot(dir), before);
}

TEST_F(SolverCaseTest, unstableRunStopsWithTheParticleAndWritesItsLastGoodState)
{
    // A fixed step a thousand times too long.
    write("system/controlDict", controlDict(1, 1).replace(controlDict(1, 1).find("adjustTimeStep yes;"), 19,
                                                            "adjustTimeStep no;").replace(controlDict(1, 1).find("deltaT 1e-4;"), 12, "deltaT 0.5;"));
    auto startFiles = [this] {
        auto all = snapshot(dir);
        for (auto it = all.begin(); it != all.end();)
        {
            it = it->first.rfind("0/", 0) == 0 ? std::next(it) : all.erase(it);
        }
        return all;
    };
    const auto before = startFiles();
    const Result r = run("sphFoam");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("Particle "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("after the step"), std::string::npos) << r.output;
    // The first step of 0.5 s passes (not a write time), the second fails:
    // its start is kept in its own time directory, and the start of the run
    // stays as it was.
    EXPECT_NE(r.output.find("Writing time 0.5 (last good state before the failure)"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_regular_file(dir / "0.5" / "uniform" / "time"));
    EXPECT_TRUE(startFiles() == before) << "0/ was changed";
}

TEST_F(SolverCaseTest, timeStepCollapseNamesTheLimitingParticleAndWritesTheState)
{
    // Steps not shortened for write times, each below minDeltaT.
    std::string dict = controlDict(0.02, 1000, "minDeltaT 1;\n");
    dict.replace(dict.find("writeControl adjustableRunTime;"), 31, "writeControl timeStep;");
    write("system/controlDict", dict);
    const Result r = run("sphFoam");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("fell below"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(minDeltaT)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Particle "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(before maxCo)"), std::string::npos) << r.output;
    std::size_t times = 0;
    for (const auto& e : fs::directory_iterator(dir))
    {
        times += e.is_directory() && std::isdigit(static_cast<unsigned char>(e.path().filename().string()[0]));
    }
    EXPECT_EQ(times, 2u) << "0 and the state after the collapsed step";
}

TEST_F(SolverCaseTest, timeNamesThatWouldCollideGetMorePrecision)
{
    // One significant digit cannot tell 1e-4 from 1.1e-4: every step is a
    // write, and each must land in its own directory.
    std::string dict = controlDict(1.2e-4, 1, "timePrecision 1;\n");
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"writeControl adjustableRunTime;", "writeControl timeStep;"},
                                   {"adjustTimeStep yes;", "adjustTimeStep no;"}, {"deltaT 1e-4;", "deltaT 1e-5;"}})
    {
        dict.replace(dict.find(from), from.size(), to);
    }
    write("system/controlDict", dict);
    const Result r = run("sphFoam");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("increased the timePrecision from 1 to 2"), std::string::npos) << r.output;
    std::size_t times = 0;
    for (const auto& e : fs::directory_iterator(dir))
    {
        times += e.is_directory() && std::isdigit(static_cast<unsigned char>(e.path().filename().string()[0]));
    }
    EXPECT_EQ(times, 13u) << "0 and the twelve steps of 1e-5 (1e-05 ... 0.0001, 0.00011, 0.00012)";
    EXPECT_TRUE(fs::is_directory(dir / "0.00011")) << r.output;
}

TEST_F(SolverCaseTest, timeOptionsPickTheStartTime)
{
    write("system/controlDict", controlDict(0.02, 0.01));
    ASSERT_EQ(run("sphFoam").status, 0);
    // controlDict says latestTime; -time 0.01 starts from the middle.
    write("system/controlDict", controlDict(0.02, 0.01));
    Result r = run("sphFoam", "-time 0.01 -dry-run");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Reading particle fields from " + dir.string() + "/0.01"), std::string::npos) << r.output;
    // startFrom firstTime; -latestTime overrides it.
    write("system/controlDict", controlDict(0.02, 0.01).replace(controlDict(0.02, 0.01).find("startFrom latestTime;"),
                                                                21, "startFrom firstTime; "));
    r = run("sphFoam", "-latestTime -dry-run");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Reading particle fields from " + dir.string() + "/0.02"), std::string::npos) << r.output;
    const auto before = snapshot(dir);
    r = run("sphFoam", "-time 0.015");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("no time directory"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" 0 0.01 0.02"), std::string::npos) << r.output;
    r = run("sphFoam", "-time abc");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("not a number"), std::string::npos) << r.output;
    EXPECT_TRUE(snapshot(dir) == before) << "the case was changed";
}

TEST_F(SolverCaseTest, aStartTimeWithoutItsDirectoryNamesTheKeywordAndItsLine)
{
    write("system/controlDict", controlDict(0.02, 0.01).replace(controlDict(0.02, 0.01).find("startFrom latestTime;"),
                                                                21, "startFrom startTime;\nstartTime 0.005;"));
    const auto before = snapshot(dir);
    const Result r = run("sphFoam");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("FOAM FATAL IO ERROR"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("keyword: startTime"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("controlDict at line 4."), std::string::npos) << r.output;
    EXPECT_EQ(snapshot(dir), before);
}

TEST_F(SolverCaseTest, stopAtWriteNowAndSigtermWriteAndStop)
{
    write("system/controlDict", controlDict(100, 50, "progressInterval 0.2;\n"));
    // Start a long run, then ask it to stop through the controlDict.
    const std::string log = (dir / "log.sphFoam").string();
    std::thread runner([&] { shell(bin + "/sphFoam -case " + dir.string() + " > " + log); });
    for (int i = 0; i < 200 && slurp(log).find("Time = ") == std::string::npos; ++i)
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a new mtime second
    write("system/controlDict", controlDict(100, 50, "progressInterval 0.2;\n").replace(
                                    controlDict(100, 50).find("stopAt endTime;"), 15, "stopAt writeNow;"));
    runner.join();
    const std::string out = slurp(log);
    EXPECT_NE(out.find("stopAt writeNow"), std::string::npos) << out;
    EXPECT_NE(out.find("End"), std::string::npos) << out;
    std::size_t times = 0;
    for (const auto& e : fs::directory_iterator(dir))
    {
        times += e.is_directory() && std::isdigit(static_cast<unsigned char>(e.path().filename().string()[0]));
    }
    EXPECT_EQ(times, 2u) << "0 and the time written on writeNow";

    // SIGTERM: the same, through the signal handler.
    write("system/controlDict", controlDict(100, 50, "progressInterval 0.2;\n"));
    const Result r = shell("( " + bin + "/sphFoam -case " + dir.string() + " > " + log + " & pid=$!; "
                           "for i in $(seq 100); do grep -q 'Time = ' " + log + " && break; sleep 0.05; done; "
                           "kill -TERM $pid; wait $pid; echo status=$? )");
    EXPECT_NE(r.output.find("status=0"), std::string::npos) << r.output;
    const std::string out2 = slurp(log);
    EXPECT_NE(out2.find("Signal 15 received"), std::string::npos) << out2;
    EXPECT_NE(out2.find("(signal)"), std::string::npos) << out2;
}
