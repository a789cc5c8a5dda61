#include "ooe/runner/cli/args.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ooe/common/status.h"
#include "ooe/scenarios/scenario.h"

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
  const char* extra[] = {"sweep", "s.yaml", "--out", "d", "planner.ours.object_gain_factor=0,3000"};
  Args a(5, const_cast<char**>(extra));
  EXPECT_NO_THROW(a.allowOnly({"out"}));  // No limit given: the command takes any number.
  try {
    a.allowOnly({"out"}, 1);
    FAIL() << "a second positional passed";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("unexpected argument 'planner.ours.object_gain_factor=0,3000'"),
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

// `ooe place` and `ooe maze --scenario-out` write world paths relative to the written file, so a
// folder holding a scenario and its world can be moved (another clone, a cluster node) and loads.
TEST(WriteScenarioWithPeople, WorldPathsAreRelativeSoTheFolderCanMove) {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / ("ooe_args_" + std::to_string(::getpid()));
  const fs::path a = tmp / "a", b = tmp / "b";
  fs::remove_all(tmp);
  fs::create_directories(a / "worlds");
  const fs::path src = fs::path(OOE_SOURCE_DIR) / "scenarios";
  fs::copy(src / "real_flight_room.yaml", a / "room.yaml");
  fs::copy(src / "worlds" / "real_flight_room", a / "worlds" / "real_flight_room",
           fs::copy_options::recursive);
  const scenarios::Scenario s = scenarios::loadScenario((a / "room.yaml").string());
  ASSERT_EQ(s.world.file, (a / "worlds/real_flight_room/room.world").string());
  writeScenarioWithPeople(s, (a / "placed" / "room.yaml").string(), "test");
  std::ifstream in(a / "placed" / "room.yaml");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("file: \"../worlds/real_flight_room/room.world\""), std::string::npos)
      << text.str().substr(0, 800);
  // No absolute path left but the provenance comment naming the source file.
  const std::string body = text.str().substr(text.str().find("\nname:"));
  EXPECT_EQ(body.find(a.string()), std::string::npos);

  fs::rename(a, b);
  const scenarios::Scenario moved = scenarios::loadScenario((b / "placed" / "room.yaml").string());
  EXPECT_EQ(moved.world.file, (b / "worlds/real_flight_room/room.world").string());
  const scenarios::LoadedWorld w = scenarios::loadWorld(moved);
  EXPECT_FALSE(w.world_mesh_W.vertices.empty());
  EXPECT_EQ(w.objects.size(), s.objects.size());

  // Written away from the world (the checkout's scenario into the temporary folder): it loads.
  const scenarios::Scenario repo =
      scenarios::loadScenario((src / "real_flight_room.yaml").string());
  writeScenarioWithPeople(repo, (tmp / "elsewhere.yaml").string(), "test");
  EXPECT_EQ(scenarios::loadScenario((tmp / "elsewhere.yaml").string()).world.file, repo.world.file);
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace ooe::cli
