// The sets syntax: dictionary and list forms, the uniform points, the axis
// columns, and every error naming its keyword and line.
#include "LineSampler.H"
#include "SampleSet.H"
#include "numberFormat.H"
#include "reportUnusedKeys.H"
#include "samplingTestCase.H"

#include <sstream>

using namespace sph;
using namespace sphTest;

namespace
{

Dictionary parse(const std::string& text) { return Dictionary::parse(text, "sampleDict"); }

std::string coordinate(const SampleSet& s, std::size_t i)
{
    std::string line;
    s.appendCoordinate(line, i);
    return line;
}

} // namespace

TEST(SampleSets, DictionaryAndListFormsAgree)
{
    const Dictionary asDict = parse(
        "sets\n{\n"
        "    vertical { type uniform; axis y; start (0.5 0 0); end (0.5 1 0); nPoints 11; }\n"
        "    horizontal { type uniform; axis distance; start (0 0.25 0); end (2 0.25 0); nPoints 5; }\n"
        "}\n");
    const Dictionary asList = parse(
        "sets\n(\n"
        "    vertical { type uniform; axis y; start (0.5 0 0); end (0.5 1 0); nPoints 11; }\n"
        "    horizontal { type uniform; axis distance; start (0 0.25 0); end (2 0.25 0); nPoints 5; }\n"
        ");\n");
    const auto a = SampleSet::readSets(asDict);
    const auto b = SampleSet::readSets(asList);
    ASSERT_EQ(a.size(), 2u);
    ASSERT_EQ(b.size(), 2u);
    for (std::size_t s = 0; s < 2; ++s)
    {
        EXPECT_EQ(a[s].name(), b[s].name());
        EXPECT_EQ(a[s].axis(), b[s].axis());
        ASSERT_EQ(a[s].points().size(), b[s].points().size());
        for (std::size_t i = 0; i < a[s].points().size(); ++i)
        {
            EXPECT_EQ(a[s].points()[i], b[s].points()[i]);
        }
    }
    EXPECT_EQ(a[0].name(), "vertical");
    EXPECT_EQ(a[1].name(), "horizontal");
    EXPECT_EQ(a[0].axis(), SampleSet::Axis::y);
    EXPECT_EQ(a[1].axis(), SampleSet::Axis::distance);
}

TEST(SampleSets, UniformPointsIncludeBothEnds)
{
    const auto sets = SampleSet::readSets(
        parse("sets { l { type uniform; axis xyz; start (0.1 0.2 0.3); end (1.1 -0.8 0.7); nPoints 7; } }"));
    const auto& p = sets[0].points();
    ASSERT_EQ(p.size(), 7u);
    EXPECT_EQ(p.front(), Vector(0.1, 0.2, 0.3));
    EXPECT_EQ(p.back(), Vector(1.1, -0.8, 0.7));
    const Vector step = (p.back() - p.front()) / 6.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Vector expected = p.front() + static_cast<double>(i) * step;
        EXPECT_NEAR(p[i].x, expected.x, 1e-15);
        EXPECT_NEAR(p[i].y, expected.y, 1e-15);
        EXPECT_NEAR(p[i].z, expected.z, 1e-15);
    }
}

TEST(SampleSets, OnePointIsTheStart)
{
    const auto sets = SampleSet::readSets(
        parse("sets { l { type uniform; axis x; start (0.1 0.2 0); end (1 1 0); nPoints 1; } }"));
    ASSERT_EQ(sets[0].points().size(), 1u);
    EXPECT_EQ(sets[0].points()[0], Vector(0.1, 0.2, 0));
}

TEST(SampleSets, EveryAxisWritesItsColumns)
{
    const std::string line = "start (0.2 0.3 0.5); end (1.4 1.9 0.5); nPoints 3; }";
    const Dictionary d = parse("sets ( ax { type uniform; axis x; " + line + " ay { type uniform; axis y; " + line
                               + " az { type uniform; axis z; " + line + " axyz { type uniform; axis xyz; " + line
                               + " ad { type uniform; axis distance; " + line + " );");
    const auto sets = SampleSet::readSets(d);
    ASSERT_EQ(sets.size(), 5u);
    const Vector mid = sets[0].points()[1];
    EXPECT_EQ(coordinate(sets[0], 1), formatScalar(mid.x));
    EXPECT_EQ(coordinate(sets[1], 1), formatScalar(mid.y));
    EXPECT_EQ(coordinate(sets[2], 1), "0.5");
    EXPECT_EQ(coordinate(sets[3], 1), formatScalar(mid.x) + " " + formatScalar(mid.y) + " 0.5");
    EXPECT_EQ(coordinate(sets[4], 0), "0");
    EXPECT_EQ(coordinate(sets[4], 2), formatScalar(mag(sets[4].end() - sets[4].start())));
    EXPECT_NEAR(std::stod(coordinate(sets[4], 2)), 2.0, 1e-15);
    EXPECT_NEAR(std::stod(coordinate(sets[4], 1)), 1.0, 1e-15);
}

TEST(SampleSets, UnknownTypeListsUniform)
{
    const Dictionary d = parse("sets\n{\n    l\n    {\n        type cloud;\n        axis x;\n    }\n}\n");
    const std::string msg = expectIOError([&] { SampleSet::readSets(d); }, "type", 5);
    EXPECT_NE(msg.find("cloud"), std::string::npos) << msg;
    EXPECT_NE(msg.find("uniform"), std::string::npos) << msg;
}

TEST(SampleSets, UnknownAxisListsTheValidOnes)
{
    const Dictionary d =
        parse("sets\n(\n    l\n    {\n        type uniform;\n        axis w;\n        start (0 0 0);\n    }\n);\n");
    const std::string msg = expectIOError([&] { SampleSet::readSets(d); }, "axis", 6);
    for (const char* a : {"x", "y", "z", "xyz", "distance"})
    {
        EXPECT_NE(msg.find(std::string("    ") + a + "\n"), std::string::npos) << a << " in " << msg;
    }
}

TEST(SampleSets, NPointsMustBeAtLeastOne)
{
    const Dictionary d = parse(
        "sets\n{\n    l { type uniform; axis x; start (0 0 0); end (1 0 0);\n        nPoints 0; }\n}\n");
    const std::string msg = expectIOError([&] { SampleSet::readSets(d); }, "nPoints", 4);
    EXPECT_NE(msg.find("at least 1"), std::string::npos) << msg;
    expectIOError([&] { SampleSet::readSets(parse("sets { l { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 2.5; } }")); },
                  "nPoints");
}

TEST(SampleSets, MissingStartNamesIt)
{
    const Dictionary d = parse("sets\n{\n    l\n    {\n        type uniform; axis x;\n        end (1 0 0); nPoints 3;\n    }\n}\n");
    // A missing keyword points at the dictionary that should hold it.
    const std::string msg = expectIOError([&] { SampleSet::readSets(d); }, "start", 4);
    EXPECT_NE(msg.find("start"), std::string::npos) << msg;
}

TEST(SampleSets, ListItemsNeedNamesAndNamesMustBeUnique)
{
    const std::string msg = expectIOError(
        [&] { SampleSet::readSets(parse("sets\n(\n    { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 2; }\n);\n")); },
        "sets", 3);
    EXPECT_NE(msg.find("no name"), std::string::npos) << msg;
    const std::string dup = expectIOError(
        [&] {
            SampleSet::readSets(parse("sets\n(\n    a { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 2; }\n"
                                      "    a { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 2; }\n);\n"));
        },
        "sets", 4);
    EXPECT_NE(dup.find("twice"), std::string::npos) << dup;
    expectIOError([&] { SampleSet::readSets(parse("sets\n{\n    a 3;\n}\n")); }, "a", 3);
    expectIOError([&] { SampleSet::readSets(parse("sets ( );\n")); }, "sets");
    expectIOError([&] { SampleSet::readSets(parse("other 1;\n")); }, "sets");
}

TEST(SampleSets, SamplerReadsOpenFOAMKeywordsAndNothingIsLeftUnused)
{
    for (const char* sets : {"sets ( l { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 2; } );\n",
                             "sets { l { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 2; } }\n"})
    {
        const Dictionary d = parse(std::string("type sets;\nfields (U p);\nsetFormat raw;\ninterpolationScheme cellPoint;\n") + sets);
        d.markUsed("type");  // read by the caller (function object factory or sphSample)
        LineSampler s(d);
        EXPECT_EQ(s.fieldNames(), (std::vector<std::string>{"U", "p"}));
        std::ostringstream unused;
        EXPECT_EQ(reportUnusedKeys(unused, d), 0u) << unused.str();
    }
}

TEST(SampleSets, OnlyTheRawSetFormat)
{
    const Dictionary d = parse("fields (p);\nsetFormat vtk;\nsets ( l { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 2; } );\n");
    const std::string msg = expectIOError([&] { LineSampler s(d); }, "setFormat", 2);
    EXPECT_NE(msg.find("raw"), std::string::npos) << msg;
}

TEST(SampleSets, UnknownFieldListsTheValidNames)
{
    const Dictionary d = parse("sets ( l { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 2; } );\n"
                               "\nfields (U pressure);\n");
    LineSampler s(d);
    ParticleFields f;
    f.extraScalars["alpha"];
    f.extraVectors["vorticity"];
    f.append(Vector(), Vector(), 1000, 0, 1, 1, 0, fluid);
    const std::string msg = expectIOError([&] { s.checkFields(f); }, "fields", 3);
    EXPECT_NE(msg.find("'pressure'"), std::string::npos) << msg;
    for (const char* n : {"U", "rho", "p", "mass", "h", "phase", "alpha", "vorticity"})
    {
        EXPECT_NE(msg.find(std::string("    ") + n + "\n"), std::string::npos) << n << " in " << msg;
    }
    // The same error from sample(), before anything is interpolated.
    const RunState state = makeState(f);
    expectIOError([&] { s.sample(state); }, "fields", 3);
}

TEST(SampleSets, FieldsMustBeAListOfDistinctNames)
{
    const std::string sets = "sets ( l { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 2; } );\n";
    expectIOError([&] { LineSampler s(parse(sets + "fields ();\n")); }, "fields", 2);
    expectIOError([&] { LineSampler s(parse(sets + "fields (p U p);\n")); }, "fields", 2);
    expectIOError([&] { LineSampler s(parse(sets)); }, "fields");
}
