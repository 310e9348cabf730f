// The sphToVTK executable, run as a process: its log, its exit status on
// errors, and that a failed run leaves the existing VTK/ folder as it was.
#include "TimeDirectory.H"
#include "VTKParticleWriter.H"
#include "vtkTestCase.H"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdlib>
#include <map>
#include <sys/wait.h>

using namespace sph;
using namespace sph::test;

namespace
{

struct RunResult
{
    int status;
    std::string output;  // stdout and stderr together
};

RunResult runSphToVTK(const TempCase& c, const std::string& options)
{
    const std::string log = c.dir() + "/../log.sphToVTK";
    const std::string cmd =
        std::string("'") + SPH_TO_VTK_EXE + "' -case '" + c.dir() + "' " + options + " > '" + log + "' 2>&1";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, fileText(log)};
}

void writeTime(const TempCase& c, const std::string& name, double value, WriteFormat format = WriteFormat::binary)
{
    writeTimeDirectory(c.dir(), name, makeParticles(37, value), TimeState{value, 1e-3, 0}, FieldFormat{format, 0});
}

// Every file in the folder with its bytes and modification time.
std::map<std::string, std::pair<std::string, fs::file_time_type>> snapshot(const std::string& dir)
{
    std::map<std::string, std::pair<std::string, fs::file_time_type>> files;
    for (const auto& e : fs::directory_iterator(dir))
    {
        files[e.path().filename().string()] = {fileText(e.path().string()), fs::last_write_time(e.path())};
    }
    return files;
}

} // namespace

TEST(VtkApp, ConvertsEveryTimeAndLogs)
{
    TempCase c;
    writeTime(c, "0", 0, WriteFormat::ascii);
    writeTime(c, "0.05", 0.05);
    const RunResult r = runSphToVTK(c, "");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Time = 0  particles: 37  -> VTK/rt_0.vtp"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Time = 0.05  particles: 37  -> VTK/rt_0.05.vtp"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_regular_file(c.vtkDir() + "/rt_0.vtp"));
    EXPECT_TRUE(fs::is_regular_file(c.vtkDir() + "/rt_0.05.vtp"));
    const auto entries = parseSeriesJson(fileText(c.vtkDir() + "/rt.vtp.series"));
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].name, "rt_0.vtp");
    EXPECT_EQ(entries[1].name, "rt_0.05.vtp");
    EXPECT_EQ(entries[1].time, 0.05);
}

TEST(VtkApp, LatestTimeKeepsEarlierSeriesEntries)
{
    TempCase c;
    writeTime(c, "0", 0);
    ASSERT_EQ(runSphToVTK(c, "").status, 0);
    writeTime(c, "0.1", 0.1);
    writeTime(c, "0.2", 0.2);
    const RunResult r = runSphToVTK(c, "-latestTime -fields '(U p)' -ascii");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_FALSE(fs::exists(c.vtkDir() + "/rt_0.1.vtp"));  // not selected
    const auto entries = parseSeriesJson(fileText(c.vtkDir() + "/rt.vtp.series"));
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].name, "rt_0.vtp");
    EXPECT_EQ(entries[1].name, "rt_0.2.vtp");
    EXPECT_EQ(entries[1].time, 0.2);

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((c.vtkDir() + "/rt_0.2.vtp").c_str());
    reader->Update();
    vtkPointData* pd = reader->GetOutput()->GetPointData();
    ASSERT_EQ(pd->GetNumberOfArrays(), 2);
    EXPECT_STREQ(pd->GetArrayName(0), "U");
    EXPECT_STREQ(pd->GetArrayName(1), "p");
    EXPECT_NE(fileText(c.vtkDir() + "/rt_0.2.vtp").find("format=\"ascii\""), std::string::npos);
}

TEST(VtkApp, MalformedFieldFailsAndLeavesVTKUnchanged)
{
    TempCase c;
    writeTime(c, "0", 0);
    ASSERT_EQ(runSphToVTK(c, "").status, 0);
    const auto before = snapshot(c.vtkDir());
    ASSERT_EQ(before.size(), 2u);  // rt_0.vtp and rt.vtp.series

    // A new time whose pressure list stops half way.
    writeTime(c, "0.1", 0.1, WriteFormat::ascii);
    const std::string p = c.dir() + "/0.1/p";
    const std::string text = fileText(p);
    std::ofstream(p, std::ios::trunc) << text.substr(0, text.find("(\n") + 40);

    const RunResult r = runSphToVTK(c, "-latestTime");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("FOAM FATAL IO ERROR"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(p), std::string::npos) << r.output;
    EXPECT_EQ(snapshot(c.vtkDir()), before);  // same files, bytes and times: no temporaries left
}

TEST(VtkApp, MissingFieldFileIsFatalIOError)
{
    TempCase c;
    writeTime(c, "0", 0);
    fs::remove(c.dir() + "/0/rho");
    const RunResult r = runSphToVTK(c, "");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("FOAM FATAL IO ERROR"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.dir() + "/0/rho"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(c.vtkDir()));
}

TEST(VtkApp, DryRunWritesNothing)
{
    TempCase c;
    writeTime(c, "0", 0);
    writeTime(c, "0.5", 0.5);
    const RunResult r = runSphToVTK(c, "-dry-run");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Time = 0.5  particles: 37  -> VTK/rt_0.5.vtp"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Would write VTK/rt.vtp.series (2 times)"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(c.vtkDir()));
}

TEST(VtkApp, NoTimeDirectoriesIsFatal)
{
    TempCase c;
    const RunResult r = runSphToVTK(c, "");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("FOAM FATAL ERROR"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("No time directories"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(c.vtkDir()));
}

TEST(VtkApp, NoTimeSelectedIsFatal)
{
    TempCase c;
    writeTime(c, "0", 0);
    const RunResult r = runSphToVTK(c, "-time 5");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("select none of the time directories (0)"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(c.vtkDir()));
}

TEST(VtkApp, UnknownFieldIsFatal)
{
    TempCase c;
    writeTime(c, "0", 0);
    const RunResult r = runSphToVTK(c, "-fields '(U nonsense)'");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("'nonsense'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(c.vtkDir()));
}
