// #include, #includeIfPresent and #remove, with the data files under
// tests/core/data/include and tests/core/data/case.
#include "Dictionary.H"
#include "error.H"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace
{

const std::string dataDir = SPH_TEST_DATA_DIR;

// Sets an environment variable for the life of a test.
class ScopedEnv
{
public:
    ScopedEnv(const char* name, const std::string& value) : name_(name)
    {
        if (const char* old = std::getenv(name))
        {
            had_ = true;
            old_ = old;
        }
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnv()
    {
        if (had_)
        {
            ::setenv(name_.c_str(), old_.c_str(), 1);
        }
        else
        {
            ::unsetenv(name_.c_str());
        }
    }

private:
    std::string name_;
    std::string old_;
    bool had_ = false;
};

} // namespace

TEST(DictionaryIncludes, relativeNestedAndInsideSubDictionary)
{
    const auto d = Dictionary::read(dataDir + "/include/main.dict");

    // #include "values.inc", relative to main.dict; it overrides 'before'.
    EXPECT_EQ(d.get<int>("fromInclude"), 42);
    EXPECT_EQ(d.get<int>("before"), 2);
    // Entries of an included file carry the included file's name and lines.
    EXPECT_EQ(d.lookupEntry("fromInclude").fileName(), dataDir + "/include/values.inc");
    EXPECT_EQ(d.lookupEntry("fromInclude").line(), 10);

    // #include inside a sub-dictionary puts the entries there.
    const Dictionary& solver = d.subDict("solver");
    EXPECT_EQ(solver.get<int>("nIter"), 10);
    EXPECT_DOUBLE_EQ(solver.get<double>("tolerance"), 1e-6);
    EXPECT_DOUBLE_EQ(solver.get<double>("relTol"), 0.1);
    EXPECT_EQ(solver.keys(), (std::vector<std::string>{"nIter", "tolerance", "relTol"}));
    EXPECT_FALSE(d.found("nIter"));
    EXPECT_EQ(solver.lookupEntry("nIter").fileName(), dataDir + "/include/sub/solver.inc");
    EXPECT_EQ(solver.lookupEntry("nIter").line(), 2);

    // Nested includes, each relative to the file that includes it.
    EXPECT_EQ(d.get<int>("level1"), 1);
    EXPECT_EQ(d.get<int>("level2"), 2);
    EXPECT_EQ(d.get<int>("level3"), 3);
    EXPECT_EQ(d.lookupEntry("level3").fileName(), dataDir + "/include/sub/nested3.inc");

    // #remove, and a macro defined by an included file.
    EXPECT_FALSE(d.found("removed"));
    EXPECT_EQ(d.get<int>("fromMacro"), 42);
    EXPECT_TRUE(d.get<bool>("last"));

    EXPECT_EQ(d.keys(), (std::vector<std::string>{"FoamFile", "fromInclude", "before", "solver", "level1",
                                                  "level2", "level3", "fromMacro", "last"}));
}

TEST(DictionaryIncludes, includedHeaderDoesNotOverrideTheIncluders)
{
    const auto d = Dictionary::read(dataDir + "/include/main.dict");
    const Dictionary& h = d.subDict("FoamFile");
    EXPECT_EQ(h.get<std::string>("object"), "mainDict");
    EXPECT_FALSE(h.found("note"));  // nothing of the included header leaks in
    EXPECT_EQ(h.size(), 4u);
    // The header stays the first entry, so that write() starts with it.
    EXPECT_EQ(d.keys().front(), "FoamFile");
    std::ostringstream os;
    d.write(os);
    EXPECT_EQ(os.str().rfind("FoamFile", 0), 0u) << os.str();
}

TEST(DictionaryIncludes, includedHeaderIsDroppedWhenTheIncluderHasNone)
{
    const auto d = Dictionary::parse("a 1;\n#include \"values.inc\"\n", dataDir + "/include/noHeader.dict");
    EXPECT_FALSE(d.found("FoamFile"));
    EXPECT_EQ(d.get<int>("fromInclude"), 42);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "fromInclude", "before"}));
}

TEST(DictionaryIncludes, includeInsideSubDictionaryDropsTheIncludedHeader)
{
    const auto d = Dictionary::parse("sub\n{\n    #include \"values.inc\"\n}\n", dataDir + "/include/inSub.dict");
    EXPECT_FALSE(d.subDict("sub").found("FoamFile"));
    EXPECT_EQ(d.subDict("sub").get<int>("fromInclude"), 42);
}

TEST(DictionaryIncludes, includeNextToPatternKeyword)
{
    // A pattern keyword that matches "FoamFile" is not a header.
    const auto d = Dictionary::parse(R"(
".*"    1;
#include "sub/solver.inc"
)",
                                     dataDir + "/include/pattern.dict");
    EXPECT_EQ(d.get<int>("nIter"), 10);
    EXPECT_FALSE(d.isDict("FoamFile"));
    EXPECT_EQ(d.keys(), (std::vector<std::string>{".*", "nIter", "tolerance"}));
}

TEST(DictionaryIncludes, includeIfPresentOfMissingFileDoesNothing)
{
    const auto d = Dictionary::parse(R"(
a 1;
#includeIfPresent "doesNotExist.inc"
#includeIfPresent "sub/solver.inc"
b 2;
)",
                                     dataDir + "/include/ifPresent.dict");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "nIter", "tolerance", "b"}));
}

TEST(DictionaryIncludes, includeFileNameAsWordAndAbsolutePath)
{
    const auto d = Dictionary::parse("#include sub/solver.inc\n#include \"" + dataDir + "/include/nested1.inc\"\n",
                                     dataDir + "/include/word.dict");
    EXPECT_EQ(d.get<int>("nIter"), 10);
    EXPECT_EQ(d.get<int>("level3"), 3);
}

TEST(DictionaryIncludes, environmentVariablesAndCaseDirectories)
{
    ScopedEnv inc("SPH_DICT_TEST_INCLUDE", dataDir + "/include");
    ScopedEnv foamCase("FOAM_CASE", dataDir + "/case");
    const auto d = Dictionary::parse(R"(
#include "$SPH_DICT_TEST_INCLUDE/sub/solver.inc"
#include "${SPH_DICT_TEST_INCLUDE}/nested1.inc"
#include "<system>/common.inc"
#include "<constant>/physics.inc"
#include "<case>/system/common.inc"
)",
                                     "elsewhere/env.dict");
    EXPECT_EQ(d.get<int>("nIter"), 10);
    EXPECT_EQ(d.get<int>("level3"), 3);
    EXPECT_EQ(d.get<int>("fromSystem"), 7);
    EXPECT_EQ(d.get<int>("fromConstant"), 8);
    EXPECT_EQ(d.lookupEntry("fromSystem").fileName(), dataDir + "/case/system/common.inc");
}

TEST(DictionaryIncludes, removeDirective)
{
    const auto d = Dictionary::parse(R"(
a 1;
b 2;
sub { x 1; y 2; }
#remove a
#remove "sub"
#remove notThere
c 3;
inner
{
    p 1;
    q 2;
    #remove p
}
a 4;
)",
                                     "include/remove.dict");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"b", "c", "inner", "a"}));
    EXPECT_EQ(d.get<int>("a"), 4);
    EXPECT_EQ(d.subDict("inner").keys(), std::vector<std::string>{"q"});
}

TEST(DictionaryIncludes, readOfMissingFileNamesTheFile)
{
    const std::string path = dataDir + "/include/doesNotExist.dict";
    try
    {
        Dictionary::read(path);
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(e.message().find("Cannot open file"), std::string::npos) << e.message();
        EXPECT_NE(e.report().find("FOAM FATAL IO ERROR"), std::string::npos);
    }
}
