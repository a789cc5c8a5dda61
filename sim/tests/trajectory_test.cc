#include "ooe/sim/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ooe/common/geometry.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"

namespace ooe::sim {
namespace {

VehicleConfig config(const std::string& generator) {
  VehicleConfig c;
  c.trajectory = generator;
  return c;
}

// Checks the Table I limits at every controller step, both on the reported derivatives and on
// finite differences of the sampled poses (which do not trust the reported values), and the end.
void expectWithinLimitsAndEndsAtGoal(const Trajectory& traj, const VehicleConfig& c,
                                     const std::vector<Waypoint>& path) {
  const double tol = 1.01;
  const auto states = sampleAtControllerRate(traj, c);
  ASSERT_GE(states.size(), 1u);
  EXPECT_NEAR((states.front().position - path.front().position).norm(), 0, 1e-9);
  EXPECT_NEAR(wrapAngle(states.front().yaw_rad - path.front().yaw_rad), 0, 1e-9);
  for (size_t i = 0; i < states.size(); ++i) {
    const VehicleState& s = states[i];
    ASSERT_LE(s.velocity.norm(), c.v_max_m_s * tol) << "t = " << s.time_s;
    ASSERT_LE(s.acceleration.norm(), c.a_max_m_s2 * tol) << "t = " << s.time_s;
    ASSERT_LE(std::abs(s.yaw_rate_rad_s), c.yaw_rate_max_rad_s * tol) << "t = " << s.time_s;
    if (i == 0) continue;
    const VehicleState& p = states[i - 1];
    const double dt = s.time_s - p.time_s;
    ASSERT_GT(dt, 0);
    ASSERT_LE((s.position - p.position).norm() / dt, c.v_max_m_s * tol) << "t = " << s.time_s;
    ASSERT_LE(std::abs(wrapAngle(s.yaw_rad - p.yaw_rad)) / dt, c.yaw_rate_max_rad_s * tol);
    if (i >= 2) {  // Second difference of positions: acceleration over two steps.
      const VehicleState& q = states[i - 2];
      const double dt2 = p.time_s - q.time_s;
      if (std::abs(dt - dt2) < 1e-9) {
        const Eigen::Vector3d a = (s.position - 2 * p.position + q.position) / (dt * dt);
        ASSERT_LE(a.norm(), c.a_max_m_s2 * tol) << "t = " << s.time_s;
      }
    }
  }
  const VehicleState& e = states.back();
  EXPECT_NEAR(e.time_s, traj.duration_s(), 1e-12);
  EXPECT_LT((e.position - path.back().position).norm(), 1e-6);
  EXPECT_LT(std::abs(wrapAngle(e.yaw_rad - path.back().yaw_rad)), 1e-6);
  EXPECT_LT(e.velocity.norm(), 1e-9);
}

std::vector<Waypoint> randomPath(Rng& rng, int waypoints) {
  std::vector<Waypoint> path;
  for (int i = 0; i < waypoints; ++i)
    path.push_back({Eigen::Vector3d(uniform(rng, 0, 6), uniform(rng, 0, 6), uniform(rng, 0.5, 2)),
                    uniform(rng, -M_PI, M_PI)});
  return path;
}

TEST(Trajectory, TrapezoidalLimitsHoldOnRandomPaths) {
  const VehicleConfig c = config("trapezoidal");
  Rng rng = makeRng(11, "trajectory_test");
  for (int trial = 0; trial < 20; ++trial) {
    const auto path = randomPath(rng, 2 + trial % 4);
    const auto traj = makeTrajectory(c, path);
    expectWithinLimitsAndEndsAtGoal(*traj, c, path);
  }
}

TEST(Trajectory, MinSnapLimitsHoldOnRandomPathsWithoutFallback) {
  const VehicleConfig c = config("min_snap");
  Rng rng = makeRng(12, "trajectory_test");
  int fallbacks = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const auto path = randomPath(rng, 2 + trial % 4);
    const auto traj = makeTrajectory(c, path, &fallbacks);
    expectWithinLimitsAndEndsAtGoal(*traj, c, path);
  }
  EXPECT_EQ(fallbacks, 0);
}

// Braking from full speed mid-segment: v^2 / (2 a) = 0.5 m along the velocity in v / a = 1 s, at
// rest at the end, within the limits; at rest already: zero length.
TEST(Trajectory, BrakingStopsAlongTheVelocityInTheStoppingDistance) {
  VehicleConfig config;  // v_max 1 m/s, a_max 1 m/s^2.
  const auto segment = makeTrapezoidalTrajectory(
      config, {{Eigen::Vector3d(0, 0, 1), 0.3}, {Eigen::Vector3d(6, 8, 1), 0.3}});
  const VehicleState cruise = segment->sample(5.0);  // At v_max along (0.6, 0.8, 0).
  ASSERT_NEAR(cruise.velocity.norm(), 1.0, 1e-9);
  const auto brake = makeBrakingTrajectory(config, cruise);
  EXPECT_NEAR(brake->duration_s(), 1.0, 1e-12);
  const VehicleState end = brake->sample(brake->duration_s());
  EXPECT_NEAR((end.position - cruise.position).norm(), 0.5, 1e-12);
  EXPECT_NEAR((end.position - cruise.position).normalized().dot(cruise.velocity), 1.0, 1e-12);
  EXPECT_NEAR(brake->sample(0.5).position.z(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(end.yaw_rad, cruise.yaw_rad);
  std::string why;
  EXPECT_TRUE(checkTrajectory(*brake, config, {end.position, cruise.yaw_rad}, 0.001, 1e-9, &why))
      << why;
  VehicleState rest;
  rest.position = Eigen::Vector3d(1, 2, 3);
  EXPECT_EQ(makeBrakingTrajectory(config, rest)->duration_s(), 0.0);
  rest.velocity.x() = std::nan("");
  EXPECT_THROW(makeBrakingTrajectory(config, rest), InputError);
}

TEST(Trajectory, TrapezoidalDurationsAreExact) {
  const VehicleConfig c = config("trapezoidal");
  // 4 m straight: 1 s up to 1 m/s (0.5 m), 3 m cruise, 1 s down: 5 s.
  auto t = makeTrajectory(c, {{{0, 0, 1}, 0}, {{4, 0, 1}, 0}});
  EXPECT_NEAR(t->duration_s(), 5.0, 1e-12);
  EXPECT_NEAR(t->sample(2.5).velocity.norm(), 1.0, 1e-12);
  EXPECT_NEAR(t->sample(0.5).acceleration.norm(), 1.0, 1e-12);
  // 0.5 m: triangular, peak 1/sqrt(2) m/s, 2 sqrt(0.5) s.
  t = makeTrajectory(c, {{{0, 0, 1}, 0}, {{0, 0.5, 1}, 0}});
  EXPECT_NEAR(t->duration_s(), 2 * std::sqrt(0.5), 1e-12);
  // Turn in place by 3 rad: 3 / 1.6 s at the yaw-rate limit.
  t = makeTrajectory(c, {{{0, 0, 1}, 0}, {{0, 0, 1}, 3.0}});
  EXPECT_NEAR(t->duration_s(), 3.0 / 1.6, 1e-12);
  EXPECT_NEAR(t->sample(0.3).yaw_rate_rad_s, 1.6, 1e-12);
  // From 3.0 to -3.0 rad the short way is +0.283 rad.
  t = makeTrajectory(c, {{{0, 0, 1}, 3.0}, {{0, 0, 1}, -3.0}});
  EXPECT_NEAR(t->duration_s(), (2 * M_PI - 6.0) / 1.6, 1e-12);
  EXPECT_GT(t->sample(0.05).yaw_rate_rad_s, 0);
  // Yaw turns while translating: 0.5 m and 3 rad take 3 / 1.6 s (> 1.41 s of translation); the
  // speed profile is stretched to the same duration.
  t = makeTrajectory(c, {{{0, 0, 1}, 0}, {{0.5, 0, 1}, 3.0}});
  EXPECT_NEAR(t->duration_s(), 3.0 / 1.6, 1e-12);
  EXPECT_NEAR(t->sample(0.5 * t->duration_s()).position.x(), 0.25, 1e-12);
  EXPECT_NEAR(t->sample(0.5 * t->duration_s()).yaw_rad, 1.5, 1e-12);
}

TEST(Trajectory, TrapezoidalStopsAtEachWaypoint) {
  const VehicleConfig c = config("trapezoidal");
  const std::vector<Waypoint> path = {{{0, 0, 1}, 0}, {{2, 0, 1}, 0}, {{2, 2, 1}, 0}};
  const auto t = makeTrajectory(c, path);
  EXPECT_NEAR(t->duration_s(), 6.0, 1e-12);  // Two 2 m segments of 3 s each.
  EXPECT_NEAR((t->sample(3.0).position - path[1].position).norm(), 0, 1e-12);
  EXPECT_NEAR(t->sample(3.0).velocity.norm(), 0, 1e-12);
}

TEST(Trajectory, MinSnapPassesThroughWaypointsWithoutStopping) {
  VehicleConfig c = config("min_snap");
  const std::vector<Waypoint> path = {
      {{0, 0, 1}, 0}, {{2, 0.3, 1}, 0.2}, {{4, 0, 1.2}, 0.1}, {{6, 0.2, 1}, 0}};
  int fallbacks = 0;
  const auto smooth = makeTrajectory(c, path, &fallbacks);
  ASSERT_EQ(fallbacks, 0);
  // Flying through is faster than the same min-snap generator stopping at every waypoint.
  double stop_and_go_s = 0;
  for (size_t k = 0; k + 1 < path.size(); ++k)
    stop_and_go_s += makeTrajectory(c, {path[k], path[k + 1]})->duration_s();
  EXPECT_LT(smooth->duration_s(), 0.8 * stop_and_go_s);
  for (size_t k = 1; k + 1 < path.size(); ++k) {
    double closest = 1e9, speed_there = 0;
    for (double t = 0; t <= smooth->duration_s(); t += 1e-3) {
      const VehicleState s = smooth->sample(t);
      const double d = (s.position - path[k].position).norm();
      if (d < closest) {
        closest = d;
        speed_there = s.velocity.norm();
      }
    }
    EXPECT_LT(closest, 2e-3) << "waypoint " << k;
    EXPECT_GT(speed_there, 0.3) << "waypoint " << k;
  }
  expectWithinLimitsAndEndsAtGoal(*smooth, c, path);
  // Some limit is active: the time scaling meets it at 99.5 %.
  double peak_v = 0;
  for (const auto& s : sampleAtControllerRate(*smooth, c))
    peak_v = std::max(peak_v, s.velocity.norm());
  EXPECT_GT(peak_v, 0.5);
}

TEST(Trajectory, SingleSegmentMinSnapIsTheRestToRestPolynomialAtTheLimit) {
  const VehicleConfig c = config("min_snap");
  // For one 5 m segment the speed limit binds: peak 630/256 * L / T = 0.995 v_max.
  const auto t = makeTrajectory(c, {{{0, 0, 1}, 0}, {{5, 0, 1}, 0}});
  EXPECT_NEAR(t->duration_s(), 630.0 / 256.0 * 5.0 / 0.995, 0.01);
  EXPECT_NEAR(t->sample(0.5 * t->duration_s()).velocity.norm(), 0.995, 1e-3);
  EXPECT_NEAR(t->sample(0.5 * t->duration_s()).position.x(), 2.5, 1e-6);
}

TEST(Trajectory, DegenerateAndBadPaths) {
  for (const char* g : {"trapezoidal", "min_snap"}) {
    const VehicleConfig c = config(g);
    const auto t = makeTrajectory(c, {{{1, 2, 3}, 0.5}, {{1, 2, 3}, 0.5}});
    EXPECT_EQ(t->duration_s(), 0.0);
    EXPECT_NEAR((t->sample(1.0).position - Eigen::Vector3d(1, 2, 3)).norm(), 0, 1e-12);
    EXPECT_THROW(makeTrajectory(c, {}), InputError);
    EXPECT_THROW(makeTrajectory(c, {{{0, 0, NAN}, 0}}), InputError);
  }
  VehicleConfig bad;
  bad.trajectory = "spline";
  EXPECT_THROW(makeTrajectory(bad, {{{0, 0, 0}, 0}}), InputError);
}

TEST(Trajectory, SameInputSameTrajectory) {
  const VehicleConfig c = config("min_snap");
  Rng rng = makeRng(3, "trajectory_test");
  const auto path = randomPath(rng, 4);
  const auto a = makeTrajectory(c, path), b = makeTrajectory(c, path);
  ASSERT_EQ(a->duration_s(), b->duration_s());
  for (double t = 0; t < a->duration_s(); t += 0.37)
    EXPECT_EQ(a->sample(t).position, b->sample(t).position);
}

}  // namespace
}  // namespace ooe::sim
