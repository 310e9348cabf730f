#include "Dictionary.H"
#include "error.H"

#include <gtest/gtest.h>

using namespace sph;

TEST(Dictionary, readsScalarsWordsVectorsAndSwitches)
{
    const auto d = Dictionary::parse(R"(
FoamFile { version 2.0; format ascii; class dictionary; object test; }
// a comment
dp      0.01;   /* block
comment */
n       42;
model   wendland;
name    "two words";
g       (0 -9.81 0);
flag    yes;
off1    off;
)", "test");
    EXPECT_DOUBLE_EQ(d.get<double>("dp"), 0.01);
    EXPECT_EQ(d.get<int>("n"), 42);
    EXPECT_EQ(d.get<std::string>("model"), "wendland");
    EXPECT_EQ(d.get<std::string>("name"), "two words");
    EXPECT_EQ(d.get<Vector>("g"), Vector(0, -9.81, 0));
    EXPECT_TRUE(d.get<bool>("flag"));
    EXPECT_FALSE(d.get<bool>("off1"));
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("class"), "dictionary");
    EXPECT_EQ(d.getOrDefault<double>("missing", 3.5), 3.5);
}
