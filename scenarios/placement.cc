#include "ooe/scenarios/placement.h"

#include <algorithm>

#include "ooe/common/status.h"

namespace ooe::scenarios {

std::vector<ObjectSpec> placePeople(const Scenario& scenario, const PlacementConfig& config) {
  std::string why;
  if (!config.isValid(&why)) throw InputError("placement: " + why);
  if (std::find(scenario.classes.begin(), scenario.classes.end(), "person") ==
      scenario.classes.end())
    throw InputError("placement: the scenario's classes have no 'person'");
  Scenario empty = scenario;
  empty.objects.clear();
  const LoadedWorld world = loadWorld(empty);
  worlds::PlacementSite site;
  site.world_W = &world.world_mesh_W;
  site.solid_boxes_W = &world.wall_boxes_W;
  site.region = scenario.region();
  site.floor_z = floorHeight(scenario, world.world_mesh_W.bounds());
  site.start_W = Eigen::Vector3d(scenario.start_m[0], scenario.start_m[1], scenario.start_m[2]);
  site.flight_space = flightSpaceConfig(scenario);
  site.height_m = ObjectSpec{}.height_m;

  std::vector<ObjectSpec> objects;
  for (const worlds::PlacedPerson& p : worlds::placePeople(site, config)) {
    ObjectSpec o;
    o.id = "person_" + std::to_string(objects.size() + 1);
    o.class_name = "person";
    o.position_m = {p.foot_W.x(), p.foot_W.y(), p.foot_W.z()};
    o.yaw_deg = p.yaw_deg;
    o.mesh = config.mesh;
    if (!config.mesh.empty()) o.import = config.import;
    objects.push_back(o);
  }
  return objects;
}

}  // namespace ooe::scenarios
