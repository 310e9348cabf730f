// makeFunctionObjects and the sets function object's writeControl.
#include "FunctionObject.H"
#include "SetsFunctionObject.H"
#include "samplingTestCase.H"

using namespace sph;
using namespace sphTest;

namespace
{

const std::string setsEntry =
    "        fields (p);\n"
    "        sets ( l { type uniform; axis x; start (0.2 0.5 0); end (0.8 0.5 0); nPoints 4; } );\n";

Dictionary control(const std::string& functions)
{
    return Dictionary::parse("application sphFoam;\nendTime 1;\n" + functions, "system/controlDict");
}

ParticleFields block()
{
    ParticleFields f;
    addLattice(f, 10, 10, 0.1, Vector(), fluid, [](const Vector& x, Vector&, double&, double& p, int&) { p = x.x; });
    return f;
}

std::set<std::string> writtenTimes(const fs::path& dir)
{
    std::set<std::string> t;
    if (fs::exists(dir))
    {
        for (const auto& e : fs::directory_iterator(dir))
        {
            t.insert(e.path().filename().string());
        }
    }
    return t;
}

} // namespace

TEST(FunctionObjects, NoFunctionsNoObjects)
{
    EXPECT_TRUE(makeFunctionObjects(control("")).empty());
    EXPECT_TRUE(makeFunctionObjects(control("functions {}\n")).empty());
    EXPECT_EQ(functionObjectTypes(), (std::vector<std::string>{"sets", "steadyState"}));
}

TEST(FunctionObjects, SetsFunctionObject)
{
    const Dictionary c = control("functions\n{\n    profile\n    {\n        type sets;\n        libs (sampling);\n"
                                 "        writeControl writeTime;\n"
                                 + setsEntry + "    }\n    off { type sets; enabled false;\n" + setsEntry + "    }\n}\n");
    const auto fos = makeFunctionObjects(c);
    ASSERT_EQ(fos.size(), 1u);  // "off" is disabled
    EXPECT_EQ(fos[0]->name(), "profile");
    const auto* sets = dynamic_cast<const SetsFunctionObject*>(fos[0].get());
    ASSERT_NE(sets, nullptr);
    EXPECT_EQ(sets->writeControl(), SetsFunctionObject::WriteControl::writeTime);
    // Every keyword of the function entries is read (libs, enabled too), so
    // the solver's unused-keyword report stays quiet about them.
    c.markUsed("application");
    c.markUsed("endTime");
    const auto unused = c.unusedKeys();
    EXPECT_TRUE(unused.empty()) << unused.front();
}

TEST(FunctionObjects, UnknownTypeAtTheTypeKeyword)
{
    const Dictionary c = control("functions\n{\n    probes1\n    {\n        type probes;\n" + setsEntry + "    }\n}\n");
    const std::string msg = expectIOError([&] { makeFunctionObjects(c); }, "type", 7);
    EXPECT_NE(msg.find("probes"), std::string::npos) << msg;
    EXPECT_NE(msg.find("    sets\n"), std::string::npos) << msg;
    expectIOError([&] { makeFunctionObjects(control("functions\n{\n    a { fields (p); }\n}\n")); }, "type", 5);
}

TEST(FunctionObjects, EveryFunctionMustBeADictionary)
{
    expectIOError([&] { makeFunctionObjects(control("functions\n{\n    a 1;\n}\n")); }, "a", 5);
    expectIOError([&] { makeFunctionObjects(control("functions (a b);\n")); }, "functions", 3);
}

TEST(FunctionObjects, BadWriteControl)
{
    const std::string msg = expectIOError(
        [&] { makeFunctionObjects(control("functions { a { type sets; writeControl adjustableRunTime;\n" + setsEntry + "} }\n")); },
        "writeControl", 3);
    EXPECT_NE(msg.find("timeStep"), std::string::npos) << msg;
    expectIOError([&] { makeFunctionObjects(control("functions { a { type sets; writeInterval 0;\n" + setsEntry + "} }\n")); },
                  "writeInterval", 3);
}

TEST(FunctionObjects, WriteTimeWritesOnlyAtWriteTimes)
{
    TempDir dir;
    const ParticleFields f = block();
    auto fos = makeFunctionObjects(control("functions { profile { type sets; writeControl writeTime;\n" + setsEntry + "} }\n"));
    for (long i = 0; i < 6; ++i)
    {
        fos[0]->execute(makeState(f, PeriodicBox(), i, i % 2 == 0, dir.str(), std::to_string(i)));
    }
    EXPECT_EQ(writtenTimes(dir.path() / "postProcessing/profile"), (std::set<std::string>{"0", "2", "4"}));
    EXPECT_TRUE(fs::exists(dir.path() / "postProcessing/profile/2/l_p.xy"));
}

TEST(FunctionObjects, TimeStepEveryNSteps)
{
    TempDir dir;
    const ParticleFields f = block();
    auto fos = makeFunctionObjects(control("functions { profile { type sets; writeControl timeStep; writeInterval 3;\n" + setsEntry + "} }\n"));
    for (long i = 0; i < 8; ++i)
    {
        fos[0]->execute(makeState(f, PeriodicBox(), i, false, dir.str(), std::to_string(i)));
        fos[0]->execute(makeState(f, PeriodicBox(), i, false, dir.str(), std::to_string(i)));  // same step again
    }
    EXPECT_EQ(writtenTimes(dir.path() / "postProcessing/profile"), (std::set<std::string>{"0", "3", "6"}));
}

TEST(FunctionObjects, WriteIntervalCountsWriteTimes)
{
    TempDir dir;
    const ParticleFields f = block();
    auto fos = makeFunctionObjects(control("functions { profile { type sets; writeControl writeTime; writeInterval 2;\n" + setsEntry + "} }\n"));
    for (long i = 0; i < 8; ++i)
    {
        fos[0]->execute(makeState(f, PeriodicBox(), i, true, dir.str(), std::to_string(i)));
    }
    EXPECT_EQ(writtenTimes(dir.path() / "postProcessing/profile"), (std::set<std::string>{"0", "2", "4", "6"}));
}

// runTime samples the first step and then the first step past each
// multiple of the interval, whatever the step: here 0.3 s steps, 0.5 s
// interval; an interval of simulated time needs a positive writeInterval.
TEST(FunctionObjects, RunTimeEveryIntervalOfSimulatedTime)
{
    TempDir dir;
    const ParticleFields f = block();
    auto fos = makeFunctionObjects(control("functions { profile { type sets; writeControl runTime; writeInterval 0.5;\n" + setsEntry + "} }\n"));
    for (long i = 0; i < 8; ++i)
    {
        RunState s = makeState(f, PeriodicBox(), i, false, dir.str(), std::to_string(i));
        s.time = 0.3 * i;  // 0 0.3 0.6 0.9 1.2 1.5 1.8 2.1
        fos[0]->execute(s);
    }
    EXPECT_EQ(writtenTimes(dir.path() / "postProcessing/profile"), (std::set<std::string>{"0", "2", "4", "5", "7"}));
    expectIOError([&] { makeFunctionObjects(control("functions { a { type sets; writeControl runTime;\n" + setsEntry + "} }\n")); },
                  "writeInterval");
    expectIOError([&] { makeFunctionObjects(control("functions { a { type sets; writeControl runTime; writeInterval -1;\n" + setsEntry + "} }\n")); },
                  "writeInterval", 3);
}

// A misspelt field stops the run at its first step, not at the first write
// (which may be hours later).
TEST(FunctionObjects, UnknownFieldFoundAtTheFirstExecute)
{
    TempDir dir;
    const ParticleFields f = block();
    auto fos = makeFunctionObjects(control("functions\n{\n    profile\n    {\n        type sets;\n"
                                           "        writeControl writeTime;\n        fields (p T);\n"
                                           "        sets ( l { type uniform; axis x; start (0 0 0); end (1 0 0); nPoints 2; } );\n"
                                           "    }\n}\n"));
    expectIOError([&] { fos[0]->execute(makeState(f, PeriodicBox(), 0, false, dir.str())); }, "fields", 9);
    EXPECT_FALSE(fs::exists(dir.path() / "postProcessing"));
}
