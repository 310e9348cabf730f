// Runs the applications on real case directories: bad input exits 1 with
// FOAM FATAL (IO) ERROR naming file, line and keyword, and never touches
// results already on disk; -dry-run writes nothing; good input works.
#include "../common/runCommand.H"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace
{

using sphTestCommon::RunResult;
using sphTestCommon::run;
using sphTestCommon::slurp;
using sphTestCommon::snapshot;

const std::string bin = SPH_BIN_DIR;

class CaseTest : public ::testing::Test
{
protected:
    fs::path dir;

    void SetUp() override
    {
        dir = fs::temp_directory_path()
            / ("sphApps_" + std::to_string(::getpid()) + "_"
               + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant");
        write("constant/phaseProperties",
              "FoamFile { version 2.0; format ascii; class dictionary; object phaseProperties; }\n"
              "phases (water);\nwater { rho0 [1 -3 0 0 0 0 0] 1000; c0 20; }\n");
        write("system/sphParticlesDict", goodDict());
    }
    void TearDown() override { fs::remove_all(dir); }

    static std::string goodDict()
    {
        return "FoamFile { version 2.0; format ascii; class dictionary; object sphParticlesDict; }\n"  // 1
               "dimensions 2;\n"                                                                      // 2
               "dp 0.1;\n"                                                                            // 3
               "domain { min (0 0 0); max (1 1 0); }\n"                                               // 4
               "fluid\n"                                                                              // 5
               "{\n"                                                                                  // 6
               "    water\n"                                                                          // 7
               "    {\n"                                                                              // 8
               "        shape { type box; min (0 0 0); max (1 1 0); }\n"                              // 9
               "        phase water;\n"                                                               // 10
               "        p \"1000*9.81*(1 - y)\";\n"                                                   // 11
               "    }\n"                                                                              // 12
               "}\n"                                                                                  // 13
               "walls { tank { layers 2; sides (all); } }\n";                                         // 14
    }

    void write(const std::string& rel, const std::string& text) { std::ofstream(dir / rel) << text; }

    RunResult sph(const std::string& app, const std::string& args = "")
    {
        return run(bin + "/" + app + " -case " + dir.string() + " " + args);
    }

    // Generates once, then returns the state to compare against.
    std::map<std::string, std::string> generated()
    {
        const RunResult r = sph("sphParticles");
        EXPECT_EQ(r.status, 0) << r.output;
        return snapshot(dir);
    }

    // A bad sphParticlesDict: status 1, message with file/line/keyword, nothing changed.
    void expectRefused(const std::string& dictText, int line, const std::string& keyword)
    {
        const auto before = generated();
        write("system/sphParticlesDict", dictText);
        auto afterWrite = snapshot(dir);
        const RunResult r = sph("sphParticles");
        EXPECT_EQ(r.status, 1) << r.output;
        EXPECT_NE(r.output.find("FOAM FATAL IO ERROR"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("file: " + (dir / "system/sphParticlesDict").string() + " at line "
                                + std::to_string(line) + "."),
                  std::string::npos)
            << r.output;
        EXPECT_NE(r.output.find("keyword: " + keyword), std::string::npos) << r.output;
        EXPECT_EQ(snapshot(dir), afterWrite) << "existing results were modified";
        afterWrite.erase("system/sphParticlesDict");
        auto beforeNoDict = before;
        beforeNoDict.erase("system/sphParticlesDict");
        EXPECT_EQ(afterWrite, beforeNoDict);
    }

    static std::string replaced(std::string s, const std::string& from, const std::string& to)
    {
        const auto pos = s.find(from);
        EXPECT_NE(pos, std::string::npos) << from;
        return s.replace(pos, from.size(), to);
    }
};

} // namespace

TEST_F(CaseTest, generatesParticlesAndDomain)
{
    const RunResult r = sph("sphParticles");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir / "0/position"));
    EXPECT_TRUE(fs::exists(dir / "0/uniform/time"));
    EXPECT_TRUE(fs::exists(dir / "constant/domain"));
    // 10 x 10 fluid inside two wall layers on every side: 14 x 14.
    EXPECT_NE(r.output.find("Total particles: 196"), std::string::npos) << r.output;
}

TEST_F(CaseTest, dryRunWritesNothing)
{
    const auto before = snapshot(dir);
    const RunResult r = sph("sphParticles", "-dry-run");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Dry run"), std::string::npos);
    EXPECT_EQ(snapshot(dir), before);
    EXPECT_FALSE(fs::exists(dir / "0"));
}

TEST_F(CaseTest, missingSemicolon)
{
    expectRefused(replaced(goodDict(), "dp 0.1;", "dp 0.1"), 3, "dp");
}

TEST_F(CaseTest, negativeSpacing)
{
    expectRefused(replaced(goodDict(), "dp 0.1;", "dp -0.1;"), 3, "dp");
}

TEST_F(CaseTest, unknownShapeListsValidTypes)
{
    expectRefused(replaced(goodDict(), "type box;", "type cube;"), 9, "type");
    const RunResult r = sph("sphParticles");
    EXPECT_NE(r.output.find("polygon"), std::string::npos) << r.output;
}

TEST_F(CaseTest, unknownPhase)
{
    expectRefused(replaced(goodDict(), "phase water;", "phase oil;"), 10, "phase");
}

TEST_F(CaseTest, badExpression)
{
    expectRefused(replaced(goodDict(), "(1 - y)", "(1 - yy)"), 11, "p");
}

TEST_F(CaseTest, unclosedDictionary)
{
    expectRefused(replaced(goodDict(), "    }\n}\n", "    }\n"), 6, "fluid");
}

TEST_F(CaseTest, missingKeyword)
{
    expectRefused(replaced(goodDict(), "dimensions 2;\n", "\n"), 1, "dimensions");
}

TEST_F(CaseTest, missingPhasePropertiesFile)
{
    fs::remove(dir / "constant/phaseProperties");
    const RunResult r = sph("sphParticles");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("phaseProperties"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "0"));
}

TEST_F(CaseTest, badControlDictWriteFormat)
{
    write("system/controlDict", "FoamFile { object controlDict; }\nwriteFormat\n    hex;\n");
    const RunResult r = sph("sphParticles");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("keyword: writeFormat"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
}

TEST_F(CaseTest, controlDictSelectsBinary)
{
    write("system/controlDict", "FoamFile { object controlDict; }\nwriteFormat binary;\n");
    ASSERT_EQ(sph("sphParticles").status, 0);
    EXPECT_NE(slurp(dir / "0/U").find("format      binary;"), std::string::npos);
}

TEST(Applications, unknownOptionAndMissingCase)
{
    for (const char* app : {"sphParticles", "sphToVTK"})
    {
        RunResult r = run(bin + "/" + app + " -nonsense");
        EXPECT_EQ(r.status, 1) << app;
        EXPECT_NE(r.output.find("-case"), std::string::npos) << r.output;  // lists the valid options
        r = run(bin + "/" + app + " -case /nonexistent/case");
        EXPECT_EQ(r.status, 1) << app;
        EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
        r = run(bin + "/" + app + " -help");
        EXPECT_EQ(r.status, 0) << app;
        EXPECT_NE(r.output.find("-dry-run"), std::string::npos);
    }
}

TEST(Applications, everyTutorialSetUpDryRuns)
{
    // Each tutorial's dictionaries parse and generate (nothing written).
    std::size_t n = 0;
    for (const auto& e : fs::recursive_directory_iterator(SPH_TUTORIALS_DIR))
    {
        if (e.path().filename() == "sphParticlesDict")
        {
            const fs::path caseDir = e.path().parent_path().parent_path();
            const RunResult r = run(bin + "/sphParticles -dry-run -case " + caseDir.string());
            EXPECT_EQ(r.status, 0) << caseDir << "\n" << r.output;
            EXPECT_EQ(r.output.find("Warning"), std::string::npos) << r.output;
            ++n;
        }
    }
    EXPECT_GE(n, 1u);
}
