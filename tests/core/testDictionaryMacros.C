// $macro expansion: $name, ${name}, $a.b, $:a.b, $..a, macros in lists and
// strings, and dictionary merge ($dict;) and copy (key $dict;).
#include "Dictionary.H"
#include "error.H"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace sph;

TEST(DictionaryMacros, plainAndBracedNames)
{
    const auto d = Dictionary::parse(R"(
H       0.5;
model   wendland;
g       (0 -9.81 0);
h       $H;
h2      ${H};
kernel  $model;
gravity $g;
twice   ($H ${H});
)",
                                     "macros/plain.dict");
    EXPECT_DOUBLE_EQ(d.get<double>("h"), 0.5);
    EXPECT_DOUBLE_EQ(d.get<double>("h2"), 0.5);
    EXPECT_EQ(d.get<std::string>("kernel"), "wendland");
    EXPECT_EQ(d.get<Vector>("gravity"), Vector(0, -9.81, 0));
    EXPECT_EQ(d.get<std::vector<double>>("twice"), (std::vector<double>{0.5, 0.5}));
    // The expanded tokens are placed where the macro is used.
    EXPECT_EQ(d.lookupEntry("gravity").line(), 8);
    EXPECT_EQ(d.lookupEntry("gravity").tokens().front().line, 8);
    EXPECT_EQ(d.lookupEntry("gravity").valueText(), "(0 -9.81 0)");
}

TEST(DictionaryMacros, macroInsideList)
{
    const auto d = Dictionary::parse(R"(
y       0.25;
L       2;
v       (0 $y 0);
pts     (($L 0 0) (0 $L 0) (0 0 ${L}));
sized   3(1 $L 3);
uniform 2{$y};
)",
                                     "macros/list.dict");
    EXPECT_EQ(d.get<Vector>("v"), Vector(0, 0.25, 0));
    EXPECT_EQ(d.get<std::vector<Vector>>("pts"), (std::vector<Vector>{{2, 0, 0}, {0, 2, 0}, {0, 0, 2}}));
    EXPECT_EQ(d.get<std::vector<double>>("sized"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<double>>("uniform"), (std::vector<double>{0.25, 0.25}));
}

TEST(DictionaryMacros, scopedLookUp)
{
    const auto d = Dictionary::parse(R"(
L       2;
H       0.5;
geometry
{
    L       5;
    box
    {
        min (0 0 0);
        max ($L $H 1);      // L from geometry (5), H from the top (0.5)
        corner { x 7; }
    }
    inner
    {
        L       3;
        own     $L;         // 3: the innermost scope first
        parent  $..L;       // 5: geometry
        grand   $...L;      // 2: the top
        top     $:L;        // 2: the top
        outward $H;         // 0.5: searched outward
        bmin    $box.min;   // 'box' is found outward, in geometry
        deep    $box.corner.x;
        self    $.L;        // 3: this scope
    }
}
maxCopy $geometry.box.max;
xCopy   ${geometry.box.corner.x};
fromTop $:geometry.inner.own;
)",
                                     "macros/scoped.dict");
    const Dictionary& inner = d.subDict("geometry").subDict("inner");
    EXPECT_EQ(d.subDict("geometry").subDict("box").get<Vector>("max"), Vector(5, 0.5, 1));
    EXPECT_EQ(inner.get<int>("own"), 3);
    EXPECT_EQ(inner.get<int>("parent"), 5);
    EXPECT_EQ(inner.get<int>("grand"), 2);
    EXPECT_EQ(inner.get<int>("top"), 2);
    EXPECT_DOUBLE_EQ(inner.get<double>("outward"), 0.5);
    EXPECT_EQ(inner.get<Vector>("bmin"), Vector(0, 0, 0));
    EXPECT_EQ(inner.get<int>("deep"), 7);
    EXPECT_EQ(inner.get<int>("self"), 3);
    EXPECT_EQ(d.get<Vector>("maxCopy"), Vector(5, 0.5, 1));
    EXPECT_EQ(d.get<int>("xCopy"), 7);
    EXPECT_EQ(d.get<int>("fromTop"), 3);
}

TEST(DictionaryMacros, macroRefersToTheValueAtThatPoint)
{
    // Macros are expanded while parsing, with what is defined so far.
    const auto d = Dictionary::parse(R"(
a 1;
b $a;
a 2;
c $a;
)",
                                     "macros/order.dict");
    EXPECT_EQ(d.get<int>("b"), 1);
    EXPECT_EQ(d.get<int>("c"), 2);
}

TEST(DictionaryMacros, macroInQuotedString)
{
    const auto d = Dictionary::parse(R"(
H       0.5;
L       2;
name    tank;
sub     { w 4; }
expr    "y > $H/2";
braced  "${L}m";
scoped  "x < $sub.w && y < $:L";
decimal "$L.5";
many    "$H $H $L";
noMacro "no macros here";
)",
                                     "macros/string.dict");
    EXPECT_EQ(d.get<std::string>("expr"), "y > 0.5/2");
    EXPECT_EQ(d.get<std::string>("braced"), "2m");
    EXPECT_EQ(d.get<std::string>("scoped"), "x < 4 && y < 2");
    // "$L.5" is $L followed by ".5" when "L.5" is not defined.
    EXPECT_EQ(d.get<std::string>("decimal"), "2.5");
    EXPECT_EQ(d.get<std::string>("many"), "0.5 0.5 2");
    EXPECT_EQ(d.get<std::string>("noMacro"), "no macros here");
    // The entry stays a string.
    EXPECT_TRUE(d.lookupEntry("expr").tokens().front().isString());
}

TEST(DictionaryMacros, dictionaryMergeAtKeywordPositionThenOverride)
{
    const auto d = Dictionary::parse(R"(
wallDefaults
{
    type        wall;
    nu          1e-6;
    coeffs      { a 1; b 2; }
}
inlet
{
    $wallDefaults;
    type        inlet;
    coeffs      { b 3; }
}
outlet
{
    type        outlet;
    $wallDefaults;              // merged after: overrides type
}
)",
                                     "macros/merge.dict");
    const Dictionary& inlet = d.subDict("inlet");
    EXPECT_EQ(inlet.get<std::string>("type"), "inlet");
    EXPECT_DOUBLE_EQ(inlet.get<double>("nu"), 1e-6);
    EXPECT_EQ(inlet.subDict("coeffs").get<int>("a"), 1);
    EXPECT_EQ(inlet.subDict("coeffs").get<int>("b"), 3);
    EXPECT_EQ(d.subDict("outlet").get<std::string>("type"), "wall");
    // The source is untouched.
    EXPECT_EQ(d.subDict("wallDefaults").get<std::string>("type"), "wall");
    EXPECT_EQ(d.subDict("wallDefaults").subDict("coeffs").get<int>("b"), 2);
}

TEST(DictionaryMacros, dictionaryMergeOfScopedAndTopNames)
{
    const auto d = Dictionary::parse(R"(
defaults { shared { k 1; } }
a
{
    b
    {
        $:defaults.shared;
        m 2;
    }
    c { ${defaults.shared}; }
}
)",
                                     "macros/mergeScoped.dict");
    EXPECT_EQ(d.subDict("a").subDict("b").get<int>("k"), 1);
    EXPECT_EQ(d.subDict("a").subDict("b").get<int>("m"), 2);
    EXPECT_EQ(d.subDict("a").subDict("c").get<int>("k"), 1);
}

TEST(DictionaryMacros, dictionaryMergeOfADictionaryHoldingItsOwnName)
{
    // Merging 'a' into the scope that holds 'a' replaces 'a' itself.
    const auto d = Dictionary::parse(R"(
a { a 1; b 2; }
$a;
)",
                                     "macros/mergeSelf.dict");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), 2);
}

TEST(DictionaryMacros, dictionaryCopyThenOverride)
{
    const auto d = Dictionary::parse(R"(
defaults
{
    type    wall;
    nu      1e-6;
    inner   { x 1; }
}
copy    $defaults;
copy
{
    nu      2e-6;
    inner   { y 2; }
}
plain   $defaults;
)",
                                     "macros/copy.dict");
    const Dictionary& c = d.subDict("copy");
    EXPECT_EQ(c.get<std::string>("type"), "wall");
    EXPECT_DOUBLE_EQ(c.get<double>("nu"), 2e-6);
    EXPECT_EQ(c.subDict("inner").get<int>("x"), 1);
    EXPECT_EQ(c.subDict("inner").get<int>("y"), 2);
    EXPECT_DOUBLE_EQ(d.subDict("defaults").get<double>("nu"), 1e-6);
    EXPECT_FALSE(d.subDict("defaults").subDict("inner").found("y"));
    const Dictionary& p = d.subDict("plain");
    EXPECT_EQ(p.get<std::string>("type"), "wall");
    EXPECT_EQ(p.name(), "macros/copy.dict.plain");
    // The copy is an entry at its own line, as a macro's tokens are.
    EXPECT_EQ(d.lookupEntry("plain").line(), 14);
    EXPECT_EQ(p.startLine(), 14);
}

TEST(DictionaryMacros, macroOfDimensionedEntry)
{
    const auto d = Dictionary::parse(R"(
nu      [0 2 -1 0 0 0 0] 1e-6;
nuCopy  $nu;
)",
                                     "macros/dimensioned.dict");
    EXPECT_DOUBLE_EQ(d.getDimensioned<double>("nuCopy", dimensions::kinematicViscosity), 1e-6);
}

TEST(DictionaryMacros, scopedNameThroughPatternDictionary)
{
    // "inlet.*" matches "inlet1" and, as a regex, "inlet1.u" as well: the
    // scoped name must still mean u inside the dictionary matching inlet1.
    const auto d = Dictionary::parse(R"(
"inlet.*"   { u 1; v (1 2 3); }
a.b         7;
a           { b 8; }
x           $inlet1.u;
y           $inlet2.v;
z           $a.b;           // a keyword spelt with its dot wins
)",
                                     "macros/patternScope.dict");
    EXPECT_EQ(d.get<int>("x"), 1);
    EXPECT_EQ(d.get<Vector>("y"), Vector(1, 2, 3));
    EXPECT_EQ(d.get<int>("z"), 7);
    ASSERT_NE(d.findScoped("inletA.u"), nullptr);
    EXPECT_EQ(d.findScoped("inletA.u")->valueText(), "1");
    EXPECT_EQ(d.findScoped("inletA.nope"), nullptr);
}

// The nearest dictionary that holds the first component decides, as in
// OpenFOAM: an inner "a" without "b" makes "$a.b" undefined even though an
// outer "a" has one.
TEST(DictionaryMacros, scopedLookupStopsAtTheNearestHead)
{
    const char* text = "a { b 1; }\ninner\n{\n    a { c 2; }\n    x $a.c;\n    y $a.b;\n}\n";
    try
    {
        sph::Dictionary::parse(text, "nearestHead");
        FAIL() << "$a.b resolved through the outer a";
    }
    catch (const sph::FatalIOError& e)
    {
        EXPECT_EQ(e.line(), 6);
        EXPECT_NE(e.message().find("$a.b"), std::string::npos) << e.message();
    }
    const auto d = sph::Dictionary::parse("a { b 1; }\ninner\n{\n    x $a.b;\n}\n", "outerHead");
    EXPECT_EQ(d.subDict("inner").get<int>("x"), 1);
}
