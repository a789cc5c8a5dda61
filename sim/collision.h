#pragma once
// Ground-truth collisions of the vehicle with the world (Bullet; no Bullet types in this header).
//
// The world mesh is a static BVH triangle mesh (btBvhTriangleMeshShape), the vehicle a sphere of
// the configured radius (0.4 m, paper Table I). Tests are against the mesh surface: a sphere lies
// in collision when it overlaps a triangle (penetration depth > 0); touching is free.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/mesh.h"

namespace ooe::sim {

class Trajectory;

// A mesh placed in the world: p_W = T_W_M * (scale_M * p_M). Instances of one mesh_M (the same
// pointer) share one BVH: four people of 28,796 triangles each build one tree, not four.
struct MeshInstance {
  std::shared_ptr<const TriangleMesh> mesh_M;
  double scale_M = 1.0;                               // Uniform scale applied first.
  Transformation T_W_M = Transformation::Identity();  // Rigid: rotation and translation.
};

class CollisionWorld {
 public:
  // Builds the BVH once. Throws ooe::InputError for radius <= 0 or bad triangle indices.
  CollisionWorld(const TriangleMesh& world_W, double radius_m);
  // The world mesh and placed instances (a scale <= 0 or a null mesh throws InputError).
  CollisionWorld(const TriangleMesh& world_W, const std::vector<MeshInstance>& instances,
                 double radius_m);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  double radiusM() const { return radius_m_; }
  // True when the sphere centred at p_W overlaps the mesh.
  bool collides(const Eigen::Vector3d& p_W) const;
  // Sweeps the sphere from from_W to to_W: the centre at first contact, nullopt if the whole
  // segment is free. A start already in collision returns from_W.
  std::optional<Eigen::Vector3d> sweep(const Eigen::Vector3d& from_W,
                                       const Eigen::Vector3d& to_W) const;
  // Fraction in [0, 1] along the segment of the first contact (as sweep()), nullopt if free.
  std::optional<double> sweepFraction(const Eigen::Vector3d& from_W,
                                      const Eigen::Vector3d& to_W) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double radius_m_ = 0.4;
};

// Where and when a flown trajectory first hits the world.
struct CollisionEvent {
  double time_s = 0.0;  // Trajectory time of first contact (plus t_offset_s).
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();  // Sphere centre at first contact.
};

// Samples the trajectory every dt_s (the controller step) and sweeps the sphere between successive
// samples, so contacts between samples are caught; the time of contact is interpolated linearly
// within the step. Returns nullopt for a collision-free trajectory.
std::optional<CollisionEvent> firstCollision(const Trajectory& trajectory,
                                             const CollisionWorld& world, double dt_s,
                                             double t_offset_s = 0.0);

}  // namespace ooe::sim
