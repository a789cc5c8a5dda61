#include "runner/cli/args.h"

#include <gtest/gtest.h>

#include "common/status.h"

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

}  // namespace
}  // namespace ooe::cli
