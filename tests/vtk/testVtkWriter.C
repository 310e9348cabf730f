// VTKParticleWriter: what it writes is read back with vtkXMLPolyDataReader
// and compared value by value with the particles it came from.
#include "TimeDirectory.H"
#include "VTKParticleWriter.H"
#include "error.H"
#include "vtkTestCase.H"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <tuple>

using namespace sph;
using namespace sph::test;

namespace
{

vtkSmartPointer<vtkPolyData> readVtp(const std::string& path)
{
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    return reader->GetOutput();
}

void expectArray(vtkPolyData* pd, const std::string& name, const std::vector<double>& v)
{
    vtkDataArray* a = pd->GetPointData()->GetArray(name.c_str());
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetDataType(), VTK_DOUBLE) << name;
    ASSERT_EQ(a->GetNumberOfComponents(), 1) << name;
    ASSERT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(v.size())) << name;
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        ASSERT_EQ(a->GetComponent(static_cast<vtkIdType>(i), 0), v[i]) << name << "[" << i << "]";
    }
}

void expectArray(vtkPolyData* pd, const std::string& name, const std::vector<int>& v)
{
    vtkDataArray* a = pd->GetPointData()->GetArray(name.c_str());
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetDataType(), VTK_INT) << name;
    ASSERT_EQ(a->GetNumberOfComponents(), 1) << name;
    ASSERT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(v.size())) << name;
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        ASSERT_EQ(a->GetComponent(static_cast<vtkIdType>(i), 0), v[i]) << name << "[" << i << "]";
    }
}

void expectVectors(vtkDataArray* a, const std::string& name, const std::vector<Vector>& v)
{
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetDataType(), VTK_DOUBLE) << name;
    ASSERT_EQ(a->GetNumberOfComponents(), 3) << name;
    ASSERT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(v.size())) << name;
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        for (int c = 0; c < 3; ++c)
        {
            ASSERT_EQ(a->GetComponent(static_cast<vtkIdType>(i), c), v[i][c]) << name << "[" << i << "]." << c;
        }
    }
}

std::vector<std::string> strings(vtkPolyData* pd, const char* name)
{
    auto* a = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray(name));
    std::vector<std::string> out;
    for (vtkIdType i = 0; a && i < a->GetNumberOfValues(); ++i)
    {
        out.push_back(a->GetValue(i));
    }
    return out;
}

} // namespace

// (field files on disk in binary?, VTK written as ascii?)
class VtkWriterRoundTrip : public ::testing::TestWithParam<std::tuple<bool, bool>>
{
};

TEST_P(VtkWriterRoundTrip, EveryPointCellAndArray)
{
    const auto [binaryFields, asciiVtk] = GetParam();
    TempCase c;
    const ParticleFields original = makeParticles(101);
    const TimeState state{0.05 + 1e-17, 1e-4, 500};  // a value the name "0.05" rounds
    writeTimeDirectory(c.dir(), "0.05", original, state,
                       FieldFormat{binaryFields ? WriteFormat::binary : WriteFormat::ascii, 0});

    TimeState readState;
    const ParticleFields f = readTimeDirectory(c.dir(), "0.05", &readState);
    const VTKParticleWriter writer(c.vtkDir(), "rt", asciiVtk);
    const std::string path = writer.write(f, readState.value, "0.05");
    EXPECT_EQ(path, c.vtkDir() + "/rt_0.05.vtp");

    // The file says what it is: compressed raw appended binary, or plain ascii.
    const std::string text = fileText(path);
    EXPECT_NE(text.find("type=\"PolyData\""), std::string::npos);
    if (asciiVtk)
    {
        EXPECT_NE(text.find("format=\"ascii\""), std::string::npos);
        EXPECT_EQ(text.find("compressor="), std::string::npos);
    }
    else
    {
        EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
        EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
        EXPECT_EQ(text.find("format=\"ascii\""), std::string::npos);
    }

    const auto pd = readVtp(path);
    const auto n = static_cast<vtkIdType>(original.size());
    ASSERT_EQ(pd->GetNumberOfPoints(), n);
    expectVectors(pd->GetPoints()->GetData(), "position", original.position);

    // One vertex cell per particle, cell i holding point i; no other cells.
    ASSERT_EQ(pd->GetNumberOfVerts(), n);
    EXPECT_EQ(pd->GetNumberOfLines() + pd->GetNumberOfPolys() + pd->GetNumberOfStrips(), 0);
    vtkCellArray* verts = pd->GetVerts();
    for (vtkIdType i = 0; i < n; ++i)
    {
        vtkIdType npts = 0;
        const vtkIdType* ids = nullptr;
        verts->GetCellAtId(i, npts, ids);
        ASSERT_EQ(npts, 1);
        ASSERT_EQ(ids[0], i);
    }

    vtkPointData* pointData = pd->GetPointData();
    const std::vector<std::string> names{"U", "rho", "p", "mass", "h", "phase", "kind", "alpha", "force"};
    ASSERT_EQ(pointData->GetNumberOfArrays(), static_cast<int>(names.size()));
    for (std::size_t i = 0; i < names.size(); ++i)
    {
        EXPECT_EQ(pointData->GetArrayName(static_cast<int>(i)), names[i]);
    }
    expectVectors(pointData->GetArray("U"), "U", original.U);
    expectArray(pd, "rho", original.rho);
    expectArray(pd, "p", original.p);
    expectArray(pd, "mass", original.mass);
    expectArray(pd, "h", original.h);
    expectArray(pd, "phase", original.phase);
    expectArray(pd, "kind", original.kind);
    expectArray(pd, "alpha", original.extraScalars.at("alpha"));
    expectVectors(pointData->GetArray("force"), "force", original.extraVectors.at("force"));

    vtkDataArray* time = pd->GetFieldData()->GetArray("TimeValue");
    ASSERT_NE(time, nullptr);
    ASSERT_EQ(time->GetNumberOfTuples(), 1);
    EXPECT_EQ(time->GetTuple1(0), state.value);
    EXPECT_EQ(strings(pd, "PhaseNames"), original.phaseNames);
    EXPECT_EQ(strings(pd, "KindNames"), particleKindNames());

    // Nothing else in the folder: the temporary file was renamed away.
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(c.vtkDir()))
    {
        ++files;
    }
    EXPECT_EQ(files, 1u);
}

INSTANTIATE_TEST_SUITE_P(Formats, VtkWriterRoundTrip,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool()),
                         [](const ::testing::TestParamInfo<std::tuple<bool, bool>>& info) {
                             return std::string(std::get<0>(info.param) ? "binaryFields" : "asciiFields")
                                 + (std::get<1>(info.param) ? "_asciiVtk" : "_binaryVtk");
                         });

TEST(VtkWriter, FieldSubset)
{
    TempCase c;
    const ParticleFields f = makeParticles(10);
    const VTKParticleWriter writer(c.vtkDir(), "rt", false, {"p", "position", "U"});
    EXPECT_EQ(writer.arrayNames(f), (std::vector<std::string>{"U", "p"}));  // file order, not -fields order
    const auto pd = readVtp(writer.write(f, 0, "0"));
    ASSERT_EQ(pd->GetNumberOfPoints(), 10);
    ASSERT_EQ(pd->GetPointData()->GetNumberOfArrays(), 2);
    expectArray(pd, "p", f.p);
    expectVectors(pd->GetPointData()->GetArray("U"), "U", f.U);
    // Metadata is written whatever the subset.
    EXPECT_EQ(strings(pd, "PhaseNames"), f.phaseNames);
}

TEST(VtkWriter, UnknownFieldIsFatalAndWritesNothing)
{
    TempCase c;
    const VTKParticleWriter writer(c.vtkDir(), "rt", false, {"U", "nonsense"});
    try
    {
        writer.write(makeParticles(5), 0, "0");
        FAIL() << "no error for an unknown field";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(e.message().find("'nonsense'"), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("alpha"), std::string::npos) << e.message();  // lists what there is
    }
    EXPECT_FALSE(fs::exists(c.vtkDir()));
}

TEST(VtkWriter, NoParticles)
{
    TempCase c;
    ParticleFields f;
    f.phaseNames = {"water"};
    const auto pd = readVtp(VTKParticleWriter(c.vtkDir(), "rt").write(f, 1.5, "1.5"));
    EXPECT_EQ(pd->GetNumberOfPoints(), 0);
    EXPECT_EQ(pd->GetNumberOfVerts(), 0);
    EXPECT_EQ(pd->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 1.5);
}

TEST(VtkSeries, SortedByTimeWithExactTimes)
{
    TempCase c;
    const VTKParticleWriter writer(c.vtkDir(), "rt");
    // Written out of order; "10" < "2" as text, so a name sort would fail.
    const std::vector<std::pair<std::string, double>> times{{"10", 10}, {"0.3", 0.1 + 0.2}, {"2", 2}};
    for (const auto& t : times)
    {
        writer.write(makeParticles(4), t.second, t.first);
        writer.writeSeries({{writer.fileName(t.first), t.second}});
    }
    const std::string json = fileText(c.vtkDir() + "/rt.vtp.series");
    EXPECT_EQ(json,
              "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n"
              "    { \"name\" : \"rt_0.3.vtp\", \"time\" : 0.30000000000000004 },\n"
              "    { \"name\" : \"rt_2.vtp\", \"time\" : 2 },\n"
              "    { \"name\" : \"rt_10.vtp\", \"time\" : 10 }\n"
              "  ]\n}\n");

    // A later run given only a new time keeps the earlier entries, and their
    // exact times (from the old series, not from the rounded file names).
    writer.write(makeParticles(4), 0.5, "0.5");
    writer.writeSeries({{"rt_0.5.vtp", 0.5}});
    const auto entries = parseSeriesJson(fileText(c.vtkDir() + "/rt.vtp.series"));
    ASSERT_EQ(entries.size(), 4u);
    EXPECT_EQ(entries[0].name, "rt_0.3.vtp");
    EXPECT_EQ(entries[0].time, 0.1 + 0.2);
    EXPECT_EQ(entries[1].name, "rt_0.5.vtp");
    EXPECT_EQ(entries[2].name, "rt_2.vtp");
    EXPECT_EQ(entries[3].name, "rt_10.vtp");
}

TEST(VtkSeries, ListsOnlyThisCasesFiles)
{
    TempCase c;
    fs::create_directories(c.vtkDir());
    for (const char* name : {"rt_0.vtp", "rt_1e-05.vtp", "rtx_0.1.vtp", "rt_final.vtp", ".rt_0.2.vtp.tmp12.0",
                             "other_0.vtp", "rt_0.3.vtu"})
    {
        std::ofstream(c.vtkDir() + "/" + name) << "x";
    }
    const auto entries = VTKParticleWriter(c.vtkDir(), "rt").seriesEntries();
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].name, "rt_0.vtp");
    EXPECT_EQ(entries[0].time, 0);
    EXPECT_EQ(entries[1].name, "rt_1e-05.vtp");
    EXPECT_EQ(entries[1].time, 1e-05);
}

TEST(VtkSeries, JsonRoundTripAndBadText)
{
    const std::vector<VTKSeriesEntry> in{{"a_0.vtp", 0}, {"a_1e-07.vtp", 1e-7}, {"a_0.1.vtp", 0.1 + 0.2}};
    const auto out = parseSeriesJson(seriesJson(in));
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
    {
        EXPECT_EQ(out[i].name, in[i].name);
        EXPECT_EQ(out[i].time, in[i].time);
    }
    EXPECT_TRUE(parseSeriesJson(seriesJson({})).empty());
    // ParaView's own spacing, time before name.
    const auto pv = parseSeriesJson(R"({"file-series-version":"1.0","files":[{"time":2.5,"name":"x.vtp"}]})");
    ASSERT_EQ(pv.size(), 1u);
    EXPECT_EQ(pv[0].name, "x.vtp");
    EXPECT_EQ(pv[0].time, 2.5);
    EXPECT_TRUE(parseSeriesJson("{\"files\" : [ { \"name\" : \"x.vtp\" } ]}").empty());
    EXPECT_TRUE(parseSeriesJson("not json").empty());
}

TEST(VtkWriter, ParseWordList)
{
    EXPECT_EQ(parseWordList("(U p)"), (std::vector<std::string>{"U", "p"}));
    EXPECT_EQ(parseWordList(" U,p  rho "), (std::vector<std::string>{"U", "p", "rho"}));
    EXPECT_TRUE(parseWordList("()").empty());
}
