#include "ooe/runner/cli/args.h"

#include <gtest/gtest.h>

#include "ooe/common/status.h"

namespace ooe::cli {
namespace {

TEST(Args, ParsesOptionsFlagsAndPositionals) {
  const char* argv[] = {"sweep", "s.yaml", "--jobs", "4", "--out=dir", "--resume"};
  Args a(6, const_cast<char**>(argv), {"resume"});
  EXPECT_EQ(a.positional(0, "SWEEP"), "s.yaml");
  EXPECT_EQ(a.getInt("jobs", 1), 4);
  EXPECT_EQ(a.require("out"), "dir");
  EXPECT_TRUE(a.has("resume"));
  EXPECT_FALSE(a.has("shard"));
  EXPECT_THROW(a.require("shard"), InputError);
  EXPECT_THROW(a.allowOnly({"jobs", "out"}), InputError);
  EXPECT_NO_THROW(a.allowOnly({"jobs", "out", "resume"}));
}

TEST(Args, BadNumbersAreInputErrors) {
  const char* argv[] = {"run", "--seed", "x3"};
  Args a(3, const_cast<char**>(argv));
  EXPECT_THROW(a.getInt("seed", 0), InputError);
  EXPECT_THROW(parseNumberList("1,2,x", 3, "--pose"), InputError);
  EXPECT_THROW(parseNumberList("1,2", 3, "--pose"), InputError);
  EXPECT_EQ(parseNumberList("1,2.5,-3", 3, "--pose")[1], 2.5);
}

TEST(Args, StrayPositionalsAndMisspeltOptionsAreErrorsWhereverTheyStand) {
  const char* extra[] = {"sweep", "s.yaml", "--out", "d", "planner.object_gain_factor=0,3000"};
  Args a(5, const_cast<char**>(extra));
  EXPECT_NO_THROW(a.allowOnly({"out"}));  // No limit given: the command takes any number.
  try {
    a.allowOnly({"out"}, 1);
    FAIL() << "a second positional passed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unexpected argument 'planner.object_gain_factor=0,3000'"),
              std::string::npos)
        << e.what();
  }
  // A misspelt flag at the end is an unknown option, not "needs a value".
  const char* typo_last[] = {"sweep", "s.yaml", "--out", "d", "--resmue"};
  Args b(5, const_cast<char**>(typo_last), {"resume"});
  try {
    b.allowOnly({"out", "resume"}, 1);
    FAIL() << "--resmue passed";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown option --resmue");
  }
  // A known option given last without its value: named, at allowOnly() or when read.
  const char* no_value[] = {"run", "s.yaml", "--seed"};
  Args c(3, const_cast<char**>(no_value));
  try {
    c.allowOnly({"seed"}, 1);
    FAIL() << "--seed without a value passed";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "option --seed needs a value");
  }
  EXPECT_THROW(c.getInt("seed", 1), InputError);
}

TEST(Args, NonFiniteAndOutOfRangeNumbersAreInputErrors) {
  for (const char* bad : {"inf", "-inf", "nan", "1e309"}) {
    const char* argv[] = {"run", "--minutes", bad};
    Args a(3, const_cast<char**>(argv));
    EXPECT_THROW(a.getDouble("minutes", 0), InputError) << bad;
  }
  EXPECT_THROW(parsePose("nan,1,1,0", "--pose"), InputError);
  EXPECT_THROW(parsePose("1,inf,1,0", "--pose"), InputError);
  EXPECT_THROW(parsePose("1e308,1,1,0", "--pose"), InputError);
  EXPECT_THROW(parsePose("1,1,1,1e308", "--pose"), InputError);
  EXPECT_EQ(parsePose("-10000,2.5,1.2,-360", "--pose")[0], -10000.0);
}

}  // namespace
}  // namespace ooe::cli
