#include "ooe/sim/collision.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ooe/common/status.h"
#include "ooe/sim/trajectory.h"

namespace ooe::sim {
namespace {

btVector3 toBt(const Eigen::Vector3d& p) {
  return btVector3(static_cast<btScalar>(p.x()), static_cast<btScalar>(p.y()),
                   static_cast<btScalar>(p.z()));
}

// Records whether any contact point penetrates (negative distance).
struct PenetrationCallback : btCollisionWorld::ContactResultCallback {
  bool hit = false;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (cp.getDistance() < 0) hit = true;
    return 0;
  }
};

}  // namespace

struct CollisionWorld::Impl {
  std::vector<btVector3> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> mesh_interface;
  std::unique_ptr<btBvhTriangleMeshShape> mesh_shape;
  std::unique_ptr<btCollisionObject> mesh_object;
  std::unique_ptr<btSphereShape> sphere;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btCollisionWorld> world;
  // Probe object for discrete tests (mutable state: Bullet is not const-correct).
  std::unique_ptr<btCollisionObject> probe;
  bool empty = true;
};

CollisionWorld::CollisionWorld(const TriangleMesh& world_W, double radius_m)
    : impl_(std::make_unique<Impl>()), radius_m_(radius_m) {
  if (!(radius_m > 0)) throw InputError("collision: radius_m must be > 0");
  Impl& I = *impl_;
  I.configuration = std::make_unique<btDefaultCollisionConfiguration>();
  I.dispatcher = std::make_unique<btCollisionDispatcher>(I.configuration.get());
  I.broadphase = std::make_unique<btDbvtBroadphase>();
  I.world = std::make_unique<btCollisionWorld>(I.dispatcher.get(), I.broadphase.get(),
                                               I.configuration.get());
  I.sphere = std::make_unique<btSphereShape>(static_cast<btScalar>(radius_m));
  I.probe = std::make_unique<btCollisionObject>();
  I.probe->setCollisionShape(I.sphere.get());

  const int nv = static_cast<int>(world_W.vertices.size());
  for (const auto& t : world_W.triangles)
    if (t.minCoeff() < 0 || t.maxCoeff() >= nv)
      throw InputError("collision: world mesh has a triangle index out of range");
  if (world_W.triangles.empty()) return;
  I.empty = false;
  I.vertices.reserve(world_W.vertices.size());
  for (const auto& v : world_W.vertices) I.vertices.emplace_back(v.x(), v.y(), v.z());
  I.indices.reserve(world_W.triangles.size() * 3);
  for (const auto& t : world_W.triangles)
    for (int k = 0; k < 3; ++k) I.indices.push_back(t[k]);
  I.mesh_interface = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(world_W.triangles.size()), I.indices.data(), 3 * sizeof(int), nv,
      reinterpret_cast<btScalar*>(I.vertices.data()), sizeof(btVector3));
  I.mesh_shape = std::make_unique<btBvhTriangleMeshShape>(I.mesh_interface.get(), true, true);
  I.mesh_object = std::make_unique<btCollisionObject>();
  I.mesh_object->setCollisionShape(I.mesh_shape.get());
  I.world->addCollisionObject(I.mesh_object.get());
  I.world->updateAabbs();
}

CollisionWorld::~CollisionWorld() {
  if (impl_ && impl_->mesh_object) impl_->world->removeCollisionObject(impl_->mesh_object.get());
}

bool CollisionWorld::collides(const Eigen::Vector3d& p_W) const {
  Impl& I = *impl_;
  if (I.empty) return false;
  btTransform T;
  T.setIdentity();
  T.setOrigin(toBt(p_W));
  I.probe->setWorldTransform(T);
  PenetrationCallback cb;
  I.world->contactPairTest(I.probe.get(), I.mesh_object.get(), cb);
  return cb.hit;
}

std::optional<double> CollisionWorld::sweepFraction(const Eigen::Vector3d& from_W,
                                                    const Eigen::Vector3d& to_W) const {
  Impl& I = *impl_;
  if (I.empty) return std::nullopt;
  if (collides(from_W)) return 0.0;
  if ((to_W - from_W).norm() < 1e-9) return std::nullopt;
  btTransform from, to;
  from.setIdentity();
  to.setIdentity();
  from.setOrigin(toBt(from_W));
  to.setOrigin(toBt(to_W));
  btCollisionWorld::ClosestConvexResultCallback cb(from.getOrigin(), to.getOrigin());
  I.world->convexSweepTest(I.sphere.get(), from, to, cb);
  if (cb.hasHit()) return static_cast<double>(cb.m_closestHitFraction);
  // The sweep's conservative advancement can graze past a contact at the very end: check it.
  if (collides(to_W)) return 1.0;
  return std::nullopt;
}

std::optional<Eigen::Vector3d> CollisionWorld::sweep(const Eigen::Vector3d& from_W,
                                                     const Eigen::Vector3d& to_W) const {
  const auto fraction = sweepFraction(from_W, to_W);
  if (!fraction) return std::nullopt;
  return from_W + *fraction * (to_W - from_W);
}

std::optional<CollisionEvent> firstCollision(const Trajectory& trajectory,
                                             const CollisionWorld& world, double dt_s,
                                             double t_offset_s) {
  if (!(dt_s > 0)) throw InputError("firstCollision: dt_s must be > 0");
  const double T = trajectory.duration_s();
  Eigen::Vector3d prev = trajectory.sample(0.0).position;
  if (world.collides(prev)) return CollisionEvent{t_offset_s, prev};
  const int steps = std::max(1, static_cast<int>(std::ceil(T / dt_s - 1e-9)));
  double t_prev = 0.0;
  for (int i = 1; i <= steps; ++i) {
    const double t = std::min(T, i * dt_s);
    const Eigen::Vector3d p = trajectory.sample(t).position;
    if (const auto f = world.sweepFraction(prev, p))
      return CollisionEvent{t_offset_s + t_prev + *f * (t - t_prev), prev + *f * (p - prev)};
    prev = p;
    t_prev = t;
  }
  return std::nullopt;
}

}  // namespace ooe::sim
