#include "ooe/worlds/placement.h"

#include <algorithm>
#include <cmath>

#include "ooe/common/config.h"
#include "ooe/common/rng.h"
#include "ooe/common/status.h"
#include "ooe/worlds/objects.h"

namespace ooe::worlds {

bool PlacementConfig::isValid(std::string* why) const {
  if (people < 0 || people > 1000) return invalid(why, "people", "must be in [0, 1000]");
  if (mode != "anywhere" && mode != "against_walls")
    return invalid(why, "mode", "must be anywhere or against_walls, got '" + mode + "'");
  if (!(min_separation_m >= 0 && min_separation_m <= 100))
    return invalid(why, "min_separation_m", "must be in [0, 100] m");
  if (!(min_start_distance_m >= 0 && min_start_distance_m <= 1000))
    return invalid(why, "min_start_distance_m", "must be in [0, 1000] m");
  if (!(reach_within_m > 0 && reach_within_m <= 10))
    return invalid(why, "reach_within_m", "must be in (0, 10] m");
  if (!(wall_distance_max_m > 0 && wall_distance_max_m <= 5))
    return invalid(why, "wall_distance_max_m", "must be in (0, 5] m");
  if (!(candidate_pitch_m >= 0.05 && candidate_pitch_m <= 5))
    return invalid(why, "candidate_pitch_m", "must be in [0.05, 5] m");
  std::string import_why;
  if (!import.isValid(&import_why)) return invalid(why, "import", import_why);
  return true;
}

std::vector<PlacedPerson> placePeople(const PlacementSite& site, const PlacementConfig& config) {
  std::string why;
  if (!config.isValid(&why)) throw InputError("placement: " + why);
  const AlignedBox& b = site.region.box;
  const double floor_z = site.floor_z;
  const Region& region = site.region;
  const sim::FlightSpace space(*site.world_W, region, site.flight_space);
  const Eigen::Vector3d& start = site.start_W;
  const sim::TriangleMesh figure =
      config.mesh.empty() ? defaultPersonMesh() : sim::loadMesh(config.mesh, config.import);
  const double height_m = site.height_m;

  // Foot points on the floor's grid over the world's solid (a floor to stand on), in seeded order.
  const double r = space.grid().voxel_size_m, pitch = config.candidate_pitch_m;
  std::vector<Eigen::Vector2d> candidates;
  for (double y = b.min.y() + 0.5 * pitch; y < b.max.y(); y += pitch)
    for (double x = b.min.x() + 0.5 * pitch; x < b.max.x(); x += pitch)
      if (region.containsXy(x, y) && space.worldDistance({x, y, floor_z - 0.5 * r}) == 0.0)
        candidates.emplace_back(x, y);
  Rng rng = makeRng(config.seed, "placement");
  for (size_t i = 0; i + 1 < candidates.size(); ++i)
    std::swap(candidates[i], candidates[i + uniformIndex(rng, candidates.size() - i)]);

  std::vector<PlacedPerson> placed;
  std::vector<AlignedBox> extents;
  for (const Eigen::Vector2d& c : candidates) {
    if (static_cast<int>(placed.size()) >= config.people) break;
    // Millimetres and tenths of a degree: tidy in scenario files, and what is checked is what is
    // written.
    const Eigen::Vector3d foot(std::round(c.x() * 1000) / 1000, std::round(c.y() * 1000) / 1000,
                               floor_z);
    const double yaw_deg = std::round(uniform(rng, 0.0, 3600.0)) / 10.0;
    if ((foot.head<2>() - start.head<2>()).norm() < config.min_start_distance_m) continue;
    bool crowded = false;
    for (const PlacedPerson& o : placed)
      crowded = crowded || (foot.head<2>() - o.foot_W.head<2>()).norm() < config.min_separation_m;
    if (crowded) continue;
    if (config.mode == "against_walls" &&
        space.worldDistance(foot + Eigen::Vector3d(0, 0, 1.0)) > config.wall_distance_max_m)
      continue;
    const AlignedBox extent = standMesh(figure, height_m, foot, yaw_deg * M_PI / 180.0).bounds();
    if (space.intersectsWorld(extent)) continue;
    // The inside of a solid thicker than a person (a warehouse rack, a container) is enclosed by
    // its faces' voxels, not solid: a generated world's boxes say where it is (the validator's
    // own "in a wall" test).
    const Eigen::Vector3d middle = foot + Eigen::Vector3d(0, 0, 0.5 * height_m);
    bool enclosed = false;
    if (site.solid_boxes_W != nullptr)
      for (const AlignedBox& w : *site.solid_boxes_W) enclosed = enclosed || w.contains(middle);
    if (enclosed) continue;
    std::vector<AlignedBox> boxes = extents;
    boxes.push_back(extent);
    const std::vector<uint8_t> reach = space.reachable(start, boxes);
    if (!space.reachesNear(reach, extent, config.reach_within_m)) continue;
    // Nor may it shut in one placed before (validate's "cannot be reached past the other people").
    bool shuts_in = false;
    for (const AlignedBox& e : extents)
      shuts_in = shuts_in || !space.reachesNear(reach, e, config.reach_within_m);
    if (shuts_in) continue;
    const std::vector<double> cut = space.cutOffVolumes(start, boxes, reach);
    if (*std::max_element(cut.begin(), cut.end()) >= kClosesPassageM3) continue;
    placed.push_back({foot, yaw_deg});
    extents.push_back(extent);
  }
  if (static_cast<int>(placed.size()) < config.people) {
    throw InputError("placement: only " + std::to_string(placed.size()) + " of " +
                     std::to_string(config.people) + " people fit (mode " + config.mode + ", " +
                     std::to_string(candidates.size()) +
                     " floor points tried: on the floor, clear of the world, reachable, closing "
                     "no passage, " +
                     std::to_string(config.min_separation_m).substr(0, 4) +
                     " m apart and from the start)");
  }
  return placed;
}

}  // namespace ooe::worlds
