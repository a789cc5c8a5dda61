// Numbers and keys that would pass validation only to fail (or do nothing) inside a trial: out of
// their documented range, or a world key that has no effect for the world's type.
#include <gtest/gtest.h>

#include <string>

#include "common/status.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_io.h"

namespace ooe::scenarios {
namespace {

// parseScenario's message for `body` after a minimal header; "" when it is accepted.
std::string errorOf(const std::string& body) {
  try {
    parseScenario("name: t\nclasses: [person]\n" + body, "bad.yaml", "/nowhere");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Ranges, AbsurdNumbersAreRefusedNamingFileLineAndKey) {
  const struct {
    std::string body, message;
  } cases[] = {
      {"mission_s: 1e308\n", "bad.yaml:3: mission_s: must be in (0, 1e6] s"},
      {"mission_s: 1000001\n", "bad.yaml:3: mission_s: must be in (0, 1e6] s"},
      {"start_yaw_deg: 1e308\n", "bad.yaml:3: start_yaw_deg: must be in [-360, 360]"},
      {"bounds_max_m: [1e308, 20, 2.5]\n", "bad.yaml:3: bounds_max_m: coordinates must be within"},
      {"bounds_min_m: [-1e5, 0, 0]\n", "bad.yaml:3: bounds_min_m: coordinates must be within"},
      {"mapper: {voxel_size_m: 1e-300}\n", "mapper.voxel_size_m: must be in [0.01, 5] m"},
      {"mapper: {voxel_size_m: 1e308}\n", "mapper.voxel_size_m: must be in [0.01, 5] m"},
      {"mission_s: .inf\n", "mission_s: must be a finite number"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(c.body);
    EXPECT_NE(e.find(c.message), std::string::npos) << c.body << " gave: " << e;
  }
  // The edges of the ranges pass.
  EXPECT_EQ(errorOf("mission_s: 1e6\nstart_yaw_deg: -360\nmapper: {voxel_size_m: 0.01}\n"), "");
  EXPECT_EQ(errorOf("mapper: {voxel_size_m: 5}\n"), "");
}

TEST(Ranges, WorldKeysWithoutEffectForTheTypeAreErrors) {
  // Without type: mesh the world is a maze; a mesh there was silently ignored.
  EXPECT_NE(errorOf("world: {mesh: house.obj}\n")
                .find("bad.yaml:3: world.mesh: has no effect for world type maze (set type: mesh)"),
            std::string::npos);
  EXPECT_NE(errorOf("world: {import: {up_axis: y}}\n")
                .find("world.import: has no effect for world type maze"),
            std::string::npos);
  EXPECT_NE(errorOf("world:\n  type: mesh\n  mesh: house.obj\n  maze: {rows: 3}\n")
                .find("world.maze: has no effect for world type mesh"),
            std::string::npos);
  // The keys of the type given pass this check (the maze's own keys are fine).
  EXPECT_EQ(
      errorOf("world: {type: maze, maze: {rows: 3, cols: 3}}\nbounds_max_m: [7.5, 7.5, 2.5]\n"),
      "");
}

}  // namespace
}  // namespace ooe::scenarios
