// Exploration bounds that are not a box: an L-shaped building whose bounding box holds the yard
// in its crook, reachable through a door. With the building's outline as the bounds' polygon the
// planners stay inside it and the coverage counts only its rooms; with the box they fly out.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ooe/common/status.h"
#include "ooe/runner/tests/temp_dir.h"
#include "ooe/runner/trial.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/mesh.h"

namespace ooe::runner {
namespace {
namespace fs = std::filesystem;

using testutil::TempDir;

// The building: outline (0,0) (12,0) (12,5.2) (5.2,5.2) (5.2,12) (0,12), 0.2 m walls 2.5 m high,
// a 2 m door at x in [8, 10] in the wall y in [5, 5.2] that faces the yard x, y in [5.2, 12].
const std::vector<std::vector<double>> kOutline = {{0, 0},     {12, 0},   {12, 5.2},
                                                   {5.2, 5.2}, {5.2, 12}, {0, 12}};

std::string writeBuilding(const std::string& dir) {
  sim::TriangleMesh m;
  const auto box = [&](double x0, double y0, double x1, double y1, double z0 = 0, double z1 = 2.5) {
    sim::appendBox(AlignedBox{{x0, y0, z0}, {x1, y1, z1}}, &m);
  };
  box(-1, -1, 13, 13, -0.1, 0);  // Ground, building and yard.
  box(0, 0, 12, 0.2);            // South.
  box(11.8, 0.2, 12, 5);         // East.
  box(5, 5, 8, 5.2);             // Yard wall, west of the door.
  box(10, 5, 12, 5.2);           // Yard wall, east of the door.
  box(5, 5.2, 5.2, 12);          // Yard wall along x = 5.
  box(0, 11.8, 5, 12);           // North.
  box(0, 0.2, 0.2, 11.8);        // West.
  const std::string path = dir + "/building.obj";
  sim::saveMesh(m, path);
  return path;
}

scenarios::Scenario building(const std::string& mesh, bool prism) {
  scenarios::Scenario s;
  s.name = "l_building";
  s.source_path = "/virtual/l_building.yaml";
  s.world.type = "mesh";
  s.world.mesh = mesh;
  s.bounds_min_m = {0, 0, 0};
  s.bounds_max_m = {12, 12, 2.5};
  if (prism) s.bounds_polygon_m = kOutline;
  // In the east wing, facing the door.
  s.start_m = {9, 2, 1.2};
  s.start_yaw_deg = 90;
  s.mission_s = 120;
  return s;
}

// Trajectory samples (x, y) of a trial folder.
std::vector<Eigen::Vector2d> path(const std::string& dir) {
  std::ifstream in(dir + "/trajectory.csv");
  std::string line;
  std::getline(in, line);  // Header.
  std::vector<Eigen::Vector2d> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string t, x, y;
    std::getline(row, t, ',');
    std::getline(row, x, ',');
    std::getline(row, y, ',');
    out.emplace_back(std::stod(x), std::stod(y));
  }
  return out;
}

int samplesInYard(const std::vector<Eigen::Vector2d>& p) {
  int n = 0;
  for (const auto& q : p) n += q.x() > 5.2 && q.y() > 5.3;
  return n;
}

TEST(PrismBounds, PlannersStayInTheBuildingAndCoverageCountsItsRoomsOnly) {
  TempDir tmp("ooe_prism_test");
  const std::string mesh = writeBuilding(tmp / "");
  const scenarios::Scenario prism = building(mesh, true);
  Region region = prism.region();
  ASSERT_EQ(region.polygon_W.size(), 6u);
  TrialResult ours;
  for (const std::string planner : {"ours", "aeos"}) {
    const TrialResult r = Trial(prism, planner, 1).run(tmp / planner);
    if (planner == "ours") ours = r;
    ASSERT_NE(r.status, TrialStatus::kFailed) << r.message;
    EXPECT_NE(r.status, TrialStatus::kCollided) << planner;
    const auto p = path(tmp / planner);
    ASSERT_GT(p.size(), 100u);
    for (const auto& q : p) {
      ASSERT_TRUE(region.containsXy(q.x(), q.y())) << planner << " at " << q.transpose();
    }
    // It did explore: out of the east wing and into the west one.
    double min_x = 1e9;
    for (const auto& q : p) min_x = std::min(min_x, q.x());
    EXPECT_LT(min_x, 5.0) << planner;
  }
  // The box lets the same planner out into the yard, and counts the yard's volume.
  const TrialResult box = Trial(building(mesh, false), "ours", 1).run(tmp / "box");
  ASSERT_NE(box.status, TrialStatus::kFailed) << box.message;
  EXPECT_GT(samplesInYard(path(tmp / "box")), 0);
  // Yard: 6.8 x 6.8 m of the 12 x 12 m box, a third of its floor.
  EXPECT_LT(ours.explorable_voxels, 0.75 * box.explorable_voxels);
  EXPECT_GT(ours.explorable_voxels, 0.5 * box.explorable_voxels);
}

TEST(PrismBounds, ScenarioChecksThePolygon) {
  TempDir tmp("ooe_prism_test");
  const std::string mesh = writeBuilding(tmp / "");
  const auto errorOf = [&](const std::string& polygon, const std::string& start = "[9, 2, 1.2]") {
    std::ofstream(tmp / "s.yaml") << "name: l\nworld: {type: mesh, mesh: " << mesh
                                  << "}\nbounds_min_m: [0, 0, 0]\nbounds_max_m: [12, 12, 2.5]\n"
                                  << "bounds_polygon_m: " << polygon << "\nstart_m: " << start
                                  << "\n";
    try {
      scenarios::loadScenario(tmp / "s.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(errorOf("[[0, 0], [12, 0], [12, 5.2], [5.2, 5.2], [5.2, 12], [0, 12]]"), "(no error)");
  EXPECT_NE(errorOf("[[0, 0], [0, 12], [5.2, 12], [5.2, 5.2], [12, 5.2], [12, 0]]")
                .find("bounds_polygon_m: vertices must run counter-clockwise"),
            std::string::npos);
  EXPECT_NE(errorOf("[[0, 0], [12, 12], [12, 0], [0, 12]]").find("must not cross"),
            std::string::npos);
  EXPECT_NE(errorOf("[[0, 0], [12, 0]]").find("at least 3 vertices"), std::string::npos);
  EXPECT_NE(errorOf("[[0, 0], [13, 0], [0, 12]]").find("vertex 1 (13, 0) lies outside the box"),
            std::string::npos);
  EXPECT_NE(errorOf("[[0, 0], [12, 0, 1], [0, 12]]").find("vertex 1 must be 2 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf("[[0, 0], [12, 0], [12, 5.2], [5.2, 5.2], [5.2, 12], [0, 12]]", "[9, 9, 1.2]")
                .find("start_m: (9, 9, 1.2) is outside the bounds polygon"),
            std::string::npos);
}

}  // namespace
}  // namespace ooe::runner
