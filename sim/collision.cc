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

// One triangle mesh in Bullet's terms: its vertices and indices (kept alive for Bullet) and its
// BVH.
struct BulletMesh {
  std::vector<btVector3> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> mesh_interface;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
};

struct CollisionWorld::Impl {
  std::vector<std::unique_ptr<BulletMesh>> meshes;
  std::vector<std::unique_ptr<btScaledBvhTriangleMeshShape>> scaled;
  std::vector<std::unique_ptr<btCollisionObject>> objects;  // In the world, tested in turn.
  std::vector<std::pair<btVector3, btVector3>> aabbs;       // Each object's, in the world.
  std::unique_ptr<btSphereShape> sphere;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btCollisionWorld> world;
  // Probe object for discrete tests (mutable state: Bullet is not const-correct).
  std::unique_ptr<btCollisionObject> probe;
};

namespace {

// Bullet's copy of `mesh` and its BVH; nullptr for a mesh without triangles.
std::unique_ptr<BulletMesh> bulletMesh(const TriangleMesh& mesh) {
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    if (t.minCoeff() < 0 || t.maxCoeff() >= nv)
      throw InputError("collision: world mesh has a triangle index out of range");
  if (mesh.triangles.empty()) return nullptr;
  auto m = std::make_unique<BulletMesh>();
  m->vertices.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) m->vertices.emplace_back(v.x(), v.y(), v.z());
  m->indices.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) m->indices.push_back(t[k]);
  m->mesh_interface = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(mesh.triangles.size()), m->indices.data(), 3 * sizeof(int), nv,
      reinterpret_cast<btScalar*>(m->vertices.data()), sizeof(btVector3));
  m->shape = std::make_unique<btBvhTriangleMeshShape>(m->mesh_interface.get(), true, true);
  return m;
}

btTransform toBt(const Transformation& T) {
  const Eigen::Matrix3d& R = T.linear();
  btMatrix3x3 basis(static_cast<btScalar>(R(0, 0)), static_cast<btScalar>(R(0, 1)),
                    static_cast<btScalar>(R(0, 2)), static_cast<btScalar>(R(1, 0)),
                    static_cast<btScalar>(R(1, 1)), static_cast<btScalar>(R(1, 2)),
                    static_cast<btScalar>(R(2, 0)), static_cast<btScalar>(R(2, 1)),
                    static_cast<btScalar>(R(2, 2)));
  return btTransform(basis, toBt(Eigen::Vector3d(T.translation())));
}

}  // namespace

CollisionWorld::CollisionWorld(const TriangleMesh& world_W, double radius_m)
    : CollisionWorld(world_W, {}, radius_m) {}

CollisionWorld::CollisionWorld(const TriangleMesh& world_W,
                               const std::vector<MeshInstance>& instances, double radius_m)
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

  const auto addObject = [&I](btCollisionShape* shape, const btTransform& T) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape);
    object->setWorldTransform(T);
    I.world->addCollisionObject(object.get());
    btVector3 lo, hi;
    shape->getAabb(T, lo, hi);
    I.aabbs.emplace_back(lo, hi);
    I.objects.push_back(std::move(object));
  };
  if (auto m = bulletMesh(world_W)) {
    btTransform identity;
    identity.setIdentity();
    addObject(m->shape.get(), identity);
    I.meshes.push_back(std::move(m));
  }
  std::vector<std::pair<const TriangleMesh*, BulletMesh*>> built;  // Shared BVHs by mesh.
  for (const MeshInstance& inst : instances) {
    if (inst.mesh_M == nullptr) throw InputError("collision: an instance without a mesh");
    if (!(inst.scale_M > 0)) throw InputError("collision: an instance's scale_M must be > 0");
    BulletMesh* bm = nullptr;
    for (const auto& [mesh, b] : built)
      if (mesh == inst.mesh_M.get()) bm = b;
    if (bm == nullptr) {
      auto m = bulletMesh(*inst.mesh_M);
      if (m == nullptr) continue;
      bm = m.get();
      built.emplace_back(inst.mesh_M.get(), bm);
      I.meshes.push_back(std::move(m));
    }
    const btScalar k = static_cast<btScalar>(inst.scale_M);
    I.scaled.push_back(
        std::make_unique<btScaledBvhTriangleMeshShape>(bm->shape.get(), btVector3(k, k, k)));
    addObject(I.scaled.back().get(), toBt(inst.T_W_M));
  }
  I.world->updateAabbs();
}

CollisionWorld::~CollisionWorld() {
  if (impl_)
    for (auto& object : impl_->objects) impl_->world->removeCollisionObject(object.get());
}

bool CollisionWorld::collides(const Eigen::Vector3d& p_W) const {
  Impl& I = *impl_;
  if (I.objects.empty()) return false;
  btTransform T;
  T.setIdentity();
  T.setOrigin(toBt(p_W));
  I.probe->setWorldTransform(T);
  PenetrationCallback cb;
  const btVector3 c = toBt(p_W),
                  r(I.sphere->getRadius(), I.sphere->getRadius(), I.sphere->getRadius());
  for (size_t i = 0; i < I.objects.size(); ++i) {
    // Only the objects whose box the sphere's box meets (the people, beside the world's mesh).
    const auto& [lo, hi] = I.aabbs[i];
    if (!TestAabbAgainstAabb2(c - r, c + r, lo, hi)) continue;
    I.world->contactPairTest(I.probe.get(), I.objects[i].get(), cb);
    if (cb.hit) return true;
  }
  return false;
}

std::optional<double> CollisionWorld::sweepFraction(const Eigen::Vector3d& from_W,
                                                    const Eigen::Vector3d& to_W) const {
  Impl& I = *impl_;
  if (I.objects.empty()) return std::nullopt;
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
