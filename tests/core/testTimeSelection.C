// Time directory names (timeName, formatScalar), listing the time
// directories of a case and selecting among them (-time ranges).
#include "numberFormat.H"
#include "timeSelection.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>
#include <unistd.h>

using namespace sph;
namespace fs = std::filesystem;

namespace
{

std::vector<std::string> names(const std::vector<TimeDir>& times)
{
    std::vector<std::string> n;
    for (const auto& t : times)
    {
        n.push_back(t.name);
    }
    return n;
}

// Significant digits of a number's text ("1.2300e+05" -> 3, "120" -> 2).
int significantDigits(const std::string& text)
{
    std::string digits;
    for (char c : text.substr(0, text.find_first_of("eE")))
    {
        if (c >= '0' && c <= '9')
        {
            digits += c;
        }
    }
    const auto first = digits.find_first_not_of('0');
    if (first == std::string::npos)
    {
        return 1;
    }
    const auto last = digits.find_last_not_of('0');
    return static_cast<int>(last - first + 1);
}

// The fewest significant digits with which %g text reads back exactly.
int fewestExactDigits(double v)
{
    for (int p = 1; p <= 17; ++p)
    {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*g", p, v);
        if (std::strtod(buf, nullptr) == v)
        {
            return p;
        }
    }
    return 17;
}

bool sameBits(double a, double b)
{
    std::uint64_t x, y;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x == y;
}

// A fresh directory under the system temporary directory, removed at the end.
class TimeSelectionCase : public ::testing::Test
{
protected:
    void SetUp() override
    {
        static int counter = 0;
        dir_ = fs::temp_directory_path()
            / ("sphTestTimeSelection-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        for (const char* d : {"0", "0.05", "0.1", "1", "1e-05", "12", ".0.5.tmp123", "VTK"})
        {
            fs::create_directory(dir_ / d);
        }
        std::ofstream(dir_ / "3") << "a file, not a time directory\n";
    }

    void TearDown() override
    {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    fs::path dir_;
};

} // namespace

// ---------------------------------------------------------------------------
// timeName and formatScalar

TEST(TimeName, OpenFoamStyleNames)
{
    EXPECT_EQ(timeName(0, 6), "0");
    EXPECT_EQ(timeName(0.05, 6), "0.05");
    EXPECT_EQ(timeName(1e-05, 6), "1e-05");
    EXPECT_EQ(timeName(12.5, 6), "12.5");
    EXPECT_EQ(timeName(1, 6), "1");
    EXPECT_EQ(timeName(100, 6), "100");
    EXPECT_EQ(timeName(0.1 + 0.2, 6), "0.3");
    EXPECT_EQ(timeName(1.23456789, 6), "1.23457");
    EXPECT_EQ(timeName(1.23456789, 3), "1.23");
    EXPECT_EQ(timeName(1.23456789, 10), "1.23456789");
}

TEST(TimeName, ZeroHasNoSignAndNoRoundOff)
{
    EXPECT_EQ(timeName(-0.0, 6), "0");
    EXPECT_EQ(timeName(1e-17, 6), "0");
    EXPECT_EQ(timeName(-1e-17, 6), "0");
    // 0.1 + 0.2 - 0.3 is 5.55e-17: round-off of a sum that should be zero.
    EXPECT_EQ(timeName(0.1 + 0.2 - 0.3, 6), "0");
}

TEST(TimeName, DistinctNameRaisesThePrecisionOnlyWhenNeeded)
{
    int precision = 1;
    // 0.00011 and 0.0001 read the same with one digit: two are needed.
    EXPECT_EQ(distinctTimeName(0.00011, 0.0001, "0.0001", precision), "0.00011");
    EXPECT_EQ(precision, 2);
    // Names that differ already keep the precision.
    EXPECT_EQ(distinctTimeName(0.0002, 0.00011, "0.00011", precision), "0.0002");
    EXPECT_EQ(precision, 2);
    // The same time keeps its name (a second write of one state).
    EXPECT_EQ(distinctTimeName(0.0002, 0.0002, "0.0002", precision), "0.0002");
    EXPECT_EQ(precision, 2);
    // Times one ulp apart: the precision stops at 17, the most a double has.
    int p6 = 6;
    const double a = 0.3;
    const double b = std::nextafter(a, 1.0);
    const std::string name = distinctTimeName(b, a, timeName(a, 6), p6);
    EXPECT_EQ(p6, 17);
    EXPECT_EQ(name, "0.30000000000000004");
}

TEST(TimeName, AccumulatedStepsGiveTheIntendedName)
{
    double t = 0;
    for (int i = 0; i < 10; ++i)
    {
        t += 0.1;
    }
    EXPECT_NE(t, 1.0);
    EXPECT_EQ(timeName(t, 6), "1");
}

TEST(NumberFormat, ShortestTextOfSimpleValues)
{
    EXPECT_EQ(formatScalar(0.1), "0.1");
    EXPECT_EQ(formatScalar(0), "0");
    EXPECT_EQ(formatScalar(1), "1");
    EXPECT_EQ(formatScalar(-2.5), "-2.5");
    EXPECT_EQ(formatScalar(0.1 + 0.2), "0.30000000000000004");
    EXPECT_EQ(formatScalar(1.23456789, 3), "1.23");
    std::string s = "x=";
    appendScalar(s, 0.25);
    appendInteger(s, -42);
    EXPECT_EQ(s, "x=0.25-42");
}

TEST(NumberFormat, ShortestTextRoundTripsExactly)
{
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> uniform(-1e3, 1e3);
    int tested = 0;
    for (int i = 0; tested < 1000; ++i)
    {
        // Half random bit patterns (every exponent, subnormals), half plain values.
        double v;
        if (i % 2 == 0)
        {
            const std::uint64_t bits = rng();
            std::memcpy(&v, &bits, sizeof v);
            if (!std::isfinite(v))
            {
                continue;
            }
        }
        else
        {
            v = uniform(rng);
        }
        ++tested;
        const std::string text = formatScalar(v);
        char* end = nullptr;
        const double back = std::strtod(text.c_str(), &end);
        ASSERT_EQ(*end, '\0') << text;
        ASSERT_TRUE(sameBits(back, v)) << text << " reads back as a different double";
        // Shortest: no more significant digits than exactness needs (a
        // whole number in fixed notation shows all its digits, as %f does,
        // when that is no longer than the exponent form), and never longer
        // than the %g text with those digits.
        char shortest[64];
        std::snprintf(shortest, sizeof shortest, "%.*g", fewestExactDigits(v), v);
        EXPECT_LE(text.size(), std::strlen(shortest)) << text << " vs " << shortest;
        if (text.find_first_of(".e") != std::string::npos)
        {
            EXPECT_EQ(significantDigits(text), fewestExactDigits(v)) << text;
        }
    }
}

// ---------------------------------------------------------------------------
// isTimeName, listTimes, selectTimes

TEST(TimeSelection, IsTimeName)
{
    double v = -1;
    EXPECT_TRUE(isTimeName("0", v));
    EXPECT_EQ(v, 0);
    EXPECT_TRUE(isTimeName("1e-05", v));
    EXPECT_EQ(v, 1e-05);
    EXPECT_TRUE(isTimeName("0.05", v));
    EXPECT_EQ(v, 0.05);
    EXPECT_TRUE(isTimeName("-1", v));
    EXPECT_EQ(v, -1);
    EXPECT_FALSE(isTimeName("", v));
    EXPECT_FALSE(isTimeName("VTK", v));
    EXPECT_FALSE(isTimeName(".0.5.tmp123", v));
    EXPECT_FALSE(isTimeName("1abc", v));
    EXPECT_FALSE(isTimeName("inf", v));
    EXPECT_FALSE(isTimeName("nan", v));
    EXPECT_FALSE(isTimeName(" 1", v));
    EXPECT_FALSE(isTimeName("-", v));
    // Hidden directories and hexadecimal are no time names, though strtod reads them.
    EXPECT_FALSE(isTimeName(".5", v));
    EXPECT_FALSE(isTimeName(".0", v));
    EXPECT_FALSE(isTimeName("0x10", v));
    EXPECT_FALSE(isTimeName("-0X1p3", v));
    EXPECT_FALSE(isTimeName("-inf", v));
    EXPECT_FALSE(isTimeName("1e400", v));
}

TEST(TimeSelection, SelectingZeroPicksOnlyZeroAmongSmallTimes)
{
    const std::vector<TimeDir> times{{0, "0"}, {1e-10, "1e-10"}, {1e-09, "1e-09"}, {2e-09, "2e-09"}, {1, "1"}};
    using V = std::vector<std::string>;
    EXPECT_EQ(names(selectTimes(times, "0")), (V{"0"}));
    EXPECT_EQ(names(selectTimes(times, "1e-10")), (V{"1e-10"}));
    EXPECT_EQ(names(selectTimes(times, "1e-09")), (V{"1e-09"}));
    EXPECT_EQ(names(selectTimes(times, ":1e-09")), (V{"0", "1e-10", "1e-09"}));
    EXPECT_EQ(names(selectTimes(times, "1e-10:2e-09")), (V{"1e-10", "1e-09", "2e-09"}));
}

TEST(TimeSelection, BlanksAroundValuesAreAllowed)
{
    const std::vector<TimeDir> times{{0, "0"}, {0.1, "0.1"}, {0.2, "0.2"}, {12, "12"}};
    using V = std::vector<std::string>;
    EXPECT_EQ(names(selectTimes(times, " 0.1 , 12 ")), (V{"0.1", "12"}));
    EXPECT_EQ(names(selectTimes(times, "0 : 0.1")), (V{"0", "0.1"}));
    EXPECT_EQ(names(selectTimes(times, "0.2 :")), (V{"0.2", "12"}));
    EXPECT_EQ(names(selectTimes(times, "0.1,,12")), (V{"0.1", "12"}));
}

TEST(TimeSelection, MalformedSelectionsWithoutACase)
{
    const std::vector<TimeDir> times{{0, "0"}, {1, "1"}, {2, "2"}, {12, "12"}};
    // "1 2" is not 12: blanks inside a value are an error, not removed.
    EXPECT_THROW(selectTimes(times, "1 2"), std::invalid_argument);
    EXPECT_THROW(selectTimes(times, "nan"), std::invalid_argument);
    EXPECT_THROW(selectTimes(times, "0:nan"), std::invalid_argument);
    // Something given, but no value in it: an error rather than nothing selected.
    EXPECT_THROW(selectTimes(times, ","), std::invalid_argument);
    EXPECT_THROW(selectTimes(times, " "), std::invalid_argument);
}

TEST_F(TimeSelectionCase, ListTimesSortsNumericDirectoriesByValue)
{
    const std::vector<TimeDir> times = listTimes(dir_.string());
    EXPECT_EQ(names(times), (std::vector<std::string>{"0", "1e-05", "0.05", "0.1", "1", "12"}));
    const std::vector<double> values{0, 1e-05, 0.05, 0.1, 1, 12};
    ASSERT_EQ(times.size(), values.size());
    for (std::size_t i = 0; i < times.size(); ++i)
    {
        EXPECT_EQ(times[i].value, values[i]) << times[i].name;
    }
}

TEST_F(TimeSelectionCase, ListTimesOfAMissingDirectoryIsEmpty)
{
    EXPECT_TRUE(listTimes((dir_ / "missing").string()).empty());
}

TEST_F(TimeSelectionCase, SelectTimesByValuesAndRanges)
{
    const std::vector<TimeDir> times = listTimes(dir_.string());
    using V = std::vector<std::string>;
    EXPECT_EQ(names(selectTimes(times, "0.1")), (V{"0.1"}));
    EXPECT_EQ(names(selectTimes(times, "0:0.1")), (V{"0", "1e-05", "0.05", "0.1"}));
    EXPECT_EQ(names(selectTimes(times, ":0.05")), (V{"0", "1e-05", "0.05"}));
    EXPECT_EQ(names(selectTimes(times, "1:")), (V{"1", "12"}));
    EXPECT_EQ(names(selectTimes(times, "0.05,12")), (V{"0.05", "12"}));
    EXPECT_EQ(names(selectTimes(times, "")), (V{"0", "1e-05", "0.05", "0.1", "1", "12"}));
    EXPECT_EQ(names(selectTimes(times, "0")), (V{"0"}));
    EXPECT_EQ(names(selectTimes(times, "1e-5")), (V{"1e-05"}));
    EXPECT_EQ(names(selectTimes(times, "0.1, 12, 0")), (V{"0", "0.1", "12"}));
    EXPECT_EQ(names(selectTimes(times, "0.3")), V{});
    EXPECT_EQ(names(selectTimes(times, "2:5")), V{});
    EXPECT_EQ(names(selectTimes(times, ":")), (V{"0", "1e-05", "0.05", "0.1", "1", "12"}));
}

TEST_F(TimeSelectionCase, SelectTimesWithRoundOffInTheValue)
{
    const std::vector<TimeDir> times = listTimes(dir_.string());
    // A value one ulp off the directory's (round-off in the request) still matches.
    EXPECT_EQ(names(selectTimes(times, "0.10000000000000002")), (std::vector<std::string>{"0.1"}));
}

TEST_F(TimeSelectionCase, MalformedSelectionThrows)
{
    const std::vector<TimeDir> times = listTimes(dir_.string());
    EXPECT_THROW(selectTimes(times, "a:b"), std::invalid_argument);
    EXPECT_THROW(selectTimes(times, "a"), std::invalid_argument);
    EXPECT_THROW(selectTimes(times, "0.1:x"), std::invalid_argument);
    EXPECT_THROW(selectTimes(times, "1:2:3"), std::invalid_argument);
    EXPECT_THROW(selectTimes(times, "0.1x"), std::invalid_argument);
    try
    {
        selectTimes(times, "a:b");
    }
    catch (const std::invalid_argument& e)
    {
        EXPECT_NE(std::string(e.what()).find("'a'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("a:b"), std::string::npos) << e.what();
    }
}
