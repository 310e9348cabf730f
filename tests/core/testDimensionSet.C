// DimensionSet::parse and str(), and dimensioned dictionary entries.
#include "Dictionary.H"
#include "DimensionSet.H"
#include "error.H"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using namespace sph;

namespace
{

// The reason DimensionSet::parse gives, or "" when it parses.
std::string parseError(const std::string& inside)
{
    try
    {
        DimensionSet::parse(inside);
    }
    catch (const std::invalid_argument& e)
    {
        return e.what();
    }
    return "";
}

} // namespace

// ---------------------------------------------------------------------------
// DimensionSet

TEST(DimensionSet, constructionIndexingAndComparison)
{
    const DimensionSet d(1, -1, -2);
    EXPECT_DOUBLE_EQ(d[DimensionSet::mass], 1);
    EXPECT_DOUBLE_EQ(d[DimensionSet::length], -1);
    EXPECT_DOUBLE_EQ(d[DimensionSet::time], -2);
    EXPECT_DOUBLE_EQ(d[DimensionSet::temperature], 0);
    EXPECT_DOUBLE_EQ(d[DimensionSet::luminous], 0);
    EXPECT_EQ(d, dimensions::pressure);
    EXPECT_NE(d, dimensions::density);
    EXPECT_EQ(DimensionSet(), dimensions::none);
    DimensionSet e;
    e[DimensionSet::current] = 1;
    EXPECT_NE(e, dimensions::none);
    EXPECT_EQ(e, DimensionSet(0, 0, 0, 0, 0, 1, 0));
    // Exponents compare with a small tolerance (units multiplied out).
    EXPECT_EQ(DimensionSet(0, 1.0 / 3 + 1.0 / 3 + 1.0 / 3, 0), dimensions::length);
    EXPECT_NE(DimensionSet(0, 1.001, 0), dimensions::length);
}

TEST(DimensionSet, str)
{
    EXPECT_EQ(dimensions::kinematicViscosity.str(), "[0 2 -1 0 0 0 0]");
    EXPECT_EQ(dimensions::none.str(), "[0 0 0 0 0 0 0]");
    EXPECT_EQ(dimensions::pressure.str(), "[1 -1 -2 0 0 0 0]");
    EXPECT_EQ(DimensionSet(0, 0.5, 0, 1, 2, 3, -4).str(), "[0 0.5 0 1 2 3 -4]");
    // str() parses back to the same set.
    const DimensionSet d(1, -3, 0, 0, 0, 0, 0.5);
    const std::string s = d.str();
    EXPECT_EQ(DimensionSet::parse(s.substr(1, s.size() - 2)), d);
}

TEST(DimensionSet, parseExponents)
{
    EXPECT_EQ(DimensionSet::parse("0 2 -1 0 0 0 0"), dimensions::kinematicViscosity);
    EXPECT_EQ(DimensionSet::parse("1 -3 0 0 0"), dimensions::density);  // 5-exponent form
    EXPECT_EQ(DimensionSet::parse("  0\t1  -2 0 0 0 0 "), dimensions::acceleration);
    EXPECT_EQ(DimensionSet::parse("0 0 0 1 0 0 0"), DimensionSet(0, 0, 0, 1));
    EXPECT_EQ(DimensionSet::parse("0 0 0 0 0 0 1"), DimensionSet(0, 0, 0, 0, 0, 0, 1));
    EXPECT_EQ(DimensionSet::parse("0 0.5 0 0 0"), DimensionSet(0, 0.5, 0));
    EXPECT_EQ(DimensionSet::parse(""), dimensions::none);
}

TEST(DimensionSet, parseUnits)
{
    EXPECT_EQ(DimensionSet::parse("m^2/s"), dimensions::kinematicViscosity);
    EXPECT_EQ(DimensionSet::parse("kg/m^3"), dimensions::density);
    EXPECT_EQ(DimensionSet::parse("kg m^-3"), dimensions::density);
    EXPECT_EQ(DimensionSet::parse("m s^-2"), dimensions::acceleration);
    EXPECT_EQ(DimensionSet::parse("m/s^2"), dimensions::acceleration);
    EXPECT_EQ(DimensionSet::parse("m/s"), dimensions::velocity);
    EXPECT_EQ(DimensionSet::parse("kg/m/s"), dimensions::dynamicViscosity);
    EXPECT_EQ(DimensionSet::parse("Pa s"), dimensions::dynamicViscosity);
    EXPECT_EQ(DimensionSet::parse("Pa"), dimensions::pressure);
    EXPECT_EQ(DimensionSet::parse("N/m^2"), dimensions::pressure);
    EXPECT_EQ(DimensionSet::parse("N/m"), dimensions::surfaceTension);
    EXPECT_EQ(DimensionSet::parse("kg*m/s^2"), DimensionSet(1, 1, -2));
    EXPECT_EQ(DimensionSet::parse("N*m"), DimensionSet::parse("J"));
    EXPECT_EQ(DimensionSet::parse("J/s"), DimensionSet::parse("W"));
    EXPECT_EQ(DimensionSet::parse("K"), DimensionSet(0, 0, 0, 1));
    EXPECT_EQ(DimensionSet::parse("mol"), DimensionSet(0, 0, 0, 0, 1));
    EXPECT_EQ(DimensionSet::parse("A"), DimensionSet(0, 0, 0, 0, 0, 1));
    EXPECT_EQ(DimensionSet::parse("cd"), DimensionSet(0, 0, 0, 0, 0, 0, 1));
    EXPECT_EQ(DimensionSet::parse("W/m/K"), DimensionSet(1, 1, -3, -1));
    EXPECT_EQ(DimensionSet::parse("-"), dimensions::none);
    EXPECT_EQ(DimensionSet::parse("m^0.5"), DimensionSet(0, 0.5, 0));
    EXPECT_EQ(DimensionSet::parse("s^-1"), DimensionSet(0, 0, -1));
}

TEST(DimensionSet, parseErrors)
{
    EXPECT_NE(parseError("0 2 -1").find("5 or 7 exponents, found 3"), std::string::npos) << parseError("0 2 -1");
    EXPECT_NE(parseError("0 2 -1 0 0 0").find("found 6"), std::string::npos);
    EXPECT_NE(parseError("0 2 -1 0 0 0 0 0").find("found 8"), std::string::npos);
    EXPECT_NE(parseError("0 2 x 0 0").find("'x' is not a number"), std::string::npos) << parseError("0 2 x 0 0");
    EXPECT_NE(parseError("furlong/s").find("unknown unit 'furlong'"), std::string::npos)
        << parseError("furlong/s");
    EXPECT_NE(parseError("m^").find("bad power"), std::string::npos) << parseError("m^");
    EXPECT_NE(parseError("m^x").find("bad power"), std::string::npos);
    EXPECT_NE(parseError("M").find("unknown unit 'M'"), std::string::npos);  // units are case-sensitive
    EXPECT_EQ(parseError("m^2/s"), "");
}

// ---------------------------------------------------------------------------
// dimensioned entries

TEST(DictionaryDimensioned, allThreeForms)
{
    const auto d = Dictionary::parse(R"(
nu7         [0 2 -1 0 0 0 0] 1e-6;
nu5         [0 2 -1 0 0] 2e-6;
nuNamed     nu [0 2 -1 0 0 0 0] 3e-6;
nuUnits     [m^2/s] 4e-6;
nuNamedUnit nu [m^2/s] 5e-6;
nuPlain     6e-6;
rho         [kg/m^3] 1000;
rhoSpaced   [kg m^-3] 998;
p           [Pa] 1e5;
mu          [kg/m/s] 1e-3;
sigma       [N/m] 0.0728;
g           [m s^-2] (0 -9.81 0);
gNamed      g [0 1 -2 0 0 0 0] (0 0 -9.81);
gPlain      (1 2 3);
count       [-] 3;
empty       [] 7;
)",
                                     "dimensions/forms.dict");
    using namespace dimensions;
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("nu7", kinematicViscosity), 1e-6);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("nu5", kinematicViscosity), 2e-6);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("nuNamed", kinematicViscosity), 3e-6);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("nuUnits", kinematicViscosity), 4e-6);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("nuNamedUnit", kinematicViscosity), 5e-6);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("nuPlain", kinematicViscosity), 6e-6);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("rho", density), 1000);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("rhoSpaced", density), 998);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("p", pressure), 1e5);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("mu", dynamicViscosity), 1e-3);
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("sigma", surfaceTension), 0.0728);
    EXPECT_EQ(d.getDimensioned<Vector>("g", acceleration), Vector(0, -9.81, 0));
    EXPECT_EQ(d.getDimensioned<Vector>("gNamed", acceleration), Vector(0, 0, -9.81));
    EXPECT_EQ(d.getDimensioned<Vector>("gPlain", acceleration), Vector(1, 2, 3));
    EXPECT_EQ(d.getDimensioned<int>("count", none), 3);
    EXPECT_EQ(d.getDimensioned<int>("empty", none), 7);
    EXPECT_DOUBLE_EQ(d.getDimensionedOrDefault<double>("missing", density, 1.25), 1.25);
    EXPECT_DOUBLE_EQ(d.getDimensionedOrDefault<double>("rho", density, 1.25), 1000);
    // get<DimensionSet> reads only the dimensions: the value is extra input.
    EXPECT_THROW(d.get<DimensionSet>("empty"), FatalIOError);
}

TEST(DictionaryDimensioned, getDimensionSet)
{
    const auto d = Dictionary::parse("dims [0 1 -1 0 0 0 0];\nunits [kg/m^3];\n", "dimensions/set.dict");
    EXPECT_EQ(d.get<DimensionSet>("dims"), dimensions::velocity);
    EXPECT_EQ(d.get<DimensionSet>("units"), dimensions::density);
}

TEST(DictionaryDimensioned, mismatchNamesBothDimensions)
{
    const auto d = Dictionary::parse(R"(
nu  [0 2 -2 0 0 0 0] 1e-6;
g   [m/s] (0 -9.81 0);
)",
                                     "dimensions/mismatch.dict");
    try
    {
        d.getDimensioned<double>("nu", dimensions::kinematicViscosity);
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), "dimensions/mismatch.dict");
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.keyword(), "nu");
        EXPECT_NE(e.message().find("[0 2 -2 0 0 0 0]"), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("[0 2 -1 0 0 0 0]"), std::string::npos) << e.message();
    }
    EXPECT_THROW(d.getDimensioned<Vector>("g", dimensions::acceleration), FatalIOError);
    EXPECT_EQ(d.getDimensioned<Vector>("g", dimensions::velocity), Vector(0, -9.81, 0));
}
