// Parsing of OpenFOAM-format dictionaries: header, comments, nesting, lists,
// strings, numbers, switches, duplicate and pattern keywords, writing back.
#include "Dictionary.H"
#include "error.H"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace
{

const std::string dataDir = SPH_TEST_DATA_DIR;

std::string written(const Dictionary& d)
{
    std::ostringstream os;
    d.write(os);
    return os.str();
}

} // namespace

// ---------------------------------------------------------------------------
// header and comments

TEST(DictionaryParsing, foamFileHeader)
{
    const auto d = Dictionary::parse(R"(/*--------------------------------*- C++ -*----------------------------------*\
  =========                 |
  \\      /  F ield         | banner comment as OpenFOAM writes it
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      controlDict;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

endTime     1.5;
)",
                                     "parsing/header.dict");
    const Dictionary& h = d.subDict("FoamFile");
    EXPECT_DOUBLE_EQ(h.get<double>("version"), 2.0);
    EXPECT_EQ(h.get<std::string>("format"), "ascii");
    EXPECT_EQ(h.get<std::string>("class"), "dictionary");
    EXPECT_EQ(h.get<std::string>("location"), "system");
    EXPECT_EQ(h.get<std::string>("object"), "controlDict");
    EXPECT_EQ(h.size(), 5u);
    EXPECT_DOUBLE_EQ(d.get<double>("endTime"), 1.5);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"FoamFile", "endTime"}));
    EXPECT_EQ(d.fileName(), "parsing/header.dict");
    EXPECT_EQ(d.subDict("FoamFile").fileName(), "parsing/header.dict");
    // The header is not a typo.
    EXPECT_TRUE(d.unusedKeys().empty());
}

TEST(DictionaryParsing, lineAndBlockComments)
{
    const auto d = Dictionary::parse(R"(// leading comment
a 1; // trailing comment
/* block
   comment over
   several lines */
b /* between keyword and value */ 2 /* between value and ';' */ ;
c
    // a comment between keyword and value on its own line
    3;
d (1 /* inside a list */ 2 // and a line comment inside it
   3);
model wendland// comment glued to a word
;
e/**/4;
/* comment containing // a line comment and a ; and a { */
f 5;
// /* a line comment containing an opening block comment
g 6;
/**/h 7;
)",
                                     "parsing/comments.dict");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), 2);
    EXPECT_EQ(d.get<int>("c"), 3);
    EXPECT_EQ(d.get<std::vector<int>>("d"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(d.get<std::string>("model"), "wendland");
    EXPECT_EQ(d.get<int>("e"), 4);
    EXPECT_EQ(d.get<int>("f"), 5);
    EXPECT_EQ(d.get<int>("g"), 6);
    EXPECT_EQ(d.get<int>("h"), 7);
    EXPECT_EQ(d.size(), 9u);
    // Line numbers count the lines inside block comments.
    EXPECT_EQ(d.lookupEntry("b").line(), 6);
    EXPECT_EQ(d.lookupEntry("c").line(), 7);
    EXPECT_EQ(d.lookupEntry("f").line(), 16);
    EXPECT_EQ(d.lookupEntry("h").line(), 19);
}

TEST(DictionaryParsing, commentAtEndOfFileWithoutNewline)
{
    {
        const auto d = Dictionary::parse("a 1;\nb 2; // last line, no newline", "parsing/eof1.dict");
        EXPECT_EQ(d.get<int>("b"), 2);
        EXPECT_EQ(d.size(), 2u);
    }
    {
        const auto d = Dictionary::parse("a 1;\nb 2; /* block at the end */", "parsing/eof2.dict");
        EXPECT_EQ(d.get<int>("b"), 2);
    }
    {
        const auto d = Dictionary::parse("a 1;//", "parsing/eof3.dict");
        EXPECT_EQ(d.get<int>("a"), 1);
    }
    {
        const auto d = Dictionary::parse("a 1;/**/", "parsing/eof4.dict");
        EXPECT_EQ(d.get<int>("a"), 1);
    }
    {
        // The same from real files (Dictionary::read).
        const auto d1 = Dictionary::read(dataDir + "/noNewlineComment.dict");
        EXPECT_EQ(d1.get<int>("b"), 2);
        const auto d2 = Dictionary::read(dataDir + "/noNewlineBlock.dict");
        EXPECT_EQ(d2.get<std::vector<int>>("b"), (std::vector<int>{1, 2, 3}));
    }
    {
        const auto d = Dictionary::parse("", "parsing/empty.dict");
        EXPECT_EQ(d.size(), 0u);
        const auto c = Dictionary::parse("// only a comment", "parsing/onlyComment.dict");
        EXPECT_EQ(c.size(), 0u);
    }
}

TEST(DictionaryParsing, commentMarkersInsideStringsAreText)
{
    const auto d = Dictionary::parse(R"(
url     "http://example.org//path";
block   "/* not a comment */";
mixed   "a // b /* c */ d";
after   1;
)",
                                     "parsing/stringComments.dict");
    EXPECT_EQ(d.get<std::string>("url"), "http://example.org//path");
    EXPECT_EQ(d.get<std::string>("block"), "/* not a comment */");
    EXPECT_EQ(d.get<std::string>("mixed"), "a // b /* c */ d");
    EXPECT_EQ(d.get<int>("after"), 1);
    EXPECT_EQ(d.size(), 4u);
}

// ---------------------------------------------------------------------------
// dictionaries

TEST(DictionaryParsing, nestedDictionariesThreeDeep)
{
    const auto d = Dictionary::parse(R"(
top 0;
level1
{
    a 1;
    level2
    {
        b 2;
        level3
        {
            c 3;
            v (1 2 3);
        }
        b2 22;
    }
    a2 11;
}
bottom 9;
)",
                                     "parsing/nested.dict");
    const Dictionary& l1 = d.subDict("level1");
    const Dictionary& l2 = l1.subDict("level2");
    const Dictionary& l3 = l2.subDict("level3");
    EXPECT_EQ(l1.get<int>("a"), 1);
    EXPECT_EQ(l1.get<int>("a2"), 11);
    EXPECT_EQ(l2.get<int>("b"), 2);
    EXPECT_EQ(l2.get<int>("b2"), 22);
    EXPECT_EQ(l3.get<int>("c"), 3);
    EXPECT_EQ(l3.get<Vector>("v"), Vector(1, 2, 3));
    EXPECT_EQ(d.get<int>("bottom"), 9);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"top", "level1", "bottom"}));
    EXPECT_EQ(l3.keys(), (std::vector<std::string>{"c", "v"}));
    EXPECT_FALSE(l3.found("a"));  // no look-up through enclosing dictionaries
    EXPECT_TRUE(d.isDict("level1"));
    EXPECT_FALSE(d.isDict("top"));
    EXPECT_EQ(d.findDict("top"), nullptr);
    EXPECT_EQ(d.findDict("missing"), nullptr);
    ASSERT_NE(l1.findDict("level2"), nullptr);
    EXPECT_EQ(l1.findDict("level2")->get<int>("b"), 2);
    EXPECT_EQ(l3.name(), "parsing/nested.dict.level1.level2.level3");
    EXPECT_EQ(l2.startLine(), 7);
    EXPECT_EQ(l2.endLine(), 15);
    EXPECT_EQ(l3.startLine(), 10);
    EXPECT_EQ(l3.endLine(), 13);
    // Scoped look-up after parsing descends from the dictionary.
    ASSERT_NE(d.findScoped("level1.level2.level3.c"), nullptr);
    EXPECT_EQ(d.findScoped("level1.level2.level3.c")->valueText(), "3");
    EXPECT_EQ(d.findScoped("level1.nope"), nullptr);
}

TEST(DictionaryParsing, emptyDictionaries)
{
    const auto d = Dictionary::parse("a {}\nb\n{\n}\nc { ; }\n", "parsing/emptyDicts.dict");
    EXPECT_EQ(d.subDict("a").size(), 0u);
    EXPECT_EQ(d.subDict("b").size(), 0u);
    EXPECT_EQ(d.subDict("c").size(), 0u);
}

TEST(DictionaryParsing, duplicateKeywordsLastWins)
{
    const auto d = Dictionary::parse(R"(
dp 0.1;
model first;
dp 0.2;
sub { x 1; }
dp 0.3;
model second;
)",
                                     "parsing/duplicates.dict");
    EXPECT_DOUBLE_EQ(d.get<double>("dp"), 0.3);
    EXPECT_EQ(d.get<std::string>("model"), "second");
    EXPECT_EQ(d.size(), 3u);  // one entry per keyword
    EXPECT_EQ(d.lookupEntry("dp").line(), 6);
}

TEST(DictionaryParsing, duplicateSubDictionariesMerge)
{
    const auto d = Dictionary::parse(R"(
solver
{
    type    PCG;
    tol     1e-6;
    inner   { a 1; b 2; }
}
solver
{
    tol     1e-8;
    maxIter 100;
    inner   { b 3; c 4; }
}
prim 1;
prim { now a dict 1; }
other { x 1; }
other 5;
)",
                                     "parsing/mergeDicts.dict");
    const Dictionary& s = d.subDict("solver");
    EXPECT_EQ(s.get<std::string>("type"), "PCG");
    EXPECT_DOUBLE_EQ(s.get<double>("tol"), 1e-8);
    EXPECT_EQ(s.get<int>("maxIter"), 100);
    EXPECT_EQ(s.subDict("inner").get<int>("a"), 1);
    EXPECT_EQ(s.subDict("inner").get<int>("b"), 3);
    EXPECT_EQ(s.subDict("inner").get<int>("c"), 4);
    EXPECT_EQ(s.size(), 4u);
    // A dictionary replaces a primitive entry of the same name and vice versa.
    EXPECT_TRUE(d.isDict("prim"));
    EXPECT_FALSE(d.isDict("other"));
    EXPECT_EQ(d.get<int>("other"), 5);
}

TEST(DictionaryParsing, regexKeywords)
{
    const auto d = Dictionary::parse(R"(
".*"        0;
"(left|right)Wall"
{
    type wall;
}
"p.*"       1;
pIn         2;
"pOut|pX"   5;
"a.*"       10;
"inlet_[0-9]+" { u (1 0 0); }
"(left|right)Wall" { n 2; }
)",
                                     "parsing/regex.dict");
    ASSERT_NE(d.findDict("leftWall"), nullptr);
    EXPECT_EQ(d.subDict("rightWall").get<std::string>("type"), "wall");
    // A duplicate pattern sub-dictionary merges like any other.
    EXPECT_EQ(d.subDict("rightWall").get<int>("n"), 2);
    // ".*" matches anything, but later patterns are tried first.
    EXPECT_FALSE(d.isDict("topWall"));
    EXPECT_EQ(d.get<int>("topWall"), 0);
    // An exact keyword wins over any pattern, wherever it is.
    EXPECT_EQ(d.get<int>("pIn"), 2);
    // Patterns are tried last first.
    EXPECT_EQ(d.get<int>("pOut"), 5);
    EXPECT_EQ(d.get<int>("pFoo"), 1);
    EXPECT_EQ(d.get<int>("abc"), 10);
    EXPECT_EQ(d.get<int>("zzz"), 0);
    // The pattern must match the whole keyword.
    EXPECT_EQ(d.subDict("inlet_12").get<Vector>("u"), Vector(1, 0, 0));
    EXPECT_FALSE(d.isDict("inlet_"));
    EXPECT_FALSE(d.isDict("xinlet_1"));
    // A pattern entry is also found by its own spelling.
    EXPECT_TRUE(d.lookupEntry("p.*").isPattern());
    EXPECT_TRUE(d.lookupEntry("(left|right)Wall").isPattern());
    EXPECT_TRUE(d.lookupEntry("(left|right)Wall").isDict());
    EXPECT_FALSE(d.lookupEntry("pIn").isPattern());
    EXPECT_EQ(d.size(), 7u);
}

TEST(DictionaryParsing, invalidRegexKeywordMatchesOnlyItself)
{
    const auto d = Dictionary::parse("\"a[\" 5;\n", "parsing/badRegex.dict");
    EXPECT_EQ(d.get<int>("a["), 5);
    EXPECT_FALSE(d.found("a"));
}

TEST(DictionaryParsing, straySemicolonsAreIgnored)
{
    const auto d = Dictionary::parse(";;\na 1;;\n;\nsub { ; b 2;; ; }\n;c 3;", "parsing/semicolons.dict");
    EXPECT_EQ(d.size(), 3u);
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.subDict("sub").get<int>("b"), 2);
    EXPECT_EQ(d.subDict("sub").size(), 1u);
    EXPECT_EQ(d.get<int>("c"), 3);
}

// ---------------------------------------------------------------------------
// values

TEST(DictionaryParsing, numbers)
{
    const auto d = Dictionary::parse(R"(
i       42;
neg     -17;
plus    +5;
r       1.5;
negExp  -1.5e-3;
posExp  6.02e23;
bigE    1E3;
dot     .5;
negDot  -.25;
trail   5.;
zero    0;
)",
                                     "parsing/numbers.dict");
    EXPECT_EQ(d.get<int>("i"), 42);
    EXPECT_EQ(d.get<long>("i"), 42L);
    EXPECT_DOUBLE_EQ(d.get<double>("i"), 42.0);
    EXPECT_EQ(d.get<int>("neg"), -17);
    EXPECT_EQ(d.get<int>("plus"), 5);
    EXPECT_DOUBLE_EQ(d.get<double>("r"), 1.5);
    EXPECT_FLOAT_EQ(d.get<float>("r"), 1.5f);
    EXPECT_DOUBLE_EQ(d.get<double>("negExp"), -1.5e-3);
    EXPECT_DOUBLE_EQ(d.get<double>("posExp"), 6.02e23);
    EXPECT_DOUBLE_EQ(d.get<double>("bigE"), 1000.0);
    EXPECT_DOUBLE_EQ(d.get<double>("dot"), 0.5);
    EXPECT_DOUBLE_EQ(d.get<double>("negDot"), -0.25);
    EXPECT_DOUBLE_EQ(d.get<double>("trail"), 5.0);
    EXPECT_EQ(d.get<int>("zero"), 0);
    // Spelling is kept for writing back.
    EXPECT_EQ(d.lookupEntry("negExp").valueText(), "-1.5e-3");
    EXPECT_TRUE(d.lookupEntry("i").tokens().front().integer);
    EXPECT_FALSE(d.lookupEntry("r").tokens().front().integer);
    EXPECT_FALSE(d.lookupEntry("bigE").tokens().front().integer);
}

TEST(DictionaryParsing, integerLimits)
{
    const auto d = Dictionary::parse(R"(
maxInt   2147483647;
minInt   -2147483648;
overInt  2147483648;
big      5000000000;
)",
                                     "parsing/intLimits.dict");
    EXPECT_EQ(d.get<int>("maxInt"), 2147483647);
    EXPECT_EQ(d.get<int>("minInt"), -2147483647 - 1);
    EXPECT_THROW(d.get<int>("overInt"), FatalIOError);
    EXPECT_EQ(d.get<long>("overInt"), 2147483648L);
    EXPECT_EQ(d.get<long>("big"), 5000000000L);
    EXPECT_THROW(d.get<int>("big"), FatalIOError);
}

TEST(DictionaryParsing, integerVersusReal)
{
    const auto d = Dictionary::parse("n 1.5;\nm 7;\n", "parsing/intReal.dict");
    EXPECT_THROW(d.get<int>("n"), FatalIOError);
    EXPECT_THROW(d.get<long>("n"), FatalIOError);
    EXPECT_DOUBLE_EQ(d.get<double>("n"), 1.5);
    EXPECT_EQ(d.get<int>("m"), 7);
    try
    {
        d.get<int>("n");
        FAIL() << "get<int> of 1.5 did not throw";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "n");
        EXPECT_EQ(e.line(), 1);
        EXPECT_NE(e.message().find("integer"), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("1.5"), std::string::npos) << e.message();
    }
}

TEST(DictionaryParsing, wordsAndQuotedStrings)
{
    const auto d = Dictionary::parse(R"(
word        wendland;
dotted      system.controlDict;
quoted      "two words";
escaped     "say \"hi\" and \\ backslash";
empty       "";
multiline   "line one
line two";
after       1;
)",
                                     "parsing/strings.dict");
    EXPECT_EQ(d.get<std::string>("word"), "wendland");
    EXPECT_EQ(d.get<std::string>("dotted"), "system.controlDict");
    EXPECT_EQ(d.get<std::string>("quoted"), "two words");
    EXPECT_EQ(d.get<std::string>("escaped"), "say \"hi\" and \\ backslash");
    EXPECT_EQ(d.get<std::string>("empty"), "");
    EXPECT_EQ(d.get<std::string>("multiline"), "line one\nline two");
    EXPECT_EQ(d.lookupEntry("after").line(), 9);
    EXPECT_TRUE(d.lookupEntry("quoted").tokens().front().isString());
    EXPECT_TRUE(d.lookupEntry("word").tokens().front().isWord());
    // Escapes are written back.
    EXPECT_EQ(d.lookupEntry("escaped").valueText(), R"("say \"hi\" and \\ backslash")");
}

TEST(DictionaryParsing, switchesAllSixWords)
{
    const auto d = Dictionary::parse(R"(
a yes;
b no;
c on;
d off;
e true;
f false;
)",
                                     "parsing/switches.dict");
    EXPECT_TRUE(d.get<bool>("a"));
    EXPECT_FALSE(d.get<bool>("b"));
    EXPECT_TRUE(d.get<bool>("c"));
    EXPECT_FALSE(d.get<bool>("d"));
    EXPECT_TRUE(d.get<bool>("e"));
    EXPECT_FALSE(d.get<bool>("f"));
    bool v = false;
    EXPECT_TRUE(readSwitch("on", v));
    EXPECT_TRUE(v);
    EXPECT_FALSE(readSwitch("maybe", v));
    EXPECT_FALSE(readSwitch("Yes", v));  // case matters, as in OpenFOAM
    // A switch is not a list of switches.
    EXPECT_THROW(d.get<std::vector<bool>>("a"), FatalIOError);
}

TEST(DictionaryParsing, vectors)
{
    const auto d = Dictionary::parse(R"(
g       (0 -9.81 0);
spread  (
            1.5
            2e-1
            -3
        );
ints    (1 2 3);
)",
                                     "parsing/vectors.dict");
    EXPECT_EQ(d.get<Vector>("g"), Vector(0, -9.81, 0));
    EXPECT_EQ(d.get<Vector>("spread"), Vector(1.5, 0.2, -3));
    EXPECT_EQ(d.get<Vector>("ints"), Vector(1, 2, 3));
}

TEST(DictionaryParsing, lists)
{
    const auto d = Dictionary::parse(R"(
numbers     (1 2.5 -3e-2);
words       (alpha beta "gamma delta");
vectors     ((0 0 0) (1 2 3) (-1 -2 -3.5));
sized       3(4 5 6);
sizedMulti  2
(
    (1 1 1)
    (2 2 2)
);
uniform     4{1.5};
uniformVec  2{(1 2 3)};
uniformWord 3{wall};
emptySized  0();
emptyPlain  ();
emptyUniform 0{7};
nested      ((1 2 3) (4 5 6));
nestedSized 2(3(1 2 3) 0());
ragged      ((1) (2 3) ());
)",
                                     "parsing/lists.dict");
    EXPECT_EQ(d.get<std::vector<double>>("numbers"), (std::vector<double>{1, 2.5, -3e-2}));
    EXPECT_EQ(d.get<std::vector<std::string>>("words"),
              (std::vector<std::string>{"alpha", "beta", "gamma delta"}));
    EXPECT_EQ(d.get<std::vector<Vector>>("vectors"),
              (std::vector<Vector>{{0, 0, 0}, {1, 2, 3}, {-1, -2, -3.5}}));
    EXPECT_EQ(d.get<std::vector<int>>("sized"), (std::vector<int>{4, 5, 6}));
    EXPECT_EQ(d.get<std::vector<Vector>>("sizedMulti"), (std::vector<Vector>{{1, 1, 1}, {2, 2, 2}}));
    EXPECT_EQ(d.get<std::vector<double>>("uniform"), (std::vector<double>{1.5, 1.5, 1.5, 1.5}));
    EXPECT_EQ(d.get<std::vector<Vector>>("uniformVec"), (std::vector<Vector>{{1, 2, 3}, {1, 2, 3}}));
    EXPECT_EQ(d.get<std::vector<std::string>>("uniformWord"), (std::vector<std::string>{"wall", "wall", "wall"}));
    EXPECT_TRUE(d.get<std::vector<double>>("emptySized").empty());
    EXPECT_TRUE(d.get<std::vector<Vector>>("emptyPlain").empty());
    EXPECT_TRUE(d.get<std::vector<int>>("emptyUniform").empty());
    EXPECT_EQ(d.get<std::vector<std::vector<double>>>("nested"),
              (std::vector<std::vector<double>>{{1, 2, 3}, {4, 5, 6}}));
    EXPECT_EQ(d.get<std::vector<std::vector<int>>>("nestedSized"),
              (std::vector<std::vector<int>>{{1, 2, 3}, {}}));
    EXPECT_EQ(d.get<std::vector<std::vector<int>>>("ragged"), (std::vector<std::vector<int>>{{1}, {2, 3}, {}}));
    // A list of numbers is not a list of integers when a real is in it.
    EXPECT_THROW(d.get<std::vector<int>>("numbers"), FatalIOError);
    // The spelling of sized and uniform lists survives.
    EXPECT_EQ(d.lookupEntry("sized").valueText(), "3(4 5 6)");
    EXPECT_EQ(d.lookupEntry("uniform").valueText(), "4{1.5}");
}

TEST(DictionaryParsing, typedReadingHelpers)
{
    const auto d = Dictionary::parse(R"(
dp      0.01;
n       3;
kernel  wendland;
)",
                                     "parsing/helpers.dict");
    EXPECT_DOUBLE_EQ(d.getOrDefault<double>("dp", 1.0), 0.01);
    EXPECT_DOUBLE_EQ(d.getOrDefault<double>("missing", 1.0), 1.0);
    EXPECT_EQ(d.getOrDefault<std::string>("kernel", "cubic"), "wendland");
    int n = -1;
    EXPECT_TRUE(d.readIfPresent("n", n));
    EXPECT_EQ(n, 3);
    int m = -1;
    EXPECT_FALSE(d.readIfPresent("m", m));
    EXPECT_EQ(m, -1);
    const auto positive = [](const double& v) { return v > 0; };
    EXPECT_DOUBLE_EQ(d.getCheck<double>("dp", positive, "positive"), 0.01);
    EXPECT_DOUBLE_EQ(d.getCheckOrDefault<double>("h", 2.0, positive, "positive"), 2.0);
    EXPECT_EQ(d.getChoice("kernel", {"cubicSpline", "wendland"}), "wendland");
    EXPECT_EQ(d.getChoiceOrDefault("integrator", {"verlet", "symplectic"}, "verlet"), "verlet");
    // A default does not hide a malformed entry.
    EXPECT_THROW(d.getOrDefault<int>("dp", 1), FatalIOError);
    EXPECT_THROW(d.getChoiceOrDefault("kernel", {"cubicSpline"}, "cubicSpline"), FatalIOError);
}

TEST(DictionaryParsing, getDictList)
{
    const auto d = Dictionary::parse(R"(
size 2;
anonymous
(
    { type probes; n $size; }
    { type forces; patches (a b); sub { x 1; } }
);
named
(
    probes1 { type probes; }
    "forces 2" { type forces; }
);
none ();
)",
                                     "parsing/dictList.dict");
    const auto a = d.getDictList("anonymous");
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0].get<std::string>("type"), "probes");
    EXPECT_EQ(a[0].get<int>("n"), 2);
    EXPECT_EQ(a[1].get<std::vector<std::string>>("patches"), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(a[1].subDict("sub").get<int>("x"), 1);
    EXPECT_EQ(a[0].startLine(), 5);
    EXPECT_EQ(a[1].startLine(), 6);
    const auto n = d.getDictList("named");
    ASSERT_EQ(n.size(), 2u);
    EXPECT_EQ(n[0].name(), "parsing/dictList.dict.probes1");
    EXPECT_EQ(n[1].get<std::string>("type"), "forces");
    EXPECT_EQ(n[1].name(), "parsing/dictList.dict.forces 2");
    EXPECT_TRUE(d.getDictList("none").empty());
}

// ---------------------------------------------------------------------------
// building and writing

TEST(DictionaryParsing, setRemoveMerge)
{
    auto d = Dictionary::parse("a 1;\nsub { x 1; y 2; }\n", "parsing/build.dict");
    d.set("b", "(1 2 3)");
    EXPECT_EQ(d.get<Vector>("b"), Vector(1, 2, 3));
    d.set("a", "5");
    EXPECT_EQ(d.get<int>("a"), 5);
    EXPECT_EQ(d.size(), 3u);
    EXPECT_TRUE(d.remove("b"));
    EXPECT_FALSE(d.remove("b"));
    EXPECT_FALSE(d.found("b"));

    const auto other = Dictionary::parse("a 7;\nsub { y 3; z 4; }\nnew yes;\n", "parsing/other.dict");
    d.merge(other);
    EXPECT_EQ(d.get<int>("a"), 7);
    EXPECT_TRUE(d.get<bool>("new"));
    const Dictionary& s = d.subDict("sub");
    EXPECT_EQ(s.get<int>("x"), 1);
    EXPECT_EQ(s.get<int>("y"), 3);
    EXPECT_EQ(s.get<int>("z"), 4);
}

TEST(DictionaryParsing, unusedKeysFindsTypos)
{
    const auto d = Dictionary::parse(R"(
FoamFile { version 2.0; format ascii; class dictionary; object x; }
dp 0.01;
dpp 0.02;
sub { used 1; unused 2; }
never { a 1; }
)",
                                     "parsing/unused.dict");
    d.get<double>("dp");
    d.subDict("sub").get<int>("used");
    EXPECT_EQ(d.unusedKeys(), (std::vector<std::string>{"dpp", "sub.unused", "never"}));
    EXPECT_EQ(d.unusedKeys(false), (std::vector<std::string>{"dpp", "never"}));
}

TEST(DictionaryParsing, unusedEntriesSayWhereAndWhatTheyLikelyMisspell)
{
    const auto d = Dictionary::parse(R"(FoamFile { object x; }
kernal wendlandC2;
hByDP 1.3;
sub
{
    tpye laminar;
}
colour red;
)",
                                     "parsing/misspelt.dict");
    EXPECT_EQ(d.getOrDefault<std::string>("kernel", "cubicSpline"), "cubicSpline");
    EXPECT_EQ(d.getOrDefault<double>("hByDp", 2), 2);
    EXPECT_EQ(d.subDict("sub").getOrDefault<std::string>("type", "artificial"), "artificial");
    const auto u = d.unusedEntries();
    ASSERT_EQ(u.size(), 4u);
    EXPECT_EQ(u[0].key, "kernal");
    EXPECT_EQ(u[0].line, 2);
    EXPECT_EQ(u[0].file, "parsing/misspelt.dict");
    EXPECT_EQ(u[0].suggestion, "kernel");
    EXPECT_EQ(u[1].key, "hByDP");
    EXPECT_EQ(u[1].line, 3);
    EXPECT_EQ(u[1].suggestion, "hByDp") << "case is ignored";
    EXPECT_EQ(u[2].key, "sub.tpye");
    EXPECT_EQ(u[2].line, 6);
    EXPECT_EQ(u[2].suggestion, "type");
    EXPECT_EQ(u[3].key, "colour");
    EXPECT_EQ(u[3].line, 8);
    EXPECT_EQ(u[3].suggestion, "") << "nothing asked for is near";
}

TEST(DictionaryParsing, writeAndParseRoundTrip)
{
    const auto d = Dictionary::parse(R"(
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      roundTrip;
}
dp          0.01;
n           42;
negExp      -1.5e-3;
model       wendland;
name        "two \"quoted\" words // not a comment";
path        "a\\b";
g           (0 -9.81 0);
flags       (yes no on off true false);
sized       3(1 2 3);
uniform     2{0.5};
empty       0();
nested      ((1 2) (3 4));
nu          [0 2 -1 0 0 0 0] 1e-6;
rho         rho [kg/m^3] 1000;
"(left|right)Wall" { type wall; }
novalue     ;
functions   ( { type probes; n 2; } named { type "forces"; patches (a b); } );
outer
{
    inner
    {
        deepest { x 1; }
        list ((0 0 0) (1 1 1));
    }
    s "with ; and { and }";
}
)",
                                     "parsing/roundTrip.dict");
    const std::string text = written(d);
    const auto r = Dictionary::parse(text, "parsing/roundTrip.written");

    EXPECT_EQ(r.keys(), d.keys());
    EXPECT_EQ(r.subDict("FoamFile").get<std::string>("object"), "roundTrip");
    EXPECT_DOUBLE_EQ(r.get<double>("dp"), 0.01);
    EXPECT_EQ(r.get<int>("n"), 42);
    EXPECT_DOUBLE_EQ(r.get<double>("negExp"), -1.5e-3);
    EXPECT_EQ(r.get<std::string>("model"), "wendland");
    EXPECT_EQ(r.get<std::string>("name"), "two \"quoted\" words // not a comment");
    EXPECT_EQ(r.get<std::string>("path"), "a\\b");
    EXPECT_EQ(r.get<Vector>("g"), Vector(0, -9.81, 0));
    EXPECT_EQ(r.get<std::vector<bool>>("flags"), (std::vector<bool>{true, false, true, false, true, false}));
    EXPECT_EQ(r.get<std::vector<int>>("sized"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(r.get<std::vector<double>>("uniform"), (std::vector<double>{0.5, 0.5}));
    EXPECT_TRUE(r.get<std::vector<double>>("empty").empty());
    EXPECT_EQ(r.get<std::vector<std::vector<int>>>("nested"), (std::vector<std::vector<int>>{{1, 2}, {3, 4}}));
    EXPECT_DOUBLE_EQ(r.getDimensioned<double>("nu", dimensions::kinematicViscosity), 1e-6);
    EXPECT_DOUBLE_EQ(r.getDimensioned<double>("rho", dimensions::density), 1000.0);
    EXPECT_EQ(r.subDict("leftWall").get<std::string>("type"), "wall");
    EXPECT_TRUE(r.lookupEntry("(left|right)Wall").isPattern());
    EXPECT_TRUE(r.lookupEntry("novalue").tokens().empty());
    const auto functions = r.getDictList("functions");
    ASSERT_EQ(functions.size(), 2u);
    EXPECT_EQ(functions[0].get<int>("n"), 2);
    EXPECT_EQ(functions[1].name(), "parsing/roundTrip.written.named");
    EXPECT_EQ(functions[1].get<std::string>("type"), "forces");
    EXPECT_EQ(functions[1].get<std::vector<std::string>>("patches"), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(r.subDict("outer").subDict("inner").subDict("deepest").get<int>("x"), 1);
    EXPECT_EQ(r.subDict("outer").subDict("inner").get<std::vector<Vector>>("list"),
              (std::vector<Vector>{{0, 0, 0}, {1, 1, 1}}));
    EXPECT_EQ(r.subDict("outer").get<std::string>("s"), "with ; and { and }");

    // Writing is stable: writing the re-read dictionary gives the same text.
    EXPECT_EQ(written(r), text);
    // It looks like OpenFOAM: keyword, padding, value, ';' and braces on their own lines.
    EXPECT_NE(text.find("dp"), std::string::npos);
    EXPECT_NE(text.find("0.01;\n"), std::string::npos) << text;
    EXPECT_NE(text.find("outer\n{\n    inner\n    {\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\"(left|right)Wall\"\n{\n"), std::string::npos) << text;
    EXPECT_NE(text.find("nu"), std::string::npos);
    EXPECT_NE(text.find("[0 2 -1 0 0 0 0] 1e-6;"), std::string::npos) << text;
    EXPECT_NE(text.find("3(1 2 3);"), std::string::npos) << text;
}
