#include <gtest/gtest.h>

#include "rfid_core/CommandLine.h"

using namespace rfid_core;

namespace {
CommandLine makeCli() {
  CommandLine cl("tool", "does things");
  cl.option("bag", "input bag", "", true);
  cl.option("dims", "2 or 3", "3");
  cl.option("extent", "six numbers", "-2,8,-4,4,-2,2");
  cl.option("exclude", "epcs", "");
  cl.flag("quiet", "say less");
  return cl;
}
}  // namespace

TEST(CommandLine, ParsesOptionsFlagsAndDefaults) {
  CommandLine cl = makeCli();
  const char* argv[] = {"tool", "--bag", "a.bag", "--dims=2", "--exclude", "AA, BB,,CC", "--quiet"};
  ASSERT_TRUE(cl.parse(7, argv));
  EXPECT_EQ(cl.get("bag"), "a.bag");
  EXPECT_EQ(cl.getInt("dims", 2, 3), 2);
  EXPECT_TRUE(cl.given("quiet"));
  EXPECT_FALSE(cl.given("extent"));
  EXPECT_EQ(cl.getDoubles("extent", 6), (std::vector<double>{-2, 8, -4, 4, -2, 2}));
  EXPECT_EQ(cl.getList("exclude"), (std::vector<std::string>{"AA", "BB", "CC"}));
  EXPECT_NE(cl.help().find("--dims <value>"), std::string::npos);
}

TEST(CommandLine, RefusesBadInput) {
  {
    CommandLine cl = makeCli();
    const char* argv[] = {"tool", "--bag", "a.bag", "--colour", "red"};
    EXPECT_THROW(cl.parse(5, argv), CommandLineError);
  }
  {
    CommandLine cl = makeCli();
    const char* argv[] = {"tool", "--dims", "2"};
    EXPECT_THROW(cl.parse(3, argv), CommandLineError);  // --bag missing
  }
  {
    CommandLine cl = makeCli();
    const char* argv[] = {"tool", "--bag"};
    EXPECT_THROW(cl.parse(2, argv), CommandLineError);
  }
  {
    CommandLine cl = makeCli();
    const char* argv[] = {"tool", "--bag", "x", "--dims", "4", "--extent", "1,2"};
    ASSERT_TRUE(cl.parse(7, argv));
    try {
      cl.getInt("dims", 2, 3);
      FAIL();
    } catch (const CommandLineError& e) {
      EXPECT_NE(std::string(e.what()).find("--dims must be an integer in [2, 3], got '4'"), std::string::npos);
    }
    EXPECT_THROW(cl.getDoubles("extent", 6), CommandLineError);
  }
  {
    CommandLine cl = makeCli();
    const char* argv[] = {"tool", "--help"};
    EXPECT_FALSE(cl.parse(2, argv));
  }
}
