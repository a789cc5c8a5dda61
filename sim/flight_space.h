#pragma once
// Where the vehicle can fly in a world, from its ground truth, for the fairness of a scene: voxel
// centres in the exploration bounds between a floor and the ceiling, at least world_clearance_m
// from the world and object_clearance_m from every object's box, connected (6-neighbours) to the
// start. An object closes a passage when space the vehicle reaches without it is cut off with it
// (beyond the object's own clearance zone): a person mid-corridor on the only way to the rest of
// the maze.
//
// The world's clearance is an exact Euclidean distance transform (Felzenszwalb & Huttenlocher
// 2012) of the solid voxels (voxelizeSolids) between voxel centres: within about a voxel of the
// distance to the surface (a surface on a voxel face marks the voxels on both sides). An object's
// is the exact distance to its box.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/sim/free_space.h"
#include "ooe/sim/mesh.h"

namespace ooe::sim {

struct FlightSpaceConfig {
  double voxel_size_m = 0.1;        // Grid pitch.
  double world_clearance_m = 0.6;   // Vehicle centre to the world (collision radius + margin).
  double object_clearance_m = 0.8;  // Vehicle centre to an object's box (the planner's keep-out).
  double floor_m = 0.5;             // Lowest flight height.
  double ceiling_m = 2.25;          // Highest flight height.
  double start_join_m = 1.0;        // A start closer to the world than its clearance enters the
                                    // flight space at the flyable voxel nearest it, this close
                                    // (planners join their lattice from farther).

  bool isValid(std::string* why) const;
};

class FlightSpace {
 public:
  // Throws std::invalid_argument for an invalid config.
  FlightSpace(const TriangleMesh& world_W, const Region& bounds_W, const FlightSpaceConfig& config);

  // The widest way to a target (widestWay, below).
  struct WidestWay {
    bool found = false;
    double clearance_m = 0;
    Eigen::Vector3d narrowest_W = Eigen::Vector3d::Zero();
  };
  // Voxels (local indices, SolidGrid order) the vehicle reaches from start_W with the given object
  // boxes in the world: 1 reached. From the start's voxel, or where it joins (start_join_m); all 0
  // when neither is flyable.
  std::vector<uint8_t> reachable(const Eigen::Vector3d& start_W,
                                 const std::vector<AlignedBox>& objects_W) const;
  // The same with another clearance from the world (e.g. the bare collision radius: where the
  // vehicle fits at all).
  std::vector<uint8_t> reachable(const Eigen::Vector3d& start_W,
                                 const std::vector<AlignedBox>& objects_W,
                                 double world_clearance_m) const;
  // Flight space (flyable at the config's clearance) the vehicle reaches only when it may pass
  // bare_clearance_m from the world: what lies past passages (doorways, gaps between furniture)
  // narrower than the vehicle needs. One region per 6-connected component, largest first; the
  // largest with the widest way into it (see widestWay; the others' way is left unfound).
  struct NarrowRegion {
    double volume_m3 = 0;
    WidestWay way;
  };
  std::vector<NarrowRegion> regionsPastNarrowPassages(const Eigen::Vector3d& start_W,
                                                      const std::vector<AlignedBox>& objects_W,
                                                      double bare_clearance_m) const;
  // Per object: the volume reachable with every other object but not with it, outside its own
  // clearance zone [m^3] (0: it closes no passage).
  std::vector<double> cutOffVolumes(const Eigen::Vector3d& start_W,
                                    const std::vector<AlignedBox>& objects_W) const;
  // The same, given reachable(start_W, objects_W) already.
  std::vector<double> cutOffVolumes(const Eigen::Vector3d& start_W,
                                    const std::vector<AlignedBox>& objects_W,
                                    const std::vector<uint8_t>& reach_with_all) const;
  // Whether a voxel of `reach` (from reachable()) lies within `within_m` of the box: the vehicle
  // can come that close to it.
  bool reachesNear(const std::vector<uint8_t>& reach, const AlignedBox& box_W,
                   double within_m) const;
  // The widest way from start_W to within within_m of target_W, for saying why a person cannot
  // be reached: over the voxels in the bounds and height band that keep object_clearance_m from
  // every box of objects_W, the path whose least distance to the world is largest (a maximin
  // search). found: some path exists at any clearance; clearance_m: its least distance to the
  // world [m] (flyable when >= world_clearance_m); narrowest_W: where it is least.
  WidestWay widestWay(const Eigen::Vector3d& start_W, const std::vector<AlignedBox>& objects_W,
                      const AlignedBox& target_W, double within_m) const;
  // Whether the vehicle's centre may be at p_W with no object present (in the bounds and height
  // band, clear of the world).
  bool flyable(const Eigen::Vector3d& p_W) const;
  // Distance from p_W to the world's solid voxels [m] (the grid's estimate; 0 inside a solid).
  double worldDistance(const Eigen::Vector3d& p_W) const;
  // Whether a box overlaps the world's solid voxels (beyond a voxel of contact).
  bool intersectsWorld(const AlignedBox& box_W) const;

  const SolidGrid& grid() const { return grid_; }
  double voxelVolume() const;

 private:
  Eigen::Vector3i localIndex(const Eigen::Vector3d& p_W) const;
  // In the bounds and the height band.
  bool inBand(const Eigen::Vector3d& p_W) const;
  // Zeroes the voxels of *may closer than object_clearance_m to a box of objects_W.
  void clearKeepOut(const std::vector<AlignedBox>& objects_W, std::vector<uint8_t>* may) const;
  // reachable() over the voxels `flyable` marks.
  std::vector<uint8_t> reachableFrom(const Eigen::Vector3d& start_W,
                                     const std::vector<AlignedBox>& objects_W,
                                     const std::vector<uint8_t>& flyable) const;
  // Where the vehicle enters the flight space from start_W: its voxel when flyable in `may`,
  // else the nearest such voxel within start_join_m; nullopt when there is none.
  std::optional<Eigen::Vector3i> entry(const Eigen::Vector3d& start_W,
                                       const std::vector<uint8_t>& may) const;
  // Calls f(local index) for every voxel of the grid whose index range meets the box.
  template <class F>
  void forEachVoxelIn(const AlignedBox& box_W, F f) const {
    const Eigen::Vector3i lo = localIndex(box_W.min).cwiseMax(0);
    const Eigen::Vector3i hi = localIndex(box_W.max).cwiseMin(grid_.dims - Eigen::Vector3i::Ones());
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) f(Eigen::Vector3i(x, y, z));
  }

  // Calls f(q) for each of the 6 face neighbours q of local index l inside the grid.
  template <class F>
  void forEachNeighbour(const Eigen::Vector3i& l, F f) const {
    for (int k = 0; k < 6; ++k) {
      Eigen::Vector3i q = l;
      q[k / 2] += (k % 2) ? 1 : -1;
      if (grid_.inside(q)) f(q);
    }
  }

  FlightSpaceConfig config_;
  Region bounds_W_;
  SolidGrid grid_;                   // Covers the bounds and a clearance margin around them.
  std::vector<float> world_dist_m_;  // Per voxel: distance to the nearest solid.
  std::vector<uint8_t> in_band_;     // Per voxel: its centre in the bounds and height band.
  std::vector<uint8_t> flyable_;     // Per voxel, with no object present.
};

}  // namespace ooe::sim
