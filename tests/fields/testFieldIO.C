// Field files and time directories: exact ascii and binary round trips,
// atomic replacement, and clear errors for damaged files.
#include "FieldIO.H"
#include "TimeDirectory.H"
#include "error.H"
#include "fileOps.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace fs = std::filesystem;
using namespace sph;

namespace
{

struct TempCase : ::testing::Test
{
    fs::path dir;
    void SetUp() override
    {
        // A parameterised test's name holds a '/' ("givesFileLineAndField/noHeader"):
        // kept, it would make a nested folder whose parent TearDown leaves behind.
        std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        std::replace(name.begin(), name.end(), '/', '_');
        dir = fs::temp_directory_path() / ("sphFieldIO_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string path(const std::string& f) const { return (dir / f).string(); }
};

// Values chosen to be awkward for text: thirds, tiny, huge, negative zero.
ParticleFields awkwardFields(std::size_t n)
{
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-1, 1);
    ParticleFields f;
    f.phaseNames = {"water", "oil"};
    for (std::size_t i = 0; i < n; ++i)
    {
        const double s = u(rng);
        f.append({s / 3, 1e-300 * s, 1e300 * s}, {std::nextafter(1.0, 2.0), -0.0, s}, 1000 + s,
                 s * 1e5, 1e-6 / 3, 0.013 + s * 1e-17, static_cast<int>(i % 2), static_cast<int>(i % 5));
    }
    f.extraScalars["C"] = std::vector<double>(n, 1.0 / 7);
    f.extraVectors["gradC"] = std::vector<Vector>(n, Vector(1.0 / 3, 2.0 / 3, -1.0 / 9));
    return f;
}

void expectBitwiseEqual(const ParticleFields& a, const ParticleFields& b)
{
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.phaseNames, b.phaseNames);
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        for (int c = 0; c < 3; ++c)
        {
            EXPECT_EQ(std::signbit(a.U[i][c]), std::signbit(b.U[i][c]));
            EXPECT_EQ(a.position[i][c], b.position[i][c]) << "particle " << i;
            EXPECT_EQ(a.U[i][c], b.U[i][c]);
        }
        EXPECT_EQ(a.rho[i], b.rho[i]);
        EXPECT_EQ(a.p[i], b.p[i]);
        EXPECT_EQ(a.mass[i], b.mass[i]);
        EXPECT_EQ(a.h[i], b.h[i]);
        EXPECT_EQ(a.phase[i], b.phase[i]);
        EXPECT_EQ(a.kind[i], b.kind[i]);
    }
    EXPECT_EQ(a.extraScalars, b.extraScalars);
    ASSERT_EQ(a.extraVectors.size(), b.extraVectors.size());
    for (const auto& e : a.extraVectors)
    {
        EXPECT_TRUE(e.second == b.extraVectors.at(e.first));
    }
}

} // namespace

TEST_F(TempCase, asciiRoundTripIsExact)
{
    const ParticleFields f = awkwardFields(257);
    writeTimeDirectory(dir.string(), "0.05", f, {0.05, 1e-4, 500}, {WriteFormat::ascii, 0});
    TimeState t;
    const ParticleFields g = readTimeDirectory(dir.string(), "0.05", &t);
    expectBitwiseEqual(f, g);
    EXPECT_EQ(t.value, 0.05);
    EXPECT_EQ(t.deltaT, 1e-4);
    EXPECT_EQ(t.index, 500);
}

TEST_F(TempCase, binaryRoundTripIsExact)
{
    const ParticleFields f = awkwardFields(1000);
    writeTimeDirectory(dir.string(), "1", f, {1.0 / 3, 1e-5, 7}, {WriteFormat::binary, 0});
    TimeState t;
    const ParticleFields g = readTimeDirectory(dir.string(), "1", &t);
    expectBitwiseEqual(f, g);
    EXPECT_EQ(t.value, 1.0 / 3);
}

TEST_F(TempCase, asciiWithPrecisionRoundsAsAsked)
{
    const std::vector<double> v{1.0 / 3, 2.0 / 3};
    writeField(path("s"), "s", "0", v, {WriteFormat::ascii, 4});
    const auto r = readField<double>(path("s"));
    EXPECT_DOUBLE_EQ(r[0], 0.3333);
    EXPECT_DOUBLE_EQ(r[1], 0.6667);
}

TEST_F(TempCase, emptyFieldsRoundTrip)
{
    for (auto fmt : {WriteFormat::ascii, WriteFormat::binary})
    {
        writeField(path("e"), "e", "0", std::vector<Vector>{}, {fmt, 0});
        EXPECT_TRUE(readField<Vector>(path("e")).empty());
    }
}

TEST_F(TempCase, uniformListIsRead)
{
    std::ofstream(path("u")) << "FoamFile { version 2.0; format ascii; class labelField; object u; }\n4{3}\n";
    EXPECT_EQ(readField<int>(path("u")), std::vector<int>(4, 3));
}

TEST_F(TempCase, headerCarriesExtraEntries)
{
    Dictionary extra;
    extra.set("phaseNames", "(water oil)");
    writeField(path("phase"), "phase", "0", std::vector<int>{0, 1}, {WriteFormat::binary, 0}, &extra);
    Dictionary header;
    readField<int>(path("phase"), &header);
    EXPECT_EQ(header.get<std::vector<std::string>>("phaseNames"), (std::vector<std::string>{"water", "oil"}));
    EXPECT_EQ(header.get<std::string>("class"), "labelField");
}

TEST_F(TempCase, rewritingATimeReplacesItWholeAndLeavesNoTemporaries)
{
    writeTimeDirectory(dir.string(), "0", awkwardFields(10), {}, {WriteFormat::ascii, 0});
    std::ofstream(path("0/stale")) << "FoamFile { class scalarField; object stale; }\n10{1}\n";
    writeTimeDirectory(dir.string(), "0", awkwardFields(20), {}, {WriteFormat::binary, 0});
    EXPECT_EQ(readTimeDirectory(dir.string(), "0").size(), 20u);
    EXPECT_FALSE(fs::exists(path("0/stale")));  // the old directory went as a whole
    for (const auto& e : fs::directory_iterator(dir))
    {
        EXPECT_NE(e.path().filename().string()[0], '.') << "left over: " << e.path();
    }
}

TEST_F(TempCase, failedWriteLeavesTheOldTimeUntouched)
{
    writeTimeDirectory(dir.string(), "0", awkwardFields(10), {}, {WriteFormat::ascii, 0});
    ParticleFields bad = awkwardFields(10);
    bad.rho.pop_back();  // inconsistent sizes: refused before anything is written
    EXPECT_THROW(writeTimeDirectory(dir.string(), "0", bad, {}, {WriteFormat::ascii, 0}), FatalError);
    EXPECT_EQ(readTimeDirectory(dir.string(), "0").size(), 10u);
}

// ---- damaged files: FatalIOError naming the file and the field

struct DamagedField
{
    const char* name;
    const char* text;
    int line;
};

class DamagedFieldTest : public TempCase, public ::testing::WithParamInterface<DamagedField>
{
};

TEST_P(DamagedFieldTest, givesFileLineAndField)
{
    const DamagedField& c = GetParam();
    const std::string file = path(c.name);
    std::ofstream(file) << c.text;
    try
    {
        readField<Vector>(file);
        FAIL() << "no error for " << c.name;
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), file) << e.report();
        EXPECT_EQ(e.line(), c.line) << e.report();
        EXPECT_FALSE(e.keyword().empty());
    }
}

INSTANTIATE_TEST_SUITE_P(
    FieldIO, DamagedFieldTest,
    ::testing::Values(
        DamagedField{"noHeader", "3\n(\n(0 0 0)\n)\n", 1},
        DamagedField{"wrongClass", "FoamFile\n{\n    class scalarField;\n    object U;\n}\n1\n(\n0\n)\n", 3},
        DamagedField{"noCount", "FoamFile { class vectorField; object U; }\n\n(\n(0 0 0)\n)\n", 3},
        DamagedField{"tooShort", "FoamFile { class vectorField; object U; }\n3\n(\n(0 0 0)\n(1 1 1)\n)\n", 6},
        DamagedField{"tooLong", "FoamFile { class vectorField; object U; }\n1\n(\n(0 0 0)\n(1 1 1)\n)\n", 5},
        DamagedField{"badComponent", "FoamFile { class vectorField; object U; }\n2\n(\n(0 0 0)\n(1 x 1)\n)\n", 5},
        DamagedField{"twoComponents", "FoamFile { class vectorField; object U; }\n1\n(\n(0 0)\n)\n", 4},
        DamagedField{"truncatedBinary",
                     "FoamFile { format binary; class vectorField; object U; }\n100\n(\x01\x02\x03", 3},
        DamagedField{"badFormat", "FoamFile\n{\n    format hex;\n    class vectorField;\n    object U;\n}\n0()\n", 3},
        DamagedField{"unclosedHeader", "FoamFile\n{\n    class vectorField;\n", 2}),
    [](const ::testing::TestParamInfo<DamagedField>& i) { return std::string(i.param.name); });

TEST_F(TempCase, missingTimeDirectoryIsAnError)
{
    EXPECT_THROW(readTimeDirectory(dir.string(), "3"), FatalError);
}

TEST_F(TempCase, phaseOutsideTheNamesIsAnError)
{
    ParticleFields f = awkwardFields(3);
    f.phase[1] = 5;
    writeTimeDirectory(dir.string(), "0", f, {}, {WriteFormat::ascii, 0});
    EXPECT_THROW(readTimeDirectory(dir.string(), "0"), FatalError);
}

TEST(FileOps, atomicFileWriteReplacesContent)
{
    const fs::path p = fs::temp_directory_path() / ("sphAtomic_" + std::to_string(::getpid()));
    writeFileAtomic(p.string(), "first");
    writeFileAtomic(p.string(), "second");
    EXPECT_EQ(readFile(p.string()), "second");
    fs::remove(p);
}
