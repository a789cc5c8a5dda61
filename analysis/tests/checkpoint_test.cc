// The checkpoint path end to end: real SemanticMap checkpoints (mapping's save/load), found times
// recomputed from them, and a report whose top view draws their voxels.
#include <gtest/gtest.h>

#include <filesystem>

#include "ooe/analysis/analyze.h"
#include "ooe/analysis/io.h"
#include "ooe/analysis/report.h"
#include "ooe/analysis/tests/fixtures.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/mapping/tests/test_scenes.h"

namespace ooe::analysis {
namespace {

using mapping::test::lookAt;
using mapping::test::paperCamera;
using mapping::test::render;

// A floor and a box seen from three poses, the box detected as class 0 (as mapping's own tests).
mapping::SemanticMap labelledMap() {
  mapping::MapConfig config;
  config.voxels_per_side = 8;
  mapping::SemanticMap map(config);
  mapping::test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.03});
  scene.boxes.push_back({Eigen::Vector3d(2.05, -0.43, 0.03), Eigen::Vector3d(2.65, 0.37, 1.03)});
  const Eigen::Vector3d cam(0.02, -0.03, 0.55);
  for (int k = -1; k <= 1; ++k) {
    map.integrate(render(scene, paperCamera(),
                         lookAt(cam + Eigen::Vector3d(0, 0.1 * k, 0), {2.05, -0.03, 0.55})));
  }
  Detection d;
  d.x = 140, d.y = 60, d.w = 40, d.h = 60, d.confidence = 0.8, d.class_id = 0;
  map.label({d}, paperCamera(), lookAt(cam, {2.05, -0.03, 0.55}), cam);
  return map;
}

TEST(Checkpoints, FoundAtFirstCheckpointWithEnoughLabelledVoxels) {
  if (!canLoadCheckpointMaps()) GTEST_SKIP() << "mapping's SemanticMap::load not built";
  testing::TempDir dir("cp");
  const auto map = labelledMap();
  const AlignedBox gt{Eigen::Vector3d(1.85, -0.6, 0.0), Eigen::Vector3d(2.85, 0.4, 2.0)};
  const int n = map.countLabelled(gt, 0);
  ASSERT_GT(n, 3);
  EXPECT_EQ(countLabelledInBox(map.labelledVoxels(), gt, 0), n);  // Same definition.

  for (int extra : {0, 1}) {  // found_min_voxels = n: found at 60 s; n + 1: never.
    const auto folder = dir.path() / "trials" / "tiny" / "ours" / std::to_string(extra);
    std::filesystem::create_directories(folder / "checkpoints");
    mapping::SemanticMap empty{mapping::MapConfig{}};
    ASSERT_TRUE(empty.save((folder / "checkpoints/000030.map").string()).ok());
    ASSERT_TRUE(map.save((folder / "checkpoints/000060.map").string()).ok());
    auto j = testing::trialJson("ours", extra, "completed", {std::nullopt}, 90.0);
    j["objects"] = nlohmann::json::array({{{"id", "person_0"},
                                           {"class", "person"},
                                           {"class_id", 0},
                                           {"gt_box_min", {1.85, -0.6, 0.0}},
                                           {"gt_box_max", {2.85, 0.4, 2.0}}}});
    j["found_min_voxels"] = n + extra;
    j["found_checkpoints"] = nlohmann::json::array();
    j["checkpoints"] = {{{"time_s", 30.0}, {"file", "checkpoints/000030.map"}},
                        {{"time_s", 60.0}, {"file", "checkpoints/000060.map"}}};
    testing::writeText(folder / "trial.json", j.dump(2));
    testing::writeText(folder / "trajectory.csv",
                       "time_s,x,y,z,yaw_rad\n0,0,0,0.5,0\n60,0.5,0.1,0.5,0\n");
  }
  const auto a = analyzeDir(dir.str());
  ASSERT_EQ(a->outcomes.size(), 2u);
  EXPECT_EQ(a->outcomes[0].found.source, FoundSource::kCheckpoints);
  ASSERT_TRUE(a->outcomes[0].found.times_s[0].has_value());
  EXPECT_DOUBLE_EQ(*a->outcomes[0].found.times_s[0], 60.0);
  EXPECT_FALSE(a->outcomes[1].found.times_s[0].has_value());

  // The report's top view loads the checkpoint (no "no checkpoint map" warning).
  const auto files = writeReport(*a, {}, (dir.path() / "report").string());
  for (const auto& w : files.warnings)
    EXPECT_EQ(w.find("no checkpoint map"), std::string::npos) << w;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "report" / "tiny_top_view.png"));

  // A corrupt checkpoint is bad input naming the file.
  testing::writeText(dir.path() / "trials/tiny/ours/0/checkpoints/000060.map", "garbage");
  try {
    analyzeDir(dir.str());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("000060.map"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ooe::analysis
