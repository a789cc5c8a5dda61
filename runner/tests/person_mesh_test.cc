// People as a real body mesh (scenarios/public/people/smpl_male.obj, objects[].mesh): it stands
// in its ground-truth box; rendered, its box from the instance ids is the projection of its
// vertices; the HOG (from 3 m, where its feet are in view) and the colour detector find it (a box
// on it, IoU against that box >= 0.35 and 0.8); and a trial
// finds it by the paper's criterion (>= 20 labelled voxels inside the box).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "ooe/common/frame.h"
#include "ooe/detection/color_detector.h"
#include "ooe/detection/detector.h"
#include "ooe/detection/ground_truth_detector.h"
#include "ooe/detection/hog_detector.h"
#include "ooe/planners/planner.h"
#include "ooe/runner/tests/temp_dir.h"
#include "ooe/runner/tests/test_scenes.h"
#include "ooe/runner/trial.h"
#include "ooe/scenarios/scenario.h"

namespace ooe::runner::person_mesh_test {
namespace {

const std::string kMesh = std::string(OOE_SOURCE_DIR) + "/scenarios/public/people/smpl_male.obj";

// The corridor of test_scenes.h, its person of the mesh.
scenarios::Scenario corridor(double yaw_deg) {
  scenarios::Scenario s = testutil::corridorScenario();
  s.mission_s = 20;
  s.checkpoint_period_s = 5;
  scenarios::ObjectSpec o = testutil::corridorPerson("person_1");
  o.mesh = kMesh;
  o.import.up_axis = "y";
  o.yaw_deg = yaw_deg;
  s.objects.push_back(o);
  return s;
}

TEST(PersonMesh, StandsInItsGroundTruthBoxInThePublicHouse) {
  const scenarios::Scenario s = scenarios::loadScenario(
      std::string(OOE_SOURCE_DIR) + "/scenarios/public/small_house_people.yaml");
  const scenarios::LoadedWorld w = scenarios::loadWorld(s);
  ASSERT_EQ(w.objects.size(), 4u);
  for (const scenarios::LoadedObject& o : w.objects) {
    const AlignedBox m = o.mesh_W.bounds();
    EXPECT_NEAR(m.size().z(), 1.75, 1e-3) << o.id;
    EXPECT_NEAR(m.min.z(), 0.0, 1e-6) << o.id;  // Feet on the floor.
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(m.min[a], o.gt_box_W.min[a] - 1e-6) << o.id << " axis " << a;
      EXPECT_LE(m.max[a], o.gt_box_W.max[a] + 1e-6) << o.id << " axis " << a;
    }
    // A body, not a box: arms at the sides, about 0.8 x 0.3 m.
    EXPECT_LT(std::min(m.size().x(), m.size().y()), 0.8) << o.id;
  }
  const scenarios::WorldSummary summary = scenarios::describeWorld(s, w);
  for (const std::string& warning : summary.warnings) ADD_FAILURE() << warning;
}

TEST(PersonMesh, ReadWithTheWrongUpAxisIsNamedByValidation) {
  scenarios::Scenario s = corridor(180.0);
  auto names_up_axis = [](const scenarios::Scenario& sc) {
    bool named = false;
    for (const std::string& w : scenarios::describeWorld(sc, scenarios::loadWorld(sc)).warnings)
      named = named || w.find("objects[0].import.up_axis") != std::string::npos;
    return named;
  };
  EXPECT_FALSE(names_up_axis(s));
  s.objects[0].import.up_axis = "z";  // The file is Y up: the figure lies on its back.
  EXPECT_TRUE(names_up_axis(s));
}

TEST(PersonMesh, AStrayVertexUnderItsFeetIsNamedByValidation) {
  // The same body with a speck of a triangle 0.5 m under its feet (the file is Y up): stood on
  // that, the figure floats.
  std::ifstream in(kMesh);
  std::stringstream text;
  text << in.rdbuf();
  size_t vertices = 0;
  for (std::string line; std::getline(text, line);) vertices += line.rfind("v ", 0) == 0;
  testutil::TempDir dir("ooe_person_mesh_test");
  const std::string stray = dir / "stray.obj";
  {
    std::ofstream out(stray);
    out << text.str() << "v 0 -0.5 0\nv 0.01 -0.5 0\nv 0 -0.5 0.01\nf " << vertices + 1 << " "
        << vertices + 2 << " " << vertices + 3 << "\n";
  }
  auto names_stray = [](const scenarios::Scenario& sc) {
    bool named = false;
    for (const std::string& w : scenarios::describeWorld(sc, scenarios::loadWorld(sc)).warnings)
      named = named || w.find("objects[0].mesh: remove what lies under its feet") != w.npos;
    return named;
  };
  scenarios::Scenario s = corridor(180.0);
  EXPECT_FALSE(names_stray(s));
  s.objects[0].mesh = stray;
  EXPECT_TRUE(names_stray(s));
}

struct CorridorView : testutil::SceneView {
  explicit CorridorView(double yaw_deg) : SceneView(corridor(yaw_deg)) {}
  Frame render(double x) { return SceneView::render(x, 1.25, 1.0, 0.0); }
  // The image box of the mesh's vertices (pinhole projection, pixel edges), clipped to the image.
  Detection projectedBox(const Frame& f) const {
    double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
    const Transformation T_C_W = f.T_W_C.inverse();
    for (const Eigen::Vector3f& p : world.objects[0].mesh_W.vertices) {
      Eigen::Vector2d uv;
      if (!f.camera.project(T_C_W * p.cast<double>(), &uv)) continue;
      u0 = std::min(u0, uv.x()), v0 = std::min(v0, uv.y());
      u1 = std::max(u1, uv.x()), v1 = std::max(v1, uv.y());
    }
    u0 = std::max(u0, 0.0), v0 = std::max(v0, 0.0);  // Clipped by the image (feet, head).
    u1 = std::min(u1, double(f.camera.width())), v1 = std::min(v1, double(f.camera.height()));
    Detection d;
    d.x = u0, d.y = v0, d.w = u1 - u0, d.h = v1 - v0;
    return d;
  }
};

TEST(PersonMesh, DetectorsFindItWhereItsVerticesProject) {
  for (const double yaw_deg : {180.0, 150.0}) {  // Facing the camera (the mesh faces +x), turned.
    CorridorView v(yaw_deg);
    detection::GroundTruthConfig exact;
    exact.noise = false;
    detection::GroundTruthDetector truth(exact, v.ctx);
    detection::HogDetector hog(detection::HogConfig{}, v.ctx);
    detection::ColorDetector color(detection::ColorConfig{}, v.ctx);
    for (const double x : {3.0, 2.0, 1.0}) {  // 2, 3 and 4 m before the person.
      const Frame f = v.render(x);
      const Detections t = truth.detect(f);
      ASSERT_EQ(t.size(), 1u) << "the person should be in view from x = " << x;
      const Detection p = v.projectedBox(f);
      // Pixel-edge box from the ids against the vertices' projection: within 2 px (the
      // renderer draws objects vertex-clustered at 3 cm).
      EXPECT_NEAR(t[0].x, p.x, 2.0);
      EXPECT_NEAR(t[0].y, p.y, 2.0);
      EXPECT_NEAR(t[0].x + t[0].w, p.x + p.w, 2.0);
      EXPECT_NEAR(t[0].y + t[0].h, p.y + p.h, 2.0);
      for (auto* det : std::initializer_list<detection::Detector*>{&hog, &color}) {
        // HOG's 64 x 128 px window needs the whole figure in view: from 3 m on at 320 x 200.
        if (det == &hog && x > 2.5) continue;
        const Detections d = det->detect(f);
        double best = 0;
        bool centred = false;  // The best box holds the body's centre.
        for (const Detection& b : d) {
          if (iou(b, t[0]) <= best) continue;
          best = iou(b, t[0]);
          centred = b.x <= t[0].centerU() && t[0].centerU() <= b.x + b.w && b.y <= t[0].centerV() &&
                    t[0].centerV() <= b.y + b.h;
        }
        std::printf("%s, yaw %.0f, %.1f m: %zu box(es), best IoU %.2f (truth %.0f x %.0f px)\n",
                    det->name().c_str(), yaw_deg, 5.0 - x, d.size(), best, t[0].w, t[0].h);
        // HOG's boxes are its window, wider than the body (measured IoU 0.43 - 0.54).
        EXPECT_GE(best, det == &hog ? 0.35 : 0.8)
            << det->name() << " x = " << x << ", yaw " << yaw_deg;
        EXPECT_TRUE(centred) << det->name() << " x = " << x << ", yaw " << yaw_deg;
      }
    }
  }
}

// Flies 0.5 m along +x per step up to 2.5 m before the person, facing it.
class ApproachPlanner : public planners::Planner {
 public:
  std::string name() const override { return "person_mesh_approach"; }
  planners::PlanResult plan(const planners::PlannerInput& in) override {
    planners::PlanResult r;
    r.status = planners::PlanStatus::kOk;
    const double x = std::min(2.5, in.current.position.x() + 0.5);
    r.segment.waypoints = {in.current, {Eigen::Vector3d(x, 1.25, 1.2), 0.0}};
    return r;
  }
};

TEST(PersonMesh, ATrialFindsItByThePapersCriterion) {
  planners::registerPlanner("person_mesh_approach",
                            [](const auto&) { return std::make_unique<ApproachPlanner>(); });
  for (const std::string detector : {"ground_truth", "color"}) {
    scenarios::Scenario s = corridor(180.0);
    s.detector.type = detector;
    testutil::TempDir dir("ooe_person_mesh_test");
    Trial trial(s, "person_mesh_approach", 1);
    const TrialResult r = trial.run(dir.str());
    ASSERT_EQ(r.found_s.size(), 1u);
    ASSERT_TRUE(r.found_s[0].has_value()) << detector << ": not found in " << r.sim_time_s << " s";
    ASSERT_TRUE(r.first_detection_s[0].has_value()) << detector;
    EXPECT_LE(*r.first_detection_s[0], *r.found_s[0]) << detector;
    EXPECT_FALSE(r.collided) << detector;
    std::printf("%s: first detected %.1f s, found %.1f s\n", detector.c_str(),
                *r.first_detection_s[0], *r.found_s[0]);
  }
}

}  // namespace
}  // namespace ooe::runner::person_mesh_test
