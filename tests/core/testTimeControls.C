// TimeControls::read (system/controlDict) and WriteSchedule: values,
// defaults, every check with its keyword and line, and when writes happen
// for timeStep, runTime and adjustableRunTime.
#include "Dictionary.H"
#include "TimeControls.H"
#include "error.H"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace sph;

namespace
{

const std::string fileName = "system/controlDict";

// A valid controlDict, one entry a line; line numbers start at 1.
const std::vector<std::pair<std::string, std::string>> baseEntries{
    {"startFrom", "startTime"},     // line 1
    {"startTime", "0"},             // line 2
    {"stopAt", "endTime"},          // line 3
    {"endTime", "1"},               // line 4
    {"deltaT", "0.001"},            // line 5
    {"writeControl", "timeStep"},   // line 6
    {"writeInterval", "100"},       // line 7
};

// The base dictionary with key set to value (appended when not there; the
// entry is left out when value is empty).
std::string controlDict(const std::vector<std::pair<std::string, std::string>>& changes = {})
{
    std::vector<std::pair<std::string, std::string>> entries = baseEntries;
    for (const auto& [key, value] : changes)
    {
        bool replaced = false;
        for (auto it = entries.begin(); it != entries.end(); ++it)
        {
            if (it->first == key)
            {
                if (value.empty())
                {
                    entries.erase(it);
                }
                else
                {
                    it->second = value;
                }
                replaced = true;
                break;
            }
        }
        if (!replaced && !value.empty())
        {
            entries.emplace_back(key, value);
        }
    }
    std::string text;
    for (const auto& [key, value] : entries)
    {
        text += key + "    " + value + ";\n";
    }
    return text;
}

struct ReadError
{
    bool thrown = false;
    std::string message;
    std::string file;
    int line = -1;
    std::string keyword;
};

ReadError readError(const std::string& text)
{
    ReadError r;
    const Dictionary d = Dictionary::parse(text, fileName);
    try
    {
        TimeControls::read(d);
    }
    catch (const FatalIOError& e)
    {
        r.thrown = true;
        r.message = e.message();
        r.file = e.file();
        r.line = e.line();
        r.keyword = e.keyword();
    }
    return r;
}

void expectError(const std::string& text, const std::string& keyword, int line,
                 const std::vector<std::string>& inMessage)
{
    const ReadError r = readError(text);
    ASSERT_TRUE(r.thrown) << "no FatalIOError for\n" << text;
    EXPECT_EQ(r.keyword, keyword) << r.message;
    EXPECT_EQ(r.line, line) << r.message;
    EXPECT_EQ(r.file, fileName);
    for (const auto& s : inMessage)
    {
        EXPECT_NE(r.message.find(s), std::string::npos) << "'" << s << "' not in: " << r.message;
    }
}

} // namespace

// ---------------------------------------------------------------------------
// TimeControls::read

TEST(TimeControls, FullControlDictReadsEveryValue)
{
    const std::string text = "FoamFile\n"
                             "{\n"
                             "    version 2.0;\n"
                             "    format  ascii;\n"
                             "    class   dictionary;\n"
                             "    object  controlDict;\n"
                             "}\n"
                             "application       damBreakFoam;\n"
                             "startFrom         startTime;\n"
                             "startTime         0.5;\n"
                             "stopAt            nextWrite;\n"
                             "endTime           2.5;\n"
                             "deltaT            1e-4;\n"
                             "writeControl      adjustableRunTime;\n"
                             "writeInterval     0.05;\n"
                             "writeFormat       binary;\n"
                             "writePrecision    8;\n"
                             "timePrecision     10;\n"
                             "adjustTimeStep    yes;\n"
                             "maxCo             0.3;\n"
                             "maxDeltaT         1e-3;\n"
                             "minDeltaT         1e-9;\n"
                             "runTimeModifiable false;\n"
                             "functions\n"
                             "{\n"
                             "}\n";
    const TimeControls c = TimeControls::read(Dictionary::parse(text, fileName));
    EXPECT_EQ(c.application, "damBreakFoam");
    EXPECT_EQ(c.startFrom, StartFrom::startTime);
    EXPECT_DOUBLE_EQ(c.startTime, 0.5);
    EXPECT_EQ(c.stopAt, StopAt::nextWrite);
    EXPECT_DOUBLE_EQ(c.endTime, 2.5);
    EXPECT_DOUBLE_EQ(c.deltaT, 1e-4);
    EXPECT_EQ(c.writeControl, WriteControl::adjustableRunTime);
    EXPECT_DOUBLE_EQ(c.writeInterval, 0.05);
    EXPECT_EQ(c.format.format, WriteFormat::binary);
    EXPECT_EQ(c.format.precision, 8);
    EXPECT_EQ(c.timePrecision, 10);
    EXPECT_TRUE(c.adjustTimeStep);
    EXPECT_DOUBLE_EQ(c.maxCo, 0.3);
    EXPECT_DOUBLE_EQ(c.maxDeltaT, 1e-3);
    EXPECT_DOUBLE_EQ(c.minDeltaT, 1e-9);
    EXPECT_FALSE(c.runTimeModifiable);
}

TEST(TimeControls, EveryChoiceOfEachSelectorIsRead)
{
    const std::vector<std::pair<std::string, StartFrom>> starts{
        {"firstTime", StartFrom::firstTime}, {"startTime", StartFrom::startTime},
        {"latestTime", StartFrom::latestTime}};
    for (const auto& [name, value] : starts)
    {
        EXPECT_EQ(TimeControls::read(Dictionary::parse(controlDict({{"startFrom", name}}), fileName)).startFrom,
                  value)
            << name;
    }
    const std::vector<std::pair<std::string, StopAt>> stops{{"endTime", StopAt::endTime},
                                                            {"writeNow", StopAt::writeNow},
                                                            {"noWriteNow", StopAt::noWriteNow},
                                                            {"nextWrite", StopAt::nextWrite}};
    for (const auto& [name, value] : stops)
    {
        EXPECT_EQ(TimeControls::read(Dictionary::parse(controlDict({{"stopAt", name}}), fileName)).stopAt, value)
            << name;
    }
    const TimeControls rt = TimeControls::read(
        Dictionary::parse(controlDict({{"writeControl", "runTime"}, {"writeInterval", "0.25"}}), fileName));
    EXPECT_EQ(rt.writeControl, WriteControl::runTime);
    EXPECT_DOUBLE_EQ(rt.writeInterval, 0.25);
    const TimeControls ts = TimeControls::read(Dictionary::parse(controlDict(), fileName));
    EXPECT_EQ(ts.writeControl, WriteControl::timeStep);
    EXPECT_DOUBLE_EQ(ts.writeInterval, 100);
    EXPECT_EQ(ts.format.format, WriteFormat::ascii);
}

TEST(TimeControls, DefaultsWhenOptionalKeywordsAreAbsent)
{
    const std::string text = "endTime 1;\n"
                             "deltaT 0.01;\n"
                             "writeInterval 10;\n";
    const TimeControls c = TimeControls::read(Dictionary::parse(text, fileName));
    EXPECT_EQ(c.application, "sphFoam");
    EXPECT_EQ(c.startFrom, StartFrom::latestTime);
    EXPECT_EQ(c.startTime, 0);
    EXPECT_EQ(c.stopAt, StopAt::endTime);
    EXPECT_DOUBLE_EQ(c.endTime, 1);
    EXPECT_DOUBLE_EQ(c.deltaT, 0.01);
    EXPECT_EQ(c.writeControl, WriteControl::timeStep);
    EXPECT_EQ(c.writeInterval, 10);
    EXPECT_EQ(c.format.format, WriteFormat::ascii);
    EXPECT_EQ(c.format.precision, 0);
    EXPECT_EQ(c.timePrecision, 6);
    EXPECT_FALSE(c.adjustTimeStep);
    EXPECT_DOUBLE_EQ(c.maxCo, 0.2);
    EXPECT_EQ(c.maxDeltaT, 1e300);
    EXPECT_EQ(c.minDeltaT, 0);
    EXPECT_TRUE(c.runTimeModifiable);
}

TEST(TimeControls, EndTimeEqualToStartTimeIsAccepted)
{
    const TimeControls c = TimeControls::read(
        Dictionary::parse(controlDict({{"startTime", "1"}, {"endTime", "1"}}), fileName));
    EXPECT_DOUBLE_EQ(c.startTime, 1);
    EXPECT_DOUBLE_EQ(c.endTime, 1);
}

TEST(TimeControls, UnknownWriteControlListsTheValidOnes)
{
    expectError(controlDict({{"writeControl", "adjustable"}}), "writeControl", 6,
                {"adjustable", "timeStep", "runTime", "adjustableRunTime"});
}

TEST(TimeControls, UnknownStartFromListsTheValidOnes)
{
    expectError(controlDict({{"startFrom", "lastTime"}}), "startFrom", 1,
                {"lastTime", "firstTime", "startTime", "latestTime"});
}

TEST(TimeControls, UnknownStopAtListsTheValidOnes)
{
    expectError(controlDict({{"stopAt", "never"}}), "stopAt", 3,
                {"never", "endTime", "writeNow", "noWriteNow", "nextWrite"});
}

TEST(TimeControls, NegativeDeltaTIsAnError)
{
    expectError(controlDict({{"deltaT", "-0.001"}}), "deltaT", 5, {"positive", "-0.001"});
}

TEST(TimeControls, ZeroDeltaTIsAnError)
{
    expectError(controlDict({{"deltaT", "0"}}), "deltaT", 5, {"positive"});
}

TEST(TimeControls, EndTimeBeforeStartTimeIsAnError)
{
    expectError(controlDict({{"startTime", "2"}, {"endTime", "1.5"}}), "endTime", 4,
                {"endTime 1.5", "before startTime 2"});
}

TEST(TimeControls, NegativeEndTimeIsAnError)
{
    expectError(controlDict({{"endTime", "-1"}}), "endTime", 4, {"zero or positive"});
}

TEST(TimeControls, ZeroWriteIntervalIsAnError)
{
    expectError(controlDict({{"writeInterval", "0"}}), "writeInterval", 7, {"positive whole number"});
    expectError(controlDict({{"writeControl", "runTime"}, {"writeInterval", "0"}}), "writeInterval", 7,
                {"positive"});
    expectError(controlDict({{"writeControl", "adjustableRunTime"}, {"writeInterval", "-0.1"}}),
                "writeInterval", 7, {"positive"});
}

TEST(TimeControls, NonIntegerWriteIntervalWithTimeStepIsAnError)
{
    expectError(controlDict({{"writeInterval", "2.5"}}), "writeInterval", 7, {"integer"});
}

TEST(TimeControls, UnknownWriteFormatIsAnError)
{
    expectError(controlDict({{"writeFormat", "hex"}}), "writeFormat", 8, {"hex", "ascii", "binary"});
}

TEST(TimeControls, WritePrecisionOutOfRangeIsAnError)
{
    expectError(controlDict({{"writePrecision", "30"}}), "writePrecision", 8, {"between 0", "17", "30"});
    expectError(controlDict({{"writePrecision", "-1"}}), "writePrecision", 8, {"between 0"});
}

TEST(TimeControls, TimePrecisionOutOfRangeIsAnError)
{
    expectError(controlDict({{"timePrecision", "0"}}), "timePrecision", 8, {"between 1 and 17"});
    expectError(controlDict({{"timePrecision", "18"}}), "timePrecision", 8, {"between 1 and 17"});
}

TEST(TimeControls, MissingEndTimeIsAnError)
{
    const ReadError r = readError(controlDict({{"endTime", ""}}));
    ASSERT_TRUE(r.thrown);
    EXPECT_EQ(r.keyword, "endTime");
    EXPECT_EQ(r.line, 1);  // the first line of the dictionary that lacks it
    EXPECT_EQ(r.file, fileName);
    EXPECT_NE(r.message.find("'endTime' is undefined"), std::string::npos) << r.message;
}

TEST(TimeControls, MissingDeltaTIsAnError)
{
    const ReadError r = readError(controlDict({{"deltaT", ""}}));
    ASSERT_TRUE(r.thrown);
    EXPECT_EQ(r.keyword, "deltaT");
    EXPECT_EQ(r.line, 1);  // the first line of the dictionary that lacks it
    EXPECT_EQ(r.file, fileName);
    EXPECT_NE(r.message.find("'deltaT' is undefined"), std::string::npos) << r.message;
}

TEST(TimeControls, PrintShowsTheResolvedSettings)
{
    const TimeControls c = TimeControls::read(Dictionary::parse(
        controlDict({{"writeControl", "runTime"}, {"writeInterval", "0.25"}, {"writeFormat", "binary"}}),
        fileName));
    std::ostringstream os;
    c.print(os);
    const std::string s = os.str();
    EXPECT_NE(s.find("startFrom      startTime"), std::string::npos) << s;
    EXPECT_NE(s.find("writeControl   runTime"), std::string::npos) << s;
    EXPECT_NE(s.find("writeInterval  0.25"), std::string::npos) << s;
    EXPECT_NE(s.find("writeFormat    binary"), std::string::npos) << s;
    EXPECT_NE(s.find("writePrecision 0 (shortest exact)"), std::string::npos) << s;
}

// ---------------------------------------------------------------------------
// WriteSchedule

TEST(WriteSchedule, TimeStepWritesEveryNStepsFromTheStartIndex)
{
    WriteSchedule s(WriteControl::timeStep, 5, 0.2, 12);
    std::vector<long> written;
    double t = 0.2;
    for (long index = 13; index <= 40; ++index)
    {
        t += 0.01;
        EXPECT_DOUBLE_EQ(s.adjustDeltaT(t, 0.01), 0.01);
        if (s.isWriteTime(index, t))
        {
            written.push_back(index);
        }
    }
    EXPECT_EQ(written, (std::vector<long>{17, 22, 27, 32, 37}));
}

TEST(WriteSchedule, RunTimeWritesOncePerCrossedIntervalWithAStepThatDoesNotDivideIt)
{
    WriteSchedule s(WriteControl::runTime, 0.1, 0, 0);
    std::vector<long> indices;
    std::vector<double> times;
    double t = 0;
    for (long index = 1; index <= 35; ++index)
    {
        EXPECT_EQ(s.adjustDeltaT(t, 0.03), 0.03);  // runTime never changes the step
        t += 0.03;
        if (s.isWriteTime(index, t))
        {
            indices.push_back(index);
            times.push_back(t);
        }
    }
    // The first step at or past each multiple of 0.1.
    const std::vector<long> expectedIndices{4, 7, 10, 14, 17, 20, 24, 27, 30, 34};
    const std::vector<double> expectedTimes{0.12, 0.21, 0.30, 0.42, 0.51, 0.60, 0.72, 0.81, 0.90, 1.02};
    EXPECT_EQ(indices, expectedIndices);
    ASSERT_EQ(times.size(), expectedTimes.size());
    for (std::size_t i = 0; i < times.size(); ++i)
    {
        EXPECT_NEAR(times[i], expectedTimes[i], 1e-12) << i;
    }
}

TEST(WriteSchedule, RunTimeCountsIntervalsFromTheStartTime)
{
    // Restart at t = 0.05, step index 50: writes at 0.15, 0.25, ... crossed.
    WriteSchedule s(WriteControl::runTime, 0.1, 0.05, 50);
    std::vector<long> indices;
    std::vector<double> times;
    double t = 0.05;
    for (long index = 51; index <= 70; ++index)
    {
        t += 0.03;
        if (s.isWriteTime(index, t))
        {
            indices.push_back(index);
            times.push_back(t);
        }
    }
    EXPECT_EQ(indices, (std::vector<long>{54, 57, 60, 64, 67, 70}));
    const std::vector<double> expectedTimes{0.17, 0.26, 0.35, 0.47, 0.56, 0.65};
    ASSERT_EQ(times.size(), expectedTimes.size());
    for (std::size_t i = 0; i < times.size(); ++i)
    {
        EXPECT_NEAR(times[i], expectedTimes[i], 1e-12) << i;
    }
}

TEST(WriteSchedule, AdjustableRunTimeLandsOnEveryWriteTime)
{
    const double dt = 0.03, interval = 0.25, endTime = 1;
    WriteSchedule s(WriteControl::adjustableRunTime, interval, 0, 0);
    std::vector<double> writes;
    double t = 0;
    long index = 0;
    while (t < endTime - 1e-12 && index < 1000)
    {
        const double step = s.adjustDeltaT(t, dt);
        EXPECT_GT(step, 0) << "at t = " << t;
        EXPECT_LE(step, dt) << "at t = " << t;
        t += step;
        ++index;
        const bool write = s.isWriteTime(index, t);
        const double nearest = interval * std::round(t / interval);
        const bool onWriteTime = std::abs(t - nearest) < 1e-12 && nearest > 0;
        EXPECT_EQ(write, onWriteTime) << "step " << index << " t = " << t;
        if (write)
        {
            writes.push_back(t);
        }
    }
    ASSERT_EQ(writes.size(), 4u);
    for (int k = 0; k < 4; ++k)
    {
        EXPECT_NEAR(writes[k], interval * (k + 1), 1e-12) << k;
    }
    EXPECT_NEAR(t, endTime, 1e-12);
    // 0.25 / 0.03 = 8.3: nine equal steps in each interval, none a sliver.
    EXPECT_EQ(index, 36);
}

TEST(WriteSchedule, AdjustableRunTimeKeepsAStepThatAlreadyDividesTheInterval)
{
    WriteSchedule s(WriteControl::adjustableRunTime, 0.1, 0, 0);
    // 0.1 / 0.025 = 4 steps exactly (up to round-off): the step is not cut to 0.02.
    EXPECT_NEAR(s.adjustDeltaT(0, 0.025), 0.025, 1e-15);
    // Close to the write time the step is cut to land on it.
    EXPECT_NEAR(s.adjustDeltaT(0.09, 0.025), 0.01, 1e-15);
    EXPECT_NEAR(s.adjustDeltaT(0.07, 0.025), 0.015, 1e-15);
}

TEST(WriteSchedule, RunTimeWritesOnceForAStepLongerThanTheInterval)
{
    // Steps of 0.25 with writes every 0.1: one write a step, never two.
    WriteSchedule s(WriteControl::runTime, 0.1, 0, 0);
    std::vector<long> indices;
    double t = 0;
    for (long index = 1; index <= 4; ++index)
    {
        t += 0.25;
        if (s.isWriteTime(index, t))
        {
            indices.push_back(index);
        }
        EXPECT_FALSE(s.isWriteTime(index, t)) << "asked twice for the same step";
    }
    EXPECT_EQ(indices, (std::vector<long>{1, 2, 3, 4}));
}

TEST(WriteSchedule, AdjustableRunTimeWithAStepLongerThanTheInterval)
{
    WriteSchedule s(WriteControl::adjustableRunTime, 0.1, 0, 0);
    double t = 0;
    std::vector<double> writes;
    for (long index = 1; index <= 5; ++index)
    {
        const double step = s.adjustDeltaT(t, 0.25);
        EXPECT_NEAR(step, 0.1, 1e-15);
        t += step;
        if (s.isWriteTime(index, t))
        {
            writes.push_back(t);
        }
    }
    ASSERT_EQ(writes.size(), 5u);
    for (int k = 0; k < 5; ++k)
    {
        EXPECT_NEAR(writes[k], 0.1 * (k + 1), 1e-12);
    }
}

TEST(WriteSchedule, AdjustableRunTimeFromAStartTimeOffTheGrid)
{
    // Restart at 0.05 with writeInterval 0.1: lands on 0.15, 0.25, 0.35.
    WriteSchedule s(WriteControl::adjustableRunTime, 0.1, 0.05, 20);
    double t = 0.05;
    std::vector<double> writes;
    for (long index = 21; t < 0.35 - 1e-12; ++index)
    {
        const double step = s.adjustDeltaT(t, 0.03);
        EXPECT_LE(step, 0.03);
        t += step;
        if (s.isWriteTime(index, t))
        {
            writes.push_back(t);
        }
    }
    ASSERT_EQ(writes.size(), 3u);
    EXPECT_NEAR(writes[0], 0.15, 1e-12);
    EXPECT_NEAR(writes[1], 0.25, 1e-12);
    EXPECT_NEAR(writes[2], 0.35, 1e-12);
}

TEST(WriteSchedule, RoundOffStillLandsOnTheWriteTime)
{
    // 0.1 added ten times is 0.9999999999999999, not 1: still a write at 1.
    WriteSchedule s(WriteControl::runTime, 0.5, 0, 0);
    std::vector<long> indices;
    double t = 0;
    for (long index = 1; index <= 10; ++index)
    {
        t += 0.1;
        if (s.isWriteTime(index, t))
        {
            indices.push_back(index);
        }
    }
    EXPECT_LT(t, 1.0);  // the round-off this test is about
    EXPECT_EQ(indices, (std::vector<long>{5, 10}));
}
