// Scenario files: YAML -> Scenario with defaults, validation and world building.
#include "ooe/scenarios/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ooe/common/config.h"
#include "ooe/common/numbers.h"
#include "ooe/common/registry.h"
#include "ooe/common/status.h"
#include "ooe/detection/detector.h"
#include "ooe/scenarios/migrate.h"
#include "ooe/scenarios/scenario_io.h"
#include "ooe/scenarios/world_sources.h"
#include "ooe/scenarios/yaml_io.h"
#include "ooe/worlds/maze.h"
#include "ooe/worlds/objects.h"

namespace ooe::scenarios {

using worlds::defaultPersonMesh;
using worlds::distanceToMesh;
using worlds::insideMesh;
using worlds::Maze;
using worlds::standMesh;

namespace fs = std::filesystem;
using yamlio::ErrorSink;
using yamlio::lineOfKey;

AlignedBox Scenario::bounds() const {
  AlignedBox b;
  b.min = Eigen::Vector3d(bounds_min_m[0], bounds_min_m[1], bounds_min_m[2]);
  b.max = Eigen::Vector3d(bounds_max_m[0], bounds_max_m[1], bounds_max_m[2]);
  return b;
}

Region Scenario::region() const {
  Region r(bounds());
  for (const auto& v : bounds_polygon_m) r.polygon_W.emplace_back(v[0], v[1]);
  return r;
}

Transformation Scenario::startPose() const {
  return poseFromXyzYaw(start_m[0], start_m[1], start_m[2], start_yaw_deg * M_PI / 180.0);
}

Scenario mazeScenario(const worlds::MazeConfig& config, const std::string& name) {
  Scenario s;
  s.name = name;
  s.world.type = "maze";
  s.world.maze = config;
  s.bounds_min_m = {0.0, 0.0, 0.0};
  s.bounds_max_m = {config.cols * config.cell_m, config.rows * config.cell_m, config.height_m};
  // Cell (0, 0)'s centre, as Maze::cellCenter places it.
  s.start_m = {0.5 * config.cell_m, 0.5 * config.cell_m, std::min(1.2, 0.5 * config.height_m)};
  return s;
}

planners::PlannerConfig Scenario::plannerConfig() const {
  planners::PlannerConfig c = planner;
  c.v_max_m_s = vehicle.v_max_m_s;
  c.a_max_m_s2 = vehicle.a_max_m_s2;
  c.yaw_rate_max_rad_s = vehicle.yaw_rate_max_rad_s;
  c.collision_radius_m = vehicle.collision_radius_m;
  c.camera_h_fov_deg = camera.h_fov_deg;
  c.camera_v_fov_deg = camera.v_fov_deg;
  c.camera_width_px = camera.width_px;
  c.camera_height_px = camera.height_px;
  return c;
}

namespace {

std::string fmt3(const std::vector<double>& v) {
  std::ostringstream s;
  s << "(";
  for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << ")";
  return s.str();
}

// 0-based line of a dotted key path ("objects[1].class", "world.mesh") in the root, best effort.
int lineOfPath(const YAML::Node& root, const std::string& path) {
  YAML::Node node = root;
  int line = -1;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) {
    std::string key = part;
    int index = -1;
    const size_t br = part.find('[');
    if (br != std::string::npos) {
      key = part.substr(0, br);
      const size_t close = part.find(']', br);
      if (!parseNumber(std::string_view(part).substr(br + 1, close - br - 1), &index, nullptr))
        break;
    }
    if (!node.IsMap()) break;
    const int l = lineOfKey(node, key);
    if (l >= 0) line = l;
    const YAML::Node& cn = node;
    YAML::Node child = cn[key];
    if (!child.IsDefined()) break;
    if (index >= 0) {
      if (!child.IsSequence() || index >= static_cast<int>(child.size())) break;
      child = child[index];
      if (child.Mark().line >= 0) line = child.Mark().line;
    }
    node = child;
  }
  return line;
}

bool validRgb(const std::vector<double>& v) {
  if (v.size() != 3) return false;
  for (double x : v) {
    if (!(x >= 0 && x <= 1)) return false;
  }
  return true;
}

Rgb8 toRgb8(const std::vector<double>& v) {
  auto c = [](double x) {
    return static_cast<uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255));
  };
  return Rgb8{c(v[0]), c(v[1]), c(v[2])};
}

std::string resolvePath(const std::string& p, const std::string& base_dir) {
  if (p.empty()) return p;
  fs::path path(p);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  return path.lexically_normal().string();
}

bool validName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) {
      return false;
    }
  }
  return s != "." && s != "..";
}

// What the registry keeps of a registration (its params are the registry's own).
struct WorldEntry {
  WorldSourceRegistration registration;  // Without its params.
  bool built_in = false;
};

void add(ComponentRegistry<WorldEntry>* r, WorldSourceRegistration w, bool built_in) {
  const std::string type = w.type;
  Params params = std::move(w.params);
  r->add(type, WorldEntry{std::move(w), built_in}, std::move(params));
}

ComponentRegistry<WorldEntry>& worldRegistry() {
  // The built-ins, one line each; their registrations are in world_sources.cc.
  static ComponentRegistry<WorldEntry> r([](ComponentRegistry<WorldEntry>* b) {
    add(b, mazeSource(), true);
    add(b, buildingSource(), true);
    add(b, warehouseSource(), true);
    add(b, yardSource(), true);
    add(b, meshSource(), true);
    add(b, sdfSource(), true);
    add(b, meshesSource(), true);
  });
  return r;
}

// The world mesh for validation and loadWorld, from the source that world.type names.
void buildWorldMesh(const Scenario& s, sim::TriangleMesh* mesh, std::vector<AlignedBox>* walls,
                    std::vector<std::string>* notes = nullptr) {
  const auto entry = worldRegistry().find(s.world.type);
  if (!entry) throw InputError("world.type: unknown world source '" + s.world.type + "'");
  WorldGeometry g = entry->value.registration.build(s.world, WorldSourceContext{s.base_dir});
  if (g.mesh_W.triangles.empty() && s.world.type != "mesh") {
    throw InputError("world source '" + s.world.type + "' built no triangles");
  }
  *mesh = std::move(g.mesh_W);
  *walls = std::move(g.wall_boxes_W);
  if (notes) *notes = std::move(g.notes);
}

void validateScenario(const Scenario& s, const YAML::Node& root, ErrorSink* sink) {
  auto err = [&](const std::string& key, const std::string& msg) {
    sink->add(lineOfPath(root, key), key, msg);
  };
  if (!validName(s.name)) err("name", "must be non-empty and use only letters, digits, _ - .");
  if (s.classes.empty()) err("classes", "must list at least one class");
  std::set<std::string> classes;
  for (const auto& c : s.classes) {
    if (c.empty()) err("classes", "class names must be non-empty");
    if (!classes.insert(c).second) err("classes", "duplicate class '" + c + "'");
  }
  // World.
  const bool known_world = worldRegistry().find(s.world.type).has_value();
  if (!known_world) {
    err("world.type",
        "must be one of " + worldRegistry().joinedNames() + ", got '" + s.world.type + "'");
  }
  // A key that has no effect for the world's type is an error, never ignored (a resolved file
  // from toYaml lists every key with its default: only values that differ count).
  // Each source's own keys, and whether they are set (from its registration).
  for (const WorldSourceRegistration& r : worldSourceRegistrations()) {
    if (s.world.type == r.type || !r.keys) continue;
    for (const auto& [key, set] : r.keys(s.world)) {
      if (set) {
        err("world." + key,
            "has no effect for world type " + s.world.type + " (set type: " + r.type + ")");
      }
    }
  }
  // And a registered source's section, or a registered detector's, for another type: any value
  // that differs from the registered defaults.
  const auto unchosenSections = [&](const std::string& section, const std::string& chosen,
                                    const ParamSections& given, const ParamSections& defaults) {
    for (const auto& [type, params] : given) {
      const auto it = defaults.find(type);
      if (type != chosen && it != defaults.end() && !sameConfig(params, it->second)) {
        err(section + "." + type, "has no effect for " + section + " type " + chosen + " (set " +
                                      section + ".type: " + type + ")");
      }
    }
  };
  unchosenSections("world", s.world.type, s.world.params, registeredWorldParams());
  unchosenSections("detector", s.detector.type, s.detector.params,
                   detection::registeredDetectorParams());
  // Likewise a built-in detector's section other than the chosen type's (its registration says
  // whether it is set).
  for (const detection::DetectorRegistration& r : detection::detectorRegistrations()) {
    if (r.type != s.detector.type && r.section_set && r.section_set(s.detector)) {
      err("detector." + r.type, "has no effect for detector type " + s.detector.type +
                                    " (set detector.type: " + r.type + ")");
    }
  }
  bool world_ok = known_world;
  if (known_world) {
    // The chosen source's checks, the files it reads included.
    const auto entry = worldRegistry().find(s.world.type);
    const WorldSourceRegistration& r = entry->value.registration;
    if (r.check && !r.check(s.world, err)) world_ok = false;
  }
  if (!validRgb(s.world.color_rgb)) err("world.color_rgb", "must be 3 numbers in [0, 1]");
  // Objects.
  std::set<std::string> ids;
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const ObjectSpec& o = s.objects[i];
    const std::string k = "objects[" + std::to_string(i) + "]";
    if (!validName(o.id)) err(k + ".id", "must be non-empty and use only letters, digits, _ - .");
    if (!ids.insert(o.id).second) err(k + ".id", "duplicate object id '" + o.id + "'");
    if (!classes.count(o.class_name)) {
      err(k + ".class", "'" + o.class_name + "' is not one of classes");
    }
    std::error_code ec;
    if (!o.mesh.empty() && !fs::is_regular_file(o.mesh, ec)) {
      err(k + ".mesh", "mesh file not found: " + o.mesh);
    }
    if (!(o.height_m > 0)) err(k + ".height_m", "must be > 0");
    if (o.position_m.size() != 3) err(k + ".position_m", "must be 3 numbers (x, y, z)");
    if (!validRgb(o.color_rgb)) err(k + ".color_rgb", "must be 3 numbers in [0, 1]");
    if (o.gt_box_size_m.size() != 3 ||
        !(o.gt_box_size_m[0] > 0 && o.gt_box_size_m[1] > 0 && o.gt_box_size_m[2] > 0)) {
      err(k + ".gt_box_size_m", "must be 3 numbers > 0");
    }
  }
  // Bounds, start, mission.
  bool geometry_ok = true;
  if (s.bounds_min_m.size() != 3) err("bounds_min_m", "must be 3 numbers"), geometry_ok = false;
  if (s.bounds_max_m.size() != 3) err("bounds_max_m", "must be 3 numbers"), geometry_ok = false;
  if (s.start_m.size() != 3) err("start_m", "must be 3 numbers (x, y, z)"), geometry_ok = false;
  if (geometry_ok) {
    for (int a = 0; a < 3; ++a) {
      // 10 km: beyond it the map's voxel and block indices lose their meaning.
      if (!(std::fabs(s.bounds_min_m[a]) <= kMaxCoordinateM &&
            std::fabs(s.bounds_max_m[a]) <= kMaxCoordinateM)) {
        err(std::fabs(s.bounds_min_m[a]) <= kMaxCoordinateM ? "bounds_max_m" : "bounds_min_m",
            "coordinates must be within +-10000 m");
        geometry_ok = false;
        break;
      }
      if (!(s.bounds_min_m[a] < s.bounds_max_m[a])) {
        err("bounds_max_m", "must exceed bounds_min_m on every axis: min " + fmt3(s.bounds_min_m) +
                                ", max " + fmt3(s.bounds_max_m));
        geometry_ok = false;
        break;
      }
    }
  }
  std::vector<Eigen::Vector2d> poly;
  if (geometry_ok && !s.bounds_polygon_m.empty()) {
    for (size_t i = 0; i < s.bounds_polygon_m.size() && geometry_ok; ++i) {
      const auto& v = s.bounds_polygon_m[i];
      const std::string at = "vertex " + std::to_string(i);
      if (v.size() != 2) {
        err("bounds_polygon_m", at + " must be 2 numbers [x, y]");
        geometry_ok = false;
      } else if (!(v[0] >= s.bounds_min_m[0] - 1e-9 && v[0] <= s.bounds_max_m[0] + 1e-9 &&
                   v[1] >= s.bounds_min_m[1] - 1e-9 && v[1] <= s.bounds_max_m[1] + 1e-9)) {
        err("bounds_polygon_m", at + " " + fmt3(v) + " lies outside the box bounds_min_m " +
                                    fmt3(s.bounds_min_m) + " - bounds_max_m " +
                                    fmt3(s.bounds_max_m) + ", which must hold the polygon");
        geometry_ok = false;
      } else {
        poly.emplace_back(v[0], v[1]);
      }
    }
    if (geometry_ok && poly.size() < 3) {
      err("bounds_polygon_m", "must have at least 3 vertices");
      geometry_ok = false;
    } else if (geometry_ok && !isSimplePolygon(poly)) {
      err("bounds_polygon_m", "edges must not cross or touch (a simple polygon)");
      geometry_ok = false;
    } else if (geometry_ok && !(polygonArea(poly) > 0)) {
      err("bounds_polygon_m", "vertices must run counter-clockwise (seen from above)");
      geometry_ok = false;
    }
  }
  if (geometry_ok &&
      !s.bounds().contains(Eigen::Vector3d(s.start_m[0], s.start_m[1], s.start_m[2]))) {
    err("start_m", fmt3(s.start_m) + " is outside the bounds " + fmt3(s.bounds_min_m) + " - " +
                       fmt3(s.bounds_max_m));
    geometry_ok = false;
  }
  if (geometry_ok && !poly.empty() && !pointInPolygon(poly, s.start_m[0], s.start_m[1])) {
    err("start_m", fmt3(s.start_m) + " is outside the bounds polygon (bounds_polygon_m)");
    geometry_ok = false;
  }
  if (!(s.mission_s > 0 && s.mission_s <= kMaxMissionS)) err("mission_s", "must be in (0, 1e6] s");
  if (!(std::fabs(s.start_yaw_deg) <= 360.0)) err("start_yaw_deg", "must be in [-360, 360]");
  if (!(s.checkpoint_period_s >= kMinCheckpointPeriodS))
    err("checkpoint_period_s", "must be >= 0.1 s (each checkpoint writes a map file)");
  if (s.found_min_voxels < 1) err("found_min_voxels", "must be >= 1");

  // Start clearance against the world's triangles (a start inside a wall is an error).
  if (!sink->errors.empty() || !geometry_ok || !world_ok) return;
  sim::TriangleMesh mesh;
  std::vector<AlignedBox> walls;
  try {
    buildWorldMesh(s, &mesh, &walls);
  } catch (const InputError& e) {
    // Where its registration says (a registered source's: its own section).
    const auto entry = worldRegistry().find(s.world.type);
    const std::string key = entry && !entry->value.registration.build_key.empty()
                                ? entry->value.registration.build_key
                                : "world." + s.world.type;
    err(key, e.what());
    return;
  }
  const Eigen::Vector3d p(s.start_m[0], s.start_m[1], s.start_m[2]);
  for (const auto& w : walls) {
    if (w.contains(p)) {
      err("start_m", fmt3(s.start_m) + " is inside a wall");
      return;
    }
  }
  if (walls.empty() && insideMesh(mesh, p)) {
    err("start_m", fmt3(s.start_m) + " is inside the world mesh (a wall or solid)");
    return;
  }
  const double d = distanceToMesh(mesh, p);
  const double r = s.vehicle.collision_radius_m;
  if (d < r) {
    std::ostringstream m;
    m << fmt3(s.start_m) << " is " << d << " m from the world mesh, closer than "
      << "vehicle.collision_radius_m = " << r << " m (inside or against a wall)";
    err("start_m", m.str());
  }
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const auto& o = s.objects[i];
    const Eigen::Vector3d q(o.position_m[0], o.position_m[1], o.position_m[2] + 0.5 * o.height_m);
    for (const auto& w : walls) {
      if (w.contains(q)) {
        err("objects[" + std::to_string(i) + "].position_m", fmt3(o.position_m) + " is in a wall");
        break;
      }
    }
  }
}

}  // namespace

void registerWorldSource(const std::string& type, WorldSource build, Params params) {
  WorldSpec built_in;
  built_in.params.clear();
  checkComponentName("world source", type, configKeys(built_in));
  if (const auto e = worldRegistry().find(type); e && e->value.built_in)
    throw std::invalid_argument("world source '" + type + "' is built in");
  WorldSourceRegistration r;
  r.type = type;
  r.build = std::move(build);
  r.params = std::move(params);
  add(&worldRegistry(), std::move(r), false);
}

std::vector<WorldSourceRegistration> worldSourceRegistrations() {
  std::vector<WorldSourceRegistration> out;
  for (const std::string& type : worldRegistry().names()) {
    const auto e = worldRegistry().find(type);
    if (!e) continue;  // Replaced meanwhile by another thread: not listed.
    out.push_back(e->value.registration);
    out.back().params = e->params;
  }
  return out;
}

ParamSections registeredWorldParams() { return worldRegistry().paramSections(); }

std::vector<std::string> worldTypes() { return worldRegistry().names(); }

Scenario parseScenario(const std::string& yaml_text, const std::string& file,
                       const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  return readScenarioNode(root, file, base_dir);
}

void forEachPath(Scenario* s, const std::function<void(std::string*)>& f) {
  for (const WorldSourceRegistration& r : worldSourceRegistrations())
    if (r.paths) r.paths(&s->world, f);
  for (auto& o : s->objects) f(&o.mesh);
  for (const detection::DetectorRegistration& r : detection::detectorRegistrations())
    if (r.paths) r.paths(&s->detector, f);
}

Scenario readScenarioNode(YAML::Node root, const std::string& file, const std::string& base_dir) {
  ErrorSink sink{file, {}};
  if (!root.IsDefined() || root.IsNull()) throw InputError(file + ": scenario file is empty");
  if (!root.IsMap()) throw InputError(file + ":1: expected a mapping of scenario keys");
  // Old keys move to their new places (migrate.h), in place: a clone would lose the lines.
  YAML::Node now = root;
  warnOnce(migrateScenarioTree(now, &sink));
  if (!sink.errors.empty()) throw InputError(sink.joined());
  Scenario s;
  yamlio::readConfig(now, "", &s, &sink);
  if (!sink.errors.empty()) throw InputError(sink.joined());
  s.planner = s.plannerConfig();
  s.source_path = file;
  s.base_dir = base_dir;
  forEachPath(&s, [&](std::string* p) { *p = resolvePath(*p, base_dir); });
  validateScenario(s, now, &sink);
  if (!sink.errors.empty()) throw InputError(sink.joined());
  return s;
}

Scenario loadScenario(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": scenario file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot read scenario file");
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  const std::string base = fs::absolute(path, ec).parent_path().string();
  Scenario s = readScenarioNode(root, path, base);
  return s;
}

LoadedWorld loadWorld(const Scenario& s) {
  LoadedWorld w;
  buildWorldMesh(s, &w.world_mesh_W, &w.wall_boxes_W, &w.notes);
  w.world_color = toRgb8(s.world.color_rgb);
  std::shared_ptr<const sim::TriangleMesh> default_person;
  for (const auto& o : s.objects) {
    LoadedObject lo;
    lo.id = o.id;
    lo.class_name = o.class_name;
    lo.class_id = static_cast<int>(std::find(s.classes.begin(), s.classes.end(), o.class_name) -
                                   s.classes.begin());
    if (lo.class_id >= static_cast<int>(s.classes.size())) {
      throw InputError(s.source_path + ": objects: class '" + o.class_name + "' of '" + o.id +
                       "' is not one of classes");
    }
    const Eigen::Vector3d foot(o.position_m[0], o.position_m[1], o.position_m[2]);
    // The default figure is one mesh for every person (its collision BVH built once).
    std::shared_ptr<const sim::TriangleMesh> source;
    if (o.mesh.empty()) {
      if (default_person == nullptr)
        default_person = std::make_shared<const sim::TriangleMesh>(defaultPersonMesh());
      source = default_person;
    } else {
      source = std::make_shared<const sim::TriangleMesh>(sim::loadMesh(o.mesh, o.import));
    }
    const double yaw_rad = o.yaw_deg * M_PI / 180.0;
    lo.mesh_W = standMesh(*source, o.height_m, foot, yaw_rad);
    lo.T_W_M = worlds::standTransform(*source, o.height_m, foot, yaw_rad, &lo.mesh_scale);
    lo.mesh_M = std::move(source);
    lo.color = toRgb8(o.color_rgb);
    const Eigen::Vector3d half(0.5 * o.gt_box_size_m[0], 0.5 * o.gt_box_size_m[1], 0.0);
    lo.gt_box_W.min = foot - half;
    lo.gt_box_W.max = foot + half + Eigen::Vector3d(0, 0, o.gt_box_size_m[2]);
    w.objects.push_back(std::move(lo));
  }
  return w;
}

double floorHeight(const Scenario& scenario, const AlignedBox& world_extent_W) {
  return std::max(scenario.bounds().min.z(), std::min(0.0, world_extent_W.min.z()));
}

sim::FlightSpaceConfig flightSpaceConfig(const Scenario& scenario) {
  sim::FlightSpaceConfig fc;
  // The planners measure both clearances on the map, from voxel centres that lie up to half a
  // voxel off the true surface: a passage with less slack than that is not one they can count on
  // (generated mazes whose people left under 0.1 m of slack stopped every planner short).
  const double resolution_m = 0.5 * scenario.mapper.voxel_size_m;
  fc.world_clearance_m =
      scenario.vehicle.collision_radius_m + scenario.planner.esdf_margin_m + resolution_m;
  fc.object_clearance_m =
      std::max(fc.world_clearance_m, scenario.planner.object_clearance_m + resolution_m);
  fc.floor_m = scenario.planner.floor_m;
  fc.ceiling_m = scenario.planner.ceiling_m;
  return fc;
}

namespace {

// The extent of all but the outermost 0.1 % of a mesh's vertices on each side (all of them for
// under 1000 vertices).
AlignedBox bulkExtent(const sim::TriangleMesh& mesh) {
  AlignedBox bulk = mesh.bounds();
  const auto& vs = mesh.vertices;
  if (vs.size() < 1000) return bulk;
  std::vector<double> c(vs.size());
  const size_t lo = vs.size() / 1000, hi = vs.size() - 1 - vs.size() / 1000;
  for (int a = 0; a < 3; ++a) {
    for (size_t i = 0; i < vs.size(); ++i) c[i] = vs[i][a];
    std::nth_element(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(lo), c.end());
    bulk.min[a] = c[lo];
    std::nth_element(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(hi), c.end());
    bulk.max[a] = c[hi];
  }
  return bulk;
}

}  // namespace

WorldSummary describeWorld(const Scenario& s, const LoadedWorld& w) {
  WorldSummary out;
  out.triangles = w.world_mesh_W.triangles.size();
  out.notes = w.notes;
  if (out.triangles == 0) {
    out.warnings.push_back("world: the mesh has no triangles");
    return out;
  }
  out.extent_W = w.world_mesh_W.bounds();
  // The axis and scale checks read the extent of all but the outermost 0.1 % of the vertices on
  // each side: a world as shipped may hold a stray model far away (the AWS bookstore has a book
  // 343 km up), which is no wrong axis or unit. Such geometry gets a note.
  const AlignedBox bulk = bulkExtent(w.world_mesh_W);
  const Eigen::Vector3d e = bulk.size();
  char buf[512];
  if ((out.extent_W.size() - e).maxCoeff() > std::max(100.0, 2.0 * e.maxCoeff())) {
    std::snprintf(buf, sizeof(buf),
                  "world: a few of its %zu vertices lie far from the rest (all of them span "
                  "(%.4g, %.4g, %.4g) - (%.4g, %.4g, %.4g) m, 99.8 %% (%.2f, %.2f, %.2f) - "
                  "(%.2f, %.2f, %.2f) m): a stray model, drawn but never near the vehicle",
                  w.world_mesh_W.vertices.size(), out.extent_W.min.x(), out.extent_W.min.y(),
                  out.extent_W.min.z(), out.extent_W.max.x(), out.extent_W.max.y(),
                  out.extent_W.max.z(), bulk.min.x(), bulk.min.y(), bulk.min.z(), bulk.max.x(),
                  bulk.max.y(), bulk.max.z());
    out.notes.push_back(buf);
  }
  // Buildings and mazes are wider than tall: the other way round is a wrong up axis.
  if (e.z() > std::max(e.x(), e.y())) {
    std::snprintf(buf, sizeof(buf),
                  "world: %.2f m tall but %.2f x %.2f m wide: a wrong up axis? "
                  "(world.import.up_axis)",
                  e.z(), e.x(), e.y());
    out.warnings.push_back(buf);
  }
  if (e.maxCoeff() < 2.0 || e.maxCoeff() > 2000.0) {
    std::snprintf(buf, sizeof(buf),
                  "world: %.3g m across: a wrong scale? (world.import.scale; meshes in "
                  "centimetres need 0.01)",
                  e.maxCoeff());
    out.warnings.push_back(buf);
  }
  // How much of the exploration bounds the world covers (in x-y: the flight volume above it).
  const AlignedBox b = s.bounds();
  double overlap = 1.0, area = 1.0;
  for (int a = 0; a < 2; ++a) {
    overlap *= std::max(
        0.0, std::min(b.max[a], out.extent_W.max[a]) - std::max(b.min[a], out.extent_W.min[a]));
    area *= b.max[a] - b.min[a];
  }
  if (area > 0 && overlap < 0.5 * area) {
    std::snprintf(buf, sizeof(buf),
                  "bounds_min_m / bounds_max_m: the world covers %.0f %% of the bounds' floor area",
                  100.0 * overlap / area);
    out.warnings.push_back(buf);
  }
  // Each object's own extent: its mesh's bounds (the ground-truth box is larger).
  std::vector<AlignedBox> extents;
  for (const LoadedObject& o : w.objects)
    extents.push_back(o.mesh_W.triangles.empty() ? o.gt_box_W : o.mesh_W.bounds());
  const double floor_z = floorHeight(s, out.extent_W);
  for (size_t k = 0; k < w.objects.size(); ++k) {
    // A mesh object is scaled to its height: one read with the wrong up axis lies on its side,
    // wider than tall and far wider than its ground-truth box.
    const Eigen::Vector3d size = extents[k].size();
    const double across = std::max(size.x(), size.y());
    const double box_across =
        std::max(s.objects[k].gt_box_size_m[0], s.objects[k].gt_box_size_m[1]);
    if (!s.objects[k].mesh.empty() && (across > size.z() || across > 1.5 * box_across)) {
      std::snprintf(buf, sizeof(buf),
                    "object %s: its mesh is %.2f x %.2f m across and %.2f m tall, wider than its "
                    "ground-truth box (%.2f m): read with the wrong up axis? "
                    "(objects[%zu].import.up_axis: y for Collada, glTF and most OBJ exports)",
                    w.objects[k].id.c_str(), size.x(), size.y(), size.z(), box_across, k);
      out.warnings.push_back(buf);
    }
    // Stood on its lowest vertex: a mesh with a stray point under its feet floats above it.
    if (!s.objects[k].mesh.empty()) {
      const double lift = bulkExtent(w.objects[k].mesh_W).min.z() - extents[k].min.z();
      if (lift > 0.1) {
        std::snprintf(buf, sizeof(buf),
                      "object %s: its mesh stands on stray geometry: 99.8 %% of its vertices lie "
                      "%.2f m or more above its lowest one, so the figure floats "
                      "(objects[%zu].mesh: remove what lies under its feet)",
                      w.objects[k].id.c_str(), lift, k);
        out.warnings.push_back(buf);
      }
    }
    const double foot = extents[k].min.z();
    if (foot > floor_z + 0.1 || foot < floor_z - 0.1) {
      std::snprintf(buf, sizeof(buf), "object %s: its feet are %.2f m %s the floor (z = %.2f)",
                    w.objects[k].id.c_str(), std::fabs(foot - floor_z),
                    foot > floor_z ? "above" : "below", floor_z);
      out.warnings.push_back(buf + std::string(" (objects[].position_m)"));
    }
  }
  // Fairness of the scene, on the flight space of the world's ground truth: a person in the
  // world's solid, and a person who closes a passage, cutting off flight space the vehicle reaches
  // without them (a person is too tall to fly over under the paper's ceiling).
  const sim::FlightSpaceConfig fc = flightSpaceConfig(s);
  std::string why;
  if (!fc.isValid(&why)) return out;
  const sim::FlightSpace space(w.world_mesh_W, s.region(), fc);
  const Eigen::Vector3d start(s.start_m[0], s.start_m[1], s.start_m[2]);
  // Flight space past passages of the world (people aside: they have warnings of their own)
  // narrower than the vehicle needs but wide enough for its body: doorways, gaps in furniture.
  const std::vector<sim::FlightSpace::NarrowRegion> past =
      space.regionsPastNarrowPassages(start, {}, s.vehicle.collision_radius_m);
  double past_m3 = 0;
  for (const auto& r : past) past_m3 += r.volume_m3;
  if (past_m3 >= kClosesPassageM3 && past.front().way.found) {
    const sim::FlightSpace::WidestWay& way = past.front().way;
    std::snprintf(buf, sizeof(buf),
                  "%.1f m^3 of flight space (%zu region%s) lie only past passages narrower than "
                  "the vehicle needs: the widest way into the largest (%.1f m^3) narrows to %.2f m "
                  "from the world at (%.2f, %.2f, %.2f), a gap of about %.2f m where the planners "
                  "need %.2f m (2 x (vehicle.collision_radius_m + planner.esdf_margin_m + half of "
                  "mapper.voxel_size_m)); the vehicle's %.2f m radius would fit",
                  past_m3, past.size(), past.size() == 1 ? "" : "s", past.front().volume_m3,
                  way.clearance_m, way.narrowest_W.x(), way.narrowest_W.y(), way.narrowest_W.z(),
                  2 * way.clearance_m, 2 * fc.world_clearance_m, s.vehicle.collision_radius_m);
    out.warnings.push_back(buf);
  }
  if (w.objects.empty()) return out;
  for (size_t k = 0; k < w.objects.size(); ++k) {
    if (space.intersectsWorld(extents[k])) {
      std::snprintf(buf, sizeof(buf),
                    "object %s intersects the world: its extent (%.2f, %.2f, %.2f) - (%.2f, %.2f, "
                    "%.2f) m reaches into a wall or the floor (objects[%zu].position_m)",
                    w.objects[k].id.c_str(), extents[k].min.x(), extents[k].min.y(),
                    extents[k].min.z(), extents[k].max.x(), extents[k].max.y(), extents[k].max.z(),
                    k);
      out.warnings.push_back(buf);
    }
  }
  const std::vector<uint8_t> reach = space.reachable(start, extents);
  for (size_t k = 0; k < w.objects.size(); ++k) {
    if (space.reachesNear(reach, extents[k], kReachWithinM)) continue;
    // Why not: other people's keep-out, or else the widest way there at any clearance.
    if (space.reachesNear(space.reachable(start, {extents[k]}), extents[k], kReachWithinM)) {
      std::snprintf(buf, sizeof(buf),
                    "object %s cannot be reached past the other people: their keep-out of %.2f m "
                    "closes the way (planner.object_clearance_m + half of mapper.voxel_size_m; "
                    "objects[%zu].position_m, or place people with ooe place)",
                    w.objects[k].id.c_str(), fc.object_clearance_m, k);
      out.warnings.push_back(buf);
      continue;
    }
    const sim::FlightSpace::WidestWay way =
        space.widestWay(start, {extents[k]}, extents[k], kReachWithinM);
    if (way.found) {
      std::snprintf(buf, sizeof(buf),
                    "object %s cannot be reached: the vehicle comes no closer than %.1f m; the "
                    "widest way there narrows to %.2f m from the world at (%.2f, %.2f, %.2f), "
                    "where it needs %.2f m (vehicle.collision_radius_m + planner.esdf_margin_m + "
                    "half of mapper.voxel_size_m; objects[%zu].position_m)",
                    w.objects[k].id.c_str(), kReachWithinM, way.clearance_m, way.narrowest_W.x(),
                    way.narrowest_W.y(), way.narrowest_W.z(), fc.world_clearance_m, k);
    } else {
      std::snprintf(buf, sizeof(buf),
                    "object %s cannot be reached: no way from the start comes within %.1f m of it "
                    "at any clearance from the world (walled off; objects[%zu].position_m)",
                    w.objects[k].id.c_str(), kReachWithinM, k);
    }
    out.warnings.push_back(buf);
  }
  const std::vector<double> cut = space.cutOffVolumes(start, extents, reach);
  for (size_t k = 0; k < w.objects.size(); ++k) {
    if (cut[k] < kClosesPassageM3) continue;
    std::snprintf(buf, sizeof(buf),
                  "object %s closes a passage: %.1f m^3 of flight space are reachable only past it "
                  "(clearance %.2f m from walls: vehicle.collision_radius_m + "
                  "planner.esdf_margin_m; %.2f m from people: planner.object_clearance_m; each "
                  "+ half of mapper.voxel_size_m; objects[%zu].position_m, or place people with "
                  "ooe place)",
                  w.objects[k].id.c_str(), cut[k], fc.world_clearance_m, fc.object_clearance_m, k);
    out.warnings.push_back(buf);
  }
  return out;
}

std::string toYaml(const Scenario& scenario) {
  Scenario copy = scenario;  // visit() takes non-const references.
  std::string out = "# ooe scenario, resolved: every field with its value (defaults filled in).\n";
  if (!scenario.source_path.empty()) out += "# source: " + scenario.source_path + "\n";
  return out + yamlio::writeConfig(copy);
}

}  // namespace ooe::scenarios
