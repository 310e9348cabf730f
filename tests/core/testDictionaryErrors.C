// Malformed input: every error is a FatalIOError that names the right file,
// line and keyword, says what is wrong, and reports in the FOAM format.
#include "Dictionary.H"
#include "error.H"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

using namespace sph;

namespace
{

const std::string dataDir = SPH_TEST_DATA_DIR;

struct BadInput
{
    const char* name;       // test name; the text is parsed as data/errors/<name>.dict
    std::string text;
    // What to do with the parsed dictionary; empty when parsing itself must fail.
    std::function<void(const Dictionary&)> use;
    int line;
    std::string keyword;
    std::vector<std::string> inMessage;
    std::string file = "";  // file of the error, relative to data/errors; "" for the case's own
};

void PrintTo(const BadInput& c, std::ostream* os)
{
    *os << c.name;
}

const auto positive = [](const double& v) { return v > 0; };

const std::vector<BadInput> badInputs{
    // ---- structure
    {"missingSemicolonAtEndOfFile", "a 1;\nb 2;\nc 3", nullptr, 3, "c", {"'c'", "not terminated by ';'"}},
    {"missingSemicolonAtEndOfFileMultiLine", "a 1;\nc\n    3\n", nullptr, 2, "c", {"'c'", "end of the file"}},
    {"missingSemicolonBeforeNextKeyword", "a 1;\ndp 0.01\nrho 1000;\n",
     [](const Dictionary& d) { d.get<double>("dp"); }, 3, "dp",
     {"'dp'", "extra input", "rho", "missing ';'"}},
    {"missingSemicolonBeforeSubDictionary", "a 1\nsub { b 2; }\n", nullptr, 1, "a", {"'a'", "not terminated"}},
    {"missingSemicolonBeforeBrace", "a 1;\nsub\n{\n    b 1;\n    c 2\n}\n", nullptr, 5, "c",
     {"'c'", "before '}'"}},
    {"unclosedBrace", "a 1;\nsub\n{\n    b 2;\n    inner { c 3; }\n", nullptr, 3, "sub",
     {"sub", "opened at line 3", "not closed"}},
    {"unclosedBraceOfPatternKeyword", "a 1;\n\"wall.*\"\n{\n    type wall;\n", nullptr, 3, "wall.*",
     {"wall.*", "not closed"}},
    {"strayClosingBrace", "a 1;\nsub { b 2; }\n}\nc 3;\n", nullptr, 3, "}", {"Unexpected '}'"}},
    {"unclosedParenthesis", "a 1;\npts\n(\n    (0 0 0)\n    (1 1 1);\nb 2;\n", nullptr, 3, "pts",
     {"'(' opened at line 3", "'pts'", "never closed"}},
    {"unmatchedParenthesis", "a 1;\nv (1 2 3));\n", nullptr, 2, "v", {"Unmatched ')'", "'v'"}},
    {"mismatchedBracketForParenthesis", "a 1;\nv (1 2\n   3];\n", nullptr, 3, "v",
     {"']'", "'(' opened at line 2", "expected ')'"}},
    {"mismatchedBraceForParenthesis", "a 1;\nv\n(\n    1 2\n};\n", nullptr, 5, "v", {"'}'", "expected ')'"}},
    {"unclosedSquareBracket", "nu [0 2 -1 0 0 0 0 1e-6;\nrho 1;\n", nullptr, 1, "nu",
     {"'[' opened at line 1", "never closed"}},
    {"unterminatedString", "a 1;\nname \"abc\ndef;\nb 2;\n", nullptr, 2, "name",
     {"Unterminated string", "line 2"}},
    {"unterminatedStringInSubDictionary", "sub\n{\n    a 1;\n    label \"x;\n}\n", nullptr, 4, "label",
     {"Unterminated string"}},
    {"unterminatedStringInList", "a 1;\nnames\n(\n    one\n    \"two;\n);\n", nullptr, 5, "names",
     {"Unterminated string"}},
    {"unterminatedStringAfterDirective", "a 1;\n#remove a\nb \"abc\n", nullptr, 3, "b", {"Unterminated string"}},
    {"unterminatedStringAfterSubDictionary", "sub { x 1; }\nc \"abc\n", nullptr, 2, "c", {"Unterminated string"}},
    {"unterminatedStringInUniformList", "a 1;\nl 3{\"abc};\n", nullptr, 2, "l", {"Unterminated string"}},
    {"unterminatedStringInListOfDictionaries", "f\n(\n    { a \"x; }\n);\n", nullptr, 3, "f",
     {"Unterminated string"}},
    {"unterminatedStringAfterMacroMerge", "a { x 1; }\n$a\nb \"abc\n", nullptr, 3, "b", {"Unterminated string"}},
    {"unterminatedStringAsKeyword", "a 1;\n\"abc\n", nullptr, 2, "", {"Unterminated string"}},
    {"unterminatedComment", "a 1;\nb 2 /* comment\nnever closed;\n", nullptr, 2, "b",
     {"Unterminated /* comment", "line 2"}},
    {"unterminatedCommentBetweenEntries", "a 1;\n\n/* comment\nb 2;\n", nullptr, 3, "",
     {"Unterminated /* comment"}},
    {"unterminatedMacroBraces", "a 1;\nb ${a;\nc 2;\n", nullptr, 2, "b", {"Unterminated ${"}},
    {"keywordWithoutValueAtEndOfFile", "a 1;\nb 2;\nlonely", nullptr, 3, "lonely", {"'lonely'", "no value"}},
    {"numberWhereKeywordExpected", "a 1;\n42 b;\n", nullptr, 2, "42", {"Expected a keyword", "number 42"}},
    {"parenthesisWhereKeywordExpected", "a 1;\n\n(b);\n", nullptr, 3, "(", {"Expected a keyword", "'('"}},

    // ---- directives
    {"includeMissingFile", "a 1;\n\n#include \"noSuchFile.inc\"\nb 2;\n", nullptr, 3, "#include",
     {"Cannot open included file", "noSuchFile.inc"}},
    {"includeWithoutFileName", "a 1;\n#include\n", nullptr, 2, "#include", {"#include needs a file name"}},
    {"includeFollowedBySemicolon", "a 1;\n\n#include ;\n", nullptr, 3, "#include", {"needs a file name"}},
    {"includeIfPresentWithoutFileName", "a 1;\n#includeIfPresent\n", nullptr, 2, "#includeIfPresent",
     {"needs a file name"}},
    {"removeWithoutKeyword", "a 1;\n#remove\n", nullptr, 2, "#remove", {"#remove needs a keyword"}},
    {"includeWithUnsetEnvironmentVariable", "a 1;\n#include \"$SPH_DICT_TEST_UNSET_VARIABLE/x.inc\"\n",
     nullptr, 2, "#include", {"SPH_DICT_TEST_UNSET_VARIABLE", "not set"}},
    {"unknownDirective", "a 1;\n\n#foo \"x\"\n", nullptr, 3, "#foo", {"Unknown directive #foo"}},
    {"unknownDirectiveInIncludedFile", "a 1;\n#include \"unknownDirective.inc\"\n", nullptr, 3, "#inclde",
     {"Unknown directive #inclde"}, "unknownDirective.inc"},
    {"includeCycle", "a 1;\n#include \"selfInclude.dict\"\n", nullptr, 2, "#include",
     {"nested deeper than", "selfInclude.dict"}, "selfInclude.dict"},
    {"unclosedBraceInIncludedFile", "outer\n{\n    #include \"unclosedBrace.inc\"\n}\n", nullptr, 3, "sub",
     {"opened at line 3", "not closed"}, "unclosedBrace.inc"},
    {"missingSemicolonInIncludedFile", "a 1;\n#include \"missingSemicolon.inc\"\n", nullptr, 3, "y",
     {"'y'", "not terminated by ';'"}, "missingSemicolon.inc"},
    {"unterminatedStringInIncludedFile", "a 1;\nsub\n{\n    #include \"unterminatedString.inc\"\n}\n", nullptr,
     2, "label", {"Unterminated string"}, "unterminatedString.inc"},

    // ---- macros
    {"undefinedMacro", "a 1;\nb $nope;\n", nullptr, 2, "b", {"Undefined macro $nope", "'b'"}},
    {"undefinedScopedMacro", "a { x 1; }\nb\n(\n    $a.nope\n);\n", nullptr, 4, "b", {"Undefined macro $a.nope"}},
    {"undefinedTopMacro", "x 1;\nsub\n{\n    c $:nope;\n}\n", nullptr, 4, "c", {"Undefined macro $:nope"}},
    {"topMacroIsNotSearchedInner", "a 1;\nsub\n{\n    x 1;\n    c $:x;\n}\n", nullptr, 5, "c", {"$:x"}},
    {"undefinedParentMacro", "x 1;\nsub\n{\n    y $..nope;\n}\n", nullptr, 4, "y", {"$..nope"}},
    {"undefinedMacroInString", "a 1;\ns \"value $nope here\";\n", nullptr, 2, "s", {"$nope", "'s'"}},
    {"undefinedBracedMacroInString", "a 1;\ns \"${a.nope}\";\n", nullptr, 2, "s", {"$a.nope"}},
    {"dictionaryMacroInsideValue", "d { x 1; }\nv (1\n   $d 2);\n", nullptr, 3, "v",
     {"$d", "names a dictionary"}},
    {"primitiveMacroAtKeywordPosition", "x 1;\nsub\n{\n    $x;\n}\n", nullptr, 4, "$x",
     {"$x", "must name a dictionary"}},
    {"undefinedMacroAtKeywordPosition", "a 1;\n$nope;\n", nullptr, 2, "$nope", {"Undefined macro $nope"}},
    {"macroValueErrorPointsAtItsUse", "a abc;\nb\n    $a;\n", [](const Dictionary& d) { d.get<double>("b"); }, 3,
     "b", {"a number", "word 'abc'"}},

    // ---- look-up
    {"missingKeyword", "a 1;\nsub {\n    b 2;\n}\n",
     [](const Dictionary& d) { d.subDict("sub").get<double>("c"); }, 2, "c", {"'c'", "undefined", "b"}},
    {"missingTopLevelKeyword", "a 1;\nb 2;\n", [](const Dictionary& d) { d.get<double>("dp"); }, 1, "dp",
     {"'dp'", "undefined", "a b"}},
    {"subDictOnPrimitiveEntry", "a 1;\nb 2;\n", [](const Dictionary& d) { d.subDict("b"); }, 2, "b",
     {"'b'", "sub-dictionary"}},
    {"getOnDictionaryEntry", "a 1;\nsub { x 1; }\n", [](const Dictionary& d) { d.get<double>("sub"); }, 2, "sub",
     {"'sub'", "is a dictionary"}},
    {"getOnPatternMatchedDictionary", "a 1;\n\".*Coeffs\" { x 1; }\n",
     [](const Dictionary& d) { d.get<double>("wendlandCoeffs"); }, 2, "wendlandCoeffs", {"is a dictionary"}},

    // ---- values
    {"wordWhereNumberExpected", "a 1;\ndp abc;\n", [](const Dictionary& d) { d.get<double>("dp"); }, 2, "dp",
     {"expected a number", "word 'abc'"}},
    {"malformedNumber", "a 1;\ndp 1.2.3;\n", [](const Dictionary& d) { d.get<double>("dp"); }, 2, "dp",
     {"expected a number", "1.2.3"}},
    {"numberOutOfIntRange", "a 1;\nn\n    3000000000;\n", [](const Dictionary& d) { d.get<int>("n"); }, 3, "n",
     {"integer", "3000000000"}},
    {"numberOutOfLongRange", "n 1e19;\n", [](const Dictionary& d) { d.get<long>("n"); }, 1, "n",
     {"integer", "1e19"}},
    {"realWhereIntegerExpected", "a 1;\nn 2.5;\n", [](const Dictionary& d) { d.get<int>("n"); }, 2, "n",
     {"an integer", "2.5"}},
    {"badSwitchWord", "a 1;\nflag maybe;\n", [](const Dictionary& d) { d.get<bool>("flag"); }, 2, "flag",
     {"switch", "maybe"}},
    {"stringWhereWordExpected", "a 1;\nm (wendland);\n", [](const Dictionary& d) { d.get<std::string>("m"); }, 2,
     "m", {"a word or string", "'('"}},
    {"vectorWithTwoComponents", "a 1;\ng (0 -9.81);\n", [](const Dictionary& d) { d.get<Vector>("g"); }, 2, "g",
     {"'g'", "2 components"}},
    {"vectorWithWordComponent", "g (0\n   x 0);\n", [](const Dictionary& d) { d.get<Vector>("g"); }, 2, "g",
     {"vector component 2", "word 'x'"}},
    {"vectorWithFourComponents", "g (0 1 2\n   3);\n", [](const Dictionary& d) { d.get<Vector>("g"); }, 2, "g",
     {"more than 3 components"}},
    {"vectorWithoutParentheses", "a 1;\ng 0 0 0;\n", [](const Dictionary& d) { d.get<Vector>("g"); }, 2, "g",
     {"a vector", "number 0"}},
    {"listSizeMismatch", "a 1;\nl 3\n(\n    1 2\n);\n", [](const Dictionary& d) { d.get<std::vector<double>>("l"); },
     3, "l", {"declares 3", "holds 2"}},
    {"uniformListWithoutValue", "a 1;\nl\n    3{};\n",
     [](const Dictionary& d) { d.get<std::vector<double>>("l"); }, 3, "l", {"a number", "'}'"}},
    {"uniformListWithTwoValues", "l 3{1\n   2};\n", [](const Dictionary& d) { d.get<std::vector<double>>("l"); },
     2, "l", {"'}'", "number 2"}},
    {"negativeListSize", "a 1;\nl -2(1 2);\n", [](const Dictionary& d) { d.get<std::vector<double>>("l"); }, 2,
     "l", {"-2", "non-negative integer"}},
    {"hugeListSize", "a 1;\nl 99999999999999999999(1 2);\n",
     [](const Dictionary& d) { d.get<std::vector<double>>("l"); }, 2, "l", {"99999999999999999999", "non-negative"}},
    {"hugeUniformListSize", "a 1;\nl\n    99999999999999999999{1};\n",
     [](const Dictionary& d) { d.get<std::vector<double>>("l"); }, 3, "l", {"99999999999999999999", "non-negative"}},
    {"realListSize", "l 2.5(1 2);\n", [](const Dictionary& d) { d.get<std::vector<double>>("l"); }, 1, "l",
     {"2.5", "non-negative integer"}},
    {"listElementOfWrongType", "a 1;\nl (1 2\n   three);\n",
     [](const Dictionary& d) { d.get<std::vector<double>>("l"); }, 3, "l", {"a number", "word 'three'"}},
    {"entryWithNoValue", "a 1;\ndp ;\n", [](const Dictionary& d) { d.get<double>("dp"); }, 2, "dp",
     {"'dp'", "no value"}},
    {"extraTokensAfterValue", "a 1;\ndp 0.01 0.02;\n", [](const Dictionary& d) { d.get<double>("dp"); }, 2, "dp",
     {"extra input", "number 0.02"}},

    // ---- checks and choices
    {"getCheckFails", "a 1;\ndp -0.01;\n",
     [](const Dictionary& d) { d.getCheck<double>("dp", positive, "positive"); }, 2, "dp",
     {"'dp'", "must be positive", "-0.01"}},
    {"getCheckFailsOnPatternEntry", "a 1;\n\"p.*\" -1;\n",
     [](const Dictionary& d) { d.getCheck<double>("pIn", positive, "positive"); }, 2, "pIn",
     {"must be positive", "-1"}},
    {"getChoiceUnknownWord", "a 1;\nkernel gaussan;\n",
     [](const Dictionary& d) { d.getChoice("kernel", {"wendland", "cubicSpline", "quinticSpline"}); }, 2,
     "kernel", {"gaussan", "wendland", "cubicSpline", "quinticSpline", "3"}},

    // ---- dimensions
    {"dimensionMismatch", "a 1;\nnu  [0 2 -2 0 0 0 0] 1e-6;\n",
     [](const Dictionary& d) { d.getDimensioned<double>("nu", dimensions::kinematicViscosity); }, 2, "nu",
     {"[0 2 -2 0 0 0 0]", "[0 2 -1 0 0 0 0]"}},
    {"dimensionMismatchInUnits", "a 1;\nrho\n    [kg/m^2] 1000;\n",
     [](const Dictionary& d) { d.getDimensioned<double>("rho", dimensions::density); }, 3, "rho",
     {"[1 -2 0 0 0 0 0]", "[1 -3 0 0 0 0 0]"}},
    {"malformedDimensions", "a 1;\nnu [0 2 -1] 1e-6;\n",
     [](const Dictionary& d) { d.getDimensioned<double>("nu", dimensions::kinematicViscosity); }, 2, "nu",
     {"5 or 7 exponents, found 3", "'nu'"}},
    {"unknownUnit", "a 1;\nnu [furlong^2/s] 1;\n",
     [](const Dictionary& d) { d.getDimensioned<double>("nu", dimensions::kinematicViscosity); }, 2, "nu",
     {"unknown unit 'furlong'"}},
    {"dimensionedWithoutValue", "a 1;\nnu [0 2 -1 0 0 0 0];\n",
     [](const Dictionary& d) { d.getDimensioned<double>("nu", dimensions::kinematicViscosity); }, 2, "nu",
     {"a number", "the entry ends"}},

    // ---- lists of dictionaries
    {"getDictListWithNonDictionary", "functions\n(\n    { type a; }\n    3\n);\n",
     [](const Dictionary& d) { d.getDictList("functions"); }, 4, "functions",
     {"must hold dictionaries", "number 3"}},
    {"getDictListOfNonList", "a 1;\nfunctions none;\n", [](const Dictionary& d) { d.getDictList("functions"); },
     2, "functions", {"'('", "word 'none'"}},
    {"getDictListWithMalformedEntry", "functions\n(\n    {\n        type a\n    }\n);\n",
     [](const Dictionary& d) { d.getDictList("functions"); }, 4, "type", {"'type'", "not terminated by ';'"}},
    {"getDictListWithTrailingInput", "functions\n(\n    { type a; }\n)\nextra;\n",
     [](const Dictionary& d) { d.getDictList("functions"); }, 5, "functions", {"word 'extra'"}},
};

class DictionaryErrors : public ::testing::TestWithParam<BadInput>
{
};

TEST_P(DictionaryErrors, namesFileLineAndKeyword)
{
    const BadInput& c = GetParam();
    const std::string file = dataDir + "/errors/" + c.name + ".dict";
    const std::string expectedFile = c.file.empty() ? file : dataDir + "/errors/" + c.file;

    std::optional<FatalIOError> err;
    try
    {
        if (c.use)
        {
            Dictionary d;
            // The error must come from the use, not from parsing.
            ASSERT_NO_THROW(d = Dictionary::parse(c.text, file));
            c.use(d);
        }
        else
        {
            Dictionary::parse(c.text, file);
        }
    }
    catch (const FatalIOError& e)
    {
        err = e;
    }
    ASSERT_TRUE(err.has_value()) << "no FatalIOError for:\n" << c.text;
    const FatalIOError& e = *err;
    EXPECT_EQ(e.file(), expectedFile) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.keyword(), c.keyword) << e.what();
    for (const std::string& part : c.inMessage)
    {
        EXPECT_NE(e.message().find(part), std::string::npos) << "'" << part << "' not in: " << e.message();
    }
    const std::string report = e.report();
    EXPECT_NE(report.find("--> FOAM FATAL IO ERROR:"), std::string::npos) << report;
    EXPECT_NE(report.find(e.message()), std::string::npos) << report;
    EXPECT_NE(report.find("file: " + expectedFile + " at line " + std::to_string(c.line) + "."), std::string::npos)
        << report;
    if (!c.keyword.empty())
    {
        EXPECT_NE(report.find("keyword: " + c.keyword), std::string::npos) << report;
    }
    EXPECT_NE(report.find("FOAM exiting"), std::string::npos) << report;
    // what() carries the place too.
    const std::string what = e.what();
    EXPECT_NE(what.find(expectedFile), std::string::npos) << what;
    EXPECT_NE(what.find("line " + std::to_string(c.line)), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(Malformed, DictionaryErrors, ::testing::ValuesIn(badInputs),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

} // namespace

// ---------------------------------------------------------------------------
// errors from real files

TEST(DictionaryErrorsFromFiles, includeCycleOfReadFile)
{
    const std::string path = dataDir + "/errors/selfInclude.dict";
    try
    {
        Dictionary::read(path);
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.keyword(), "#include");
        EXPECT_NE(e.message().find("a file including itself"), std::string::npos) << e.message();
    }
}

TEST(DictionaryErrorsFromFiles, readFileThenBadValue)
{
    const std::string path = dataDir + "/errors/readNumber.dict";
    const auto d = Dictionary::read(path);
    EXPECT_DOUBLE_EQ(d.get<double>("dp"), 0.01);
    try
    {
        d.get<double>("rho");
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.keyword(), "rho");
        const std::string r = e.report();
        EXPECT_NE(r.find("FOAM FATAL IO ERROR"), std::string::npos);
        EXPECT_NE(r.find(path), std::string::npos);
        EXPECT_NE(r.find("line 3"), std::string::npos);
    }
}

TEST(DictionaryErrorsFromFiles, errorInIncludedSubDictionaryNamesTheIncludedFile)
{
    const auto d = Dictionary::parse("solver\n{\n    #include \"../include/sub/solver.inc\"\n}\n",
                                     dataDir + "/errors/includedValue.dict");
    try
    {
        d.subDict("solver").get<Vector>("nIter");
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), dataDir + "/errors/../include/sub/solver.inc");
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.keyword(), "nIter");
    }
}

TEST(DictionaryErrorsFromFiles, getChoiceListsEveryValidName)
{
    const auto d = Dictionary::parse("kernel gaussan;\n", "errors/choice.dict");
    try
    {
        d.getChoice("kernel", {"wendland", "cubicSpline", "quinticSpline"});
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        // OpenFOAM's layout: a count, then one name a line in parentheses.
        EXPECT_NE(e.message().find("3\n(\n    wendland\n    cubicSpline\n    quinticSpline\n)"), std::string::npos)
            << e.message();
        EXPECT_NE(e.message().find("Unknown kernel 'gaussan'"), std::string::npos) << e.message();
    }
}

TEST(DictionaryErrorsFromFiles, setWithMalformedValueNamesTheKeyword)
{
    Dictionary d;
    try
    {
        d.set("label", "(1 \"abc");
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.keyword(), "label");
        EXPECT_EQ(e.file(), "<set label>");
        EXPECT_EQ(e.line(), 1);
        EXPECT_NE(e.message().find("Unterminated string"), std::string::npos) << e.message();
    }
    EXPECT_FALSE(d.found("label"));
}
