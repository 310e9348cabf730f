// ArgList: -case, -help, -dry-run, time options, custom options and their
// errors; runApplication turning every error into FOAM FATAL output and
// exit status 1.
#include "argList.H"
#include "error.H"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>
#include <unistd.h>

using namespace sph;
namespace fs = std::filesystem;

namespace
{

// argv for parse(): argv[0] is the executable; the strings stay alive.
class Argv
{
public:
    Argv(std::initializer_list<std::string> args) : strings_(args)
    {
        strings_.insert(strings_.begin(), "sphTest");
        for (auto& s : strings_)
        {
            pointers_.push_back(s.data());
        }
        pointers_.push_back(nullptr);
    }

    int argc() const { return static_cast<int>(strings_.size()); }
    char** argv() { return pointers_.data(); }

private:
    std::vector<std::string> strings_;
    std::vector<char*> pointers_;
};

// Redirects a stream into a string while in scope.
class Capture
{
public:
    explicit Capture(std::ostream& os) : os_(os), old_(os.rdbuf(buffer_.rdbuf())) {}
    ~Capture() { os_.rdbuf(old_); }
    std::string str() const { return buffer_.str(); }

private:
    std::ostream& os_;
    std::ostringstream buffer_;
    std::streambuf* old_;
};

// The message of the FatalError that f throws ("" when it throws none).
template<class F>
std::string fatalMessage(F f)
{
    try
    {
        f();
    }
    catch (const FatalError& e)
    {
        return e.message();
    }
    return "";
}

bool contains(const std::string& s, const std::string& part)
{
    return s.find(part) != std::string::npos;
}

// A temporary case directory; FOAM_CASE is put back as it was afterwards
// (parse() sets it, and other tests read dictionaries that use it).
class ArgListCase : public ::testing::Test
{
protected:
    void SetUp() override
    {
        if (const char* c = std::getenv("FOAM_CASE"))
        {
            oldFoamCase_ = c;
        }
        static int counter = 0;
        dir_ = fs::temp_directory_path()
            / ("sphTestArgList-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }

    void TearDown() override
    {
        if (oldFoamCase_)
        {
            ::setenv("FOAM_CASE", oldFoamCase_->c_str(), 1);
        }
        else
        {
            ::unsetenv("FOAM_CASE");
        }
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    void makeTimes(std::initializer_list<const char*> times)
    {
        for (const char* t : times)
        {
            fs::create_directory(dir_ / t);
        }
    }

    std::string canonicalDir() const { return fs::canonical(dir_).string(); }

    fs::path dir_;
    std::optional<std::string> oldFoamCase_;
};

std::vector<std::string> names(const std::vector<TimeDir>& times)
{
    std::vector<std::string> n;
    for (const auto& t : times)
    {
        n.push_back(t.name);
    }
    return n;
}

} // namespace

// ---------------------------------------------------------------------------
// parse

TEST_F(ArgListCase, CaseOptionGivesAnAbsolutePathAndSetsFoamCase)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", dir_.string()};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    EXPECT_TRUE(fs::path(args.caseDir()).is_absolute());
    EXPECT_EQ(args.caseDir(), canonicalDir());
    EXPECT_EQ(args.caseName(), dir_.string());
    ASSERT_NE(std::getenv("FOAM_CASE"), nullptr);
    EXPECT_EQ(std::string(std::getenv("FOAM_CASE")), args.caseDir());
    EXPECT_EQ(args.path("system/controlDict"), canonicalDir() + "/system/controlDict");
    EXPECT_FALSE(args.dryRun());
    EXPECT_TRUE(args.found("case"));
    EXPECT_EQ(args.option("case"), dir_.string());
    EXPECT_EQ(args.commandLine(), "sphTest -case " + dir_.string());
    EXPECT_EQ(args.executable(), "sphTest");
}

TEST_F(ArgListCase, RelativeCaseIsMadeAbsolute)
{
    fs::create_directory(dir_ / "sub");
    const fs::path relative = fs::relative(dir_ / "sub", fs::current_path());
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", relative.string()};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    EXPECT_EQ(args.caseDir(), fs::canonical(dir_ / "sub").string());
    EXPECT_EQ(args.caseName(), relative.string());
}

TEST_F(ArgListCase, DefaultCaseIsTheCurrentDirectory)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    EXPECT_EQ(args.caseName(), ".");
    EXPECT_EQ(args.caseDir(), fs::canonical(fs::current_path()).string());
    EXPECT_EQ(std::string(std::getenv("FOAM_CASE")), args.caseDir());
    EXPECT_FALSE(args.found("case"));
}

TEST_F(ArgListCase, DryRun)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", dir_.string(), "-dry-run"};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    EXPECT_TRUE(args.dryRun());
}

TEST_F(ArgListCase, UnknownOptionListsTheValidOnes)
{
    ArgList args("sphTest", "Tests the options.");
    args.addOption("scale", "factor", "Scale factor");
    Argv a{"-case", dir_.string(), "-verbose"};
    const std::string m = fatalMessage([&] { args.parse(a.argc(), a.argv()); });
    EXPECT_TRUE(contains(m, "Unknown option '-verbose'")) << m;
    EXPECT_TRUE(contains(m, "sphTest")) << m;
    for (const char* o : {"-case", "-dry-run", "-help", "-scale"})
    {
        EXPECT_TRUE(contains(m, o)) << o << " not in: " << m;
    }
}

TEST_F(ArgListCase, UnexpectedArgumentIsAnError)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", dir_.string(), "extra"};
    const std::string m = fatalMessage([&] { args.parse(a.argc(), a.argv()); });
    EXPECT_TRUE(contains(m, "Unexpected argument 'extra'")) << m;
}

TEST_F(ArgListCase, OptionWithoutItsValueIsAnError)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case"};
    const std::string m = fatalMessage([&] { args.parse(a.argc(), a.argv()); });
    EXPECT_TRUE(contains(m, "'-case' needs a value <dir>")) << m;
}

TEST_F(ArgListCase, HelpPrintsUsageAndReturnsFalse)
{
    for (const char* help : {"-help", "--help"})
    {
        ArgList args("sphTest", "Tests the options.");
        args.addTimeOptions();
        args.addOption("scale", "factor", "Scale factor");
        Argv a{help};
        bool parsed = true;
        std::string out;
        {
            Capture capture(std::cout);
            parsed = args.parse(a.argc(), a.argv());
            out = capture.str();
        }
        EXPECT_FALSE(parsed) << help;
        EXPECT_TRUE(contains(out, "Usage: sphTest [OPTIONS]")) << out;
        EXPECT_TRUE(contains(out, "Tests the options.")) << out;
        EXPECT_TRUE(contains(out, "-case <dir>")) << out;
        EXPECT_TRUE(contains(out, "-dry-run")) << out;
        EXPECT_TRUE(contains(out, "-time <ranges>")) << out;
        EXPECT_TRUE(contains(out, "-latestTime")) << out;
        EXPECT_TRUE(contains(out, "-noZero")) << out;
        EXPECT_TRUE(contains(out, "-scale <factor>")) << out;
        EXPECT_TRUE(contains(out, "Scale factor")) << out;
    }
}

TEST_F(ArgListCase, HelpIsPrintedEvenWhenTheCaseIsMissing)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", (dir_ / "missing").string(), "-help"};
    bool parsed = true;
    {
        Capture capture(std::cout);
        parsed = args.parse(a.argc(), a.argv());
    }
    EXPECT_FALSE(parsed);
}

TEST_F(ArgListCase, MissingCaseDirectoryIsAnError)
{
    ArgList args("sphTest", "Tests the options.");
    const std::string missing = (dir_ / "missing").string();
    Argv a{"-case", missing};
    const std::string m = fatalMessage([&] { args.parse(a.argc(), a.argv()); });
    EXPECT_TRUE(contains(m, "Case directory \"" + missing + "\" does not exist")) << m;
}

TEST_F(ArgListCase, CaseThatIsAFileIsAnError)
{
    std::ofstream(dir_ / "file") << "x\n";
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", (dir_ / "file").string()};
    const std::string m = fatalMessage([&] { args.parse(a.argc(), a.argv()); });
    EXPECT_TRUE(contains(m, "does not exist")) << m;
}

// ---------------------------------------------------------------------------
// time options

TEST_F(ArgListCase, AllTimesWithoutTimeOptions)
{
    makeTimes({"0", "0.1", "0.2", "1"});
    ArgList args("sphTest", "Tests the options.");
    args.addTimeOptions();
    Argv a{"-case", dir_.string()};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    EXPECT_EQ(names(args.selectedTimes()), (std::vector<std::string>{"0", "0.1", "0.2", "1"}));
}

TEST_F(ArgListCase, LatestTimePicksTheLast)
{
    makeTimes({"0", "0.1", "0.2", "1", "VTK"});
    ArgList args("sphTest", "Tests the options.");
    args.addTimeOptions();
    Argv a{"-case", dir_.string(), "-latestTime"};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    EXPECT_EQ(names(args.selectedTimes()), (std::vector<std::string>{"1"}));
}

TEST_F(ArgListCase, NoZeroDropsTheZeroDirectory)
{
    makeTimes({"0", "0.1", "0.2", "1"});
    ArgList args("sphTest", "Tests the options.");
    args.addTimeOptions();
    Argv a{"-case", dir_.string(), "-noZero"};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    EXPECT_EQ(names(args.selectedTimes()), (std::vector<std::string>{"0.1", "0.2", "1"}));
}

TEST_F(ArgListCase, TimeRangeSelects)
{
    makeTimes({"0", "0.1", "0.2", "1"});
    ArgList args("sphTest", "Tests the options.");
    args.addTimeOptions();
    Argv a{"-case", dir_.string(), "-time", "0:0.1"};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    EXPECT_EQ(names(args.selectedTimes()), (std::vector<std::string>{"0", "0.1"}));
}

TEST_F(ArgListCase, TimeOptionsCombine)
{
    makeTimes({"0", "0.1", "0.2", "1"});
    ArgList args("sphTest", "Tests the options.");
    args.addTimeOptions();
    Argv a{"-case", dir_.string(), "-time", ":0.2", "-noZero", "-latestTime"};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    EXPECT_EQ(names(args.selectedTimes()), (std::vector<std::string>{"0.2"}));
}

TEST_F(ArgListCase, MalformedTimeIsAFatalError)
{
    makeTimes({"0", "0.1"});
    ArgList args("sphTest", "Tests the options.");
    args.addTimeOptions();
    Argv a{"-case", dir_.string(), "-time", "a:b"};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    const std::string m = fatalMessage([&] { args.selectedTimes(); });
    EXPECT_TRUE(contains(m, "Bad -time selection")) << m;
    EXPECT_TRUE(contains(m, "a:b")) << m;
}

TEST_F(ArgListCase, TimeOptionsAreUnknownUnlessAdded)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", dir_.string(), "-latestTime"};
    const std::string m = fatalMessage([&] { args.parse(a.argc(), a.argv()); });
    EXPECT_TRUE(contains(m, "Unknown option '-latestTime'")) << m;
}

// ---------------------------------------------------------------------------
// custom options

TEST_F(ArgListCase, CustomOptionValue)
{
    ArgList args("sphTest", "Tests the options.");
    args.addOption("scale", "factor", "Scale factor");
    args.addOption("name", "word", "A name");
    args.addBoolOption("verbose", "More output");
    Argv a{"-scale", "2.5", "-case", dir_.string(), "-verbose"};
    ASSERT_TRUE(args.parse(a.argc(), a.argv()));
    EXPECT_TRUE(args.found("scale"));
    EXPECT_EQ(args.option("scale"), "2.5");
    EXPECT_DOUBLE_EQ(args.optionScalar("scale"), 2.5);
    EXPECT_TRUE(args.found("verbose"));
    EXPECT_FALSE(args.found("name"));
    const std::string m = fatalMessage([&] { args.option("name"); });
    EXPECT_TRUE(contains(m, "Option -name was not given")) << m;
}

TEST_F(ArgListCase, OptionScalarOfANonNumberIsAnError)
{
    for (const char* value : {"abc", "2.5x", "", "nan", "inf", "1e400"})
    {
        ArgList args("sphTest", "Tests the options.");
        args.addOption("scale", "factor", "Scale factor");
        Argv a{"-case", dir_.string(), "-scale", value};
        ASSERT_TRUE(args.parse(a.argc(), a.argv()));
        EXPECT_EQ(args.option("scale"), value);
        const std::string m = fatalMessage([&] { args.optionScalar("scale"); });
        EXPECT_TRUE(contains(m, "Option -scale expects a number, got '" + std::string(value) + "'"))
            << value << ": " << m;
    }
}

// ---------------------------------------------------------------------------
// runApplication

TEST_F(ArgListCase, RunApplicationReturnsTheBodysStatus)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", dir_.string()};
    bool ran = false;
    const int status = runApplication(args, a.argc(), a.argv(), [&](ArgList& arg) {
        ran = true;
        EXPECT_EQ(arg.caseDir(), canonicalDir());
        return 7;
    });
    EXPECT_TRUE(ran);
    EXPECT_EQ(status, 7);
}

TEST_F(ArgListCase, RunApplicationWithHelpReturnsZeroWithoutRunning)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-help"};
    bool ran = false;
    int status = -1;
    std::string out;
    {
        Capture capture(std::cout);
        status = runApplication(args, a.argc(), a.argv(), [&](ArgList&) {
            ran = true;
            return 3;
        });
        out = capture.str();
    }
    EXPECT_EQ(status, 0);
    EXPECT_FALSE(ran);
    EXPECT_TRUE(contains(out, "Usage: sphTest")) << out;
}

TEST_F(ArgListCase, RunApplicationPrintsAFatalError)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", dir_.string()};
    int status = -1;
    std::string err;
    {
        Capture capture(std::cerr);
        status = runApplication(args, a.argc(), a.argv(),
                                [](ArgList&) -> int { throw FatalError("Particle count is zero"); });
        err = capture.str();
    }
    EXPECT_EQ(status, 1);
    EXPECT_TRUE(contains(err, "--> FOAM FATAL ERROR:")) << err;
    EXPECT_TRUE(contains(err, "Particle count is zero")) << err;
    EXPECT_TRUE(contains(err, "FOAM exiting")) << err;
}

TEST_F(ArgListCase, RunApplicationPrintsAFatalIOErrorWithItsPlace)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", dir_.string()};
    int status = -1;
    std::string err;
    {
        Capture capture(std::cerr);
        status = runApplication(args, a.argc(), a.argv(), [](ArgList&) -> int {
            throw FatalIOError("Entry 'deltaT' must be positive", "system/controlDict", 23, "deltaT");
        });
        err = capture.str();
    }
    EXPECT_EQ(status, 1);
    EXPECT_TRUE(contains(err, "--> FOAM FATAL IO ERROR:")) << err;
    EXPECT_TRUE(contains(err, "Entry 'deltaT' must be positive")) << err;
    EXPECT_TRUE(contains(err, "file: system/controlDict at line 23.")) << err;
    EXPECT_TRUE(contains(err, "keyword: deltaT")) << err;
}

TEST_F(ArgListCase, RunApplicationCatchesOtherExceptions)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", dir_.string()};
    int status = -1;
    std::string err;
    {
        Capture capture(std::cerr);
        status = runApplication(args, a.argc(), a.argv(),
                                [](ArgList&) -> int { throw std::runtime_error("out of particles"); });
        err = capture.str();
    }
    EXPECT_EQ(status, 1);
    EXPECT_TRUE(contains(err, "FOAM FATAL ERROR")) << err;
    EXPECT_TRUE(contains(err, "out of particles")) << err;
}

TEST_F(ArgListCase, RunApplicationCatchesNonStandardExceptions)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", dir_.string()};
    int status = -1;
    std::string err;
    {
        Capture capture(std::cerr);
        status = runApplication(args, a.argc(), a.argv(), [](ArgList&) -> int { throw 42; });
        err = capture.str();
    }
    EXPECT_EQ(status, 1);
    EXPECT_TRUE(contains(err, "FOAM FATAL ERROR")) << err;
}

TEST_F(ArgListCase, RunApplicationReportsABadCommandLine)
{
    ArgList args("sphTest", "Tests the options.");
    Argv a{"-case", dir_.string(), "-bogus"};
    bool ran = false;
    int status = -1;
    std::string err;
    {
        Capture capture(std::cerr);
        status = runApplication(args, a.argc(), a.argv(), [&](ArgList&) {
            ran = true;
            return 0;
        });
        err = capture.str();
    }
    EXPECT_EQ(status, 1);
    EXPECT_FALSE(ran);
    EXPECT_TRUE(contains(err, "FOAM FATAL ERROR")) << err;
    EXPECT_TRUE(contains(err, "Unknown option '-bogus'")) << err;
}
