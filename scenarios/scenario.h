#pragma once
// A scenario: everything one trial needs, read from one YAML file.
// scenarios/ is the only YAML reader in ooe; every section maps onto a module's Config struct
// through its visit() list (common/config.h), so defaults live in one place: the Config
// declarations.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ooe/common/camera.h"
#include "ooe/common/geometry.h"
#include "ooe/common/image.h"
#include "ooe/common/params.h"
#include "ooe/detection/config.h"
#include "ooe/mapping/config.h"
#include "ooe/planners/config.h"
#include "ooe/sim/config.h"
#include "ooe/sim/flight_space.h"
#include "ooe/sim/mesh.h"
#include "ooe/worlds/building.h"
#include "ooe/worlds/maze.h"
#include "ooe/worlds/placement.h"
#include "ooe/worlds/warehouse.h"
#include "ooe/worlds/world_files.h"
#include "ooe/worlds/yard.h"

namespace ooe::scenarios {

// The parameter sections of world sources registered with parameters of their own
// (registerWorldSource below): one `world.<type>:` section each, with its defaults.
ParamSections registeredWorldParams();
// Every world type: maze, mesh and the registered ones.
std::vector<std::string> worldTypes();

struct WorldSpec {
  // "maze", "building", "warehouse" or "yard" (generated), "mesh" (one file, assimp), "sdf" (a
  // Gazebo world), "meshes" (a list of posed mesh files) or a registered source.
  std::string type = "maze";
  std::string mesh;               // Mesh path for type mesh (relative to the scenario file).
  sim::MeshImportOptions import;  // Up axis and scale of that mesh.
  std::string file;               // SDF world file for type sdf (relative to the scenario file).
  // Folders searched in turn for model://NAME (type sdf), as GAZEBO_MODEL_PATH; relative to the
  // scenario file. The SDF file's own folder is not searched unless listed.
  std::vector<std::string> model_path;
  std::vector<worlds::MeshPart> parts;  // The meshes of type meshes, each with its pose.
  worlds::MazeConfig maze;              // Generator parameters for type maze.
  worlds::BuildingConfig building;      // Generator parameters for type building.
  worlds::WarehouseConfig warehouse;    // Generator parameters for type warehouse.
  worlds::YardConfig yard;              // Generator parameters for type yard.
  std::vector<double> color_rgb = {0.75, 0.75, 0.72};  // World colour, linear RGB in [0, 1].
  ParamSections params = registeredWorldParams();      // Registered sources' own sections.

  template <class V>
  void visit(V& v) {
    v("type", type,
      "world source: maze | building | warehouse | yard | mesh | sdf | meshes | a registered "
      "source");
    v("mesh", mesh, "mesh file for type mesh");
    v.section("import", import);
    v("file", file, "SDF world file for type sdf");
    v("model_path", model_path, "folders searched for model:// URIs (type sdf)");
    v.list("parts", parts);
    v.section("maze", maze);
    v.section("building", building);
    v.section("warehouse", warehouse);
    v.section("yard", yard);
    v("color_rgb", color_rgb, "world colour, RGB in [0, 1]");
    visitSections(v, params);
  }
};

// What a world source builds: the static world in the world frame (z up, metres).
struct WorldGeometry {
  sim::TriangleMesh mesh_W;
  // Optional: the world as solid boxes (a generated maze's walls), for exact inside-wall checks of
  // the start and of objects; empty: the mesh is tested instead.
  std::vector<AlignedBox> wall_boxes_W;
  // What the source read and how, worth saying (ooe validate prints each): an SDF world's models
  // and visuals, Gazebo models stood in for.
  std::vector<std::string> notes;
};
struct WorldSourceContext {
  std::string scenario_dir;  // Folder of the scenario file: relative paths in parameters.
};
// Builds a world of a registered type from the scenario's world section (its own parameters:
// world.params.at(type)). Throws InputError for what it cannot build (naming the key).
using WorldSource = std::function<WorldGeometry(const WorldSpec&, const WorldSourceContext&)>;
// Registers world type `type` (in a user's program, or in a plugin: runner/plugin.h), chosen by
// `world.type: <type>`, with `params` (may be empty) as its `world.<type>:` section. The type must
// be a YAML key and not a key of the world section; registering it again replaces it. Throws
// std::invalid_argument for a bad type.
void registerWorldSource(const std::string& type, WorldSource build, Params params = {});

// A world source as the registry holds it. The built-ins register so too, one function each
// (scenarios/world_sources.h; scenario.cc lists them, one line each), with keys of WorldSpec
// that the functions below are about; a user's source, with `params`, leaves them empty.
struct WorldSourceRegistration {
  std::string type;
  WorldSource build;
  Params params;  // Its `world.<type>:` section, for a source without keys of WorldSpec.
  // The keys of `world:` it reads besides `type`, each with whether `spec` sets it (a key set
  // for a type not chosen is an error).
  std::function<std::vector<std::pair<std::string, bool>>(const WorldSpec& spec)> keys;
  // Its checks when chosen, the files it reads included: err(key, message) for each problem
  // (keys from "world."); false when the world cannot be built.
  std::function<bool(const WorldSpec& spec,
                     const std::function<void(const std::string&, const std::string&)>& err)>
      check;
  std::string build_key;  // Where an error of build() is reported; empty: world.<type>.
  // Calls `f` on each file path of the spec, which the reader resolves against the scenario's
  // folder.
  std::function<void(WorldSpec* spec, const std::function<void(std::string*)>& f)> paths;
};
// Every registered source's registration, in type order.
std::vector<WorldSourceRegistration> worldSourceRegistrations();

struct ObjectSpec {
  std::string id = "person";          // Unique name, used in results.
  std::string class_name = "person";  // Must be in Scenario::classes.
  std::string mesh;                   // Mesh path; empty: the default human figure.
  sim::MeshImportOptions import;      // Up axis and scale of that mesh.
  double height_m = 1.75;  // The mesh is scaled to this height and stood on z = position z.
  std::vector<double> position_m = {0, 0, 0};           // Foot point (x, y, z) in world frame.
  double yaw_deg = 0.0;                                 // Heading about world z.
  std::vector<double> color_rgb = {1.0, 0.45, 0.0};     // High-visibility orange, RGB in [0, 1].
  std::vector<double> gt_box_size_m = {1.0, 1.0, 2.0};  // Scoring volume, centred on x, y (paper).

  template <class V>
  void visit(V& v) {
    v("id", id, "unique object name");
    v("class", class_name, "object class (one of classes)");
    v("mesh", mesh, "mesh file; empty for the default human figure");
    v.section("import", import);
    v("height_m", height_m, "scaled height [m]");
    v("position_m", position_m, "foot point x, y, z [m]");
    v("yaw_deg", yaw_deg, "heading [deg]");
    v("color_rgb", color_rgb, "colour, RGB in [0, 1]");
    v("gt_box_size_m", gt_box_size_m, "ground-truth box size x, y, z [m]");
  }
};

// Smallest checkpoint period: each checkpoint saves a map file (tens of ms on an explored maze),
// and names in milliseconds stay apart.
inline constexpr double kMinCheckpointPeriodS = 0.1;
// The longest mission a scenario (or --minutes) may ask for [s]: 1e6 s, 11.6 simulated days.
inline constexpr double kMaxMissionS = 1e6;
// Bounds and poses stay within this distance of the origin on every axis [m].
inline constexpr double kMaxCoordinateM = 1e4;

struct Scenario {
  std::string name = "scenario";  // Used in results paths.
  std::string source_path;        // The file it came from (not a YAML key).
  std::string base_dir;  // Relative paths resolve against it: the file's folder (not a YAML key).
  std::vector<std::string> classes = {"person"};  // Class ids are indices into this list.
  WorldSpec world;
  std::vector<ObjectSpec> objects;
  std::vector<double> bounds_min_m = {0, 0, 0};      // Exploration bounds, min corner.
  std::vector<double> bounds_max_m = {20, 20, 2.5};  // Exploration bounds, max corner.
  // Optional: the bounds as a prism, a simple polygon in x-y ([x, y] vertices, counter-clockwise)
  // over the z range of bounds_min_m / bounds_max_m, whose box must hold it. Empty: the box.
  std::vector<std::vector<double>> bounds_polygon_m;
  std::vector<double> start_m = {1.25, 1.25, 1.2};  // Start position.
  double start_yaw_deg = 0.0;                       // Start heading.
  double mission_s = 900.0;                         // Mission length (15 min, paper §IV-A).
  double checkpoint_period_s = 30.0;                // Map checkpoint period (§IV-A), >= 0.1 s.
  bool stop_when_all_found = false;                 // Off for paper runs (full 15 min).
  int found_min_voxels = 20;                        // n_vox (paper §IV-A).
  CameraConfig camera;
  sim::DepthNoiseConfig depth_noise;
  sim::RendererConfig renderer;
  sim::VehicleConfig vehicle;
  detection::DetectorConfig detector;
  mapping::MapConfig mapper;
  planners::PlannerConfig planner;

  AlignedBox bounds() const;  // The box (around the polygon, if one is given).
  Region region() const;      // The bounds: the box, or the prism of the polygon.
  Transformation startPose() const;
  // The planner config trials run with: `planner:`, with the vehicle limits and the collision
  // radius from `vehicle:` and the camera model from `camera:` (each given once).
  planners::PlannerConfig plannerConfig() const;

  template <class V>
  void visit(V& v) {
    v("name", name, "scenario name");
    v("classes", classes, "object classes; ids are list indices");
    v.section("world", world);
    v.list("objects", objects);
    v("bounds_min_m", bounds_min_m, "exploration bounds min corner [m]");
    v("bounds_max_m", bounds_max_m, "exploration bounds max corner [m]");
    v("bounds_polygon_m", bounds_polygon_m,
      "bounds as a prism: x-y polygon [[x, y], ...], counter-clockwise; [] = the box");
    v("start_m", start_m, "start position [m]");
    v("start_yaw_deg", start_yaw_deg, "start heading [deg]");
    v("mission_s", mission_s, "mission length [s]");
    v("checkpoint_period_s", checkpoint_period_s, "map checkpoint period [s], >= 0.1");
    v("stop_when_all_found", stop_when_all_found, "end the trial when every object is found");
    v("found_min_voxels", found_min_voxels, "n_vox: labelled voxels in the box to count as found");
    v.section("camera", camera);
    v.section("depth_noise", depth_noise);
    v.section("renderer", renderer);
    v.section("vehicle", vehicle);
    v.section("detector", detector);
    v.section("mapper", mapper);
    v.section("planner", planner);
  }
};

// An object made ready for simulation: mesh in world frame, colour, scoring box.
struct LoadedObject {
  std::string id;
  int class_id = 0;
  std::string class_name;
  sim::TriangleMesh mesh_W;
  // mesh_W as a placement of its source mesh (mesh_W = T_W_M * (mesh_scale * mesh_M)), for a
  // collision world that builds one BVH per source mesh (the people of the default figure share
  // one mesh_M). Null: only mesh_W is known.
  std::shared_ptr<const sim::TriangleMesh> mesh_M;
  double mesh_scale = 1.0;
  Transformation T_W_M = Transformation::Identity();
  Rgb8 color;
  AlignedBox gt_box_W;  // The enlarged ground-truth box used for scoring.
};

struct LoadedWorld {
  sim::TriangleMesh world_mesh_W;  // Maze or user mesh, world frame.
  Rgb8 world_color;
  std::vector<LoadedObject> objects;
  std::vector<AlignedBox> wall_boxes_W;  // For generated worlds: each solid as a box (else empty).
  std::vector<std::string> notes;        // The world source's (WorldGeometry::notes).
};

// The fairness thresholds of describeWorld are placement's (worlds/placement.h).
using worlds::kClosesPassageM3;
using worlds::kReachWithinM;

// What a world loaded as: its size, and what looks wrong though it is valid (a wrong up axis or
// scale, bounds beside the world, a person floating, sunk, inside a wall, closing a passage for
// the vehicle or out of its reach), for `ooe validate` to say.
struct WorldSummary {
  size_t triangles = 0;
  AlignedBox extent_W;                // The world mesh's bounding box [m].
  std::vector<std::string> notes;     // The world source's notes (LoadedWorld::notes).
  std::vector<std::string> warnings;  // Each names the key to look at.
};
WorldSummary describeWorld(const Scenario& scenario, const LoadedWorld& world);
// The floor people stand on: the bounds' floor, or z = 0 when the world reaches below it (a
// maze's floor slab lies under z = 0).
double floorHeight(const Scenario& scenario, const AlignedBox& world_extent_W);
// The flight space of the fairness checks (describeWorld, placement.h): 0.1 m voxels, the
// planner's collision radius and ESDF margin from the world, its keep-out from people
// (planner.object_clearance_m, at least that much), each plus half the map's voxel (what the
// planners resolve of a surface), its floor and ceiling. The keep-out counts:
// once a person is mapped, planners do not fly past them closer than that (in generated mazes
// where a person narrowed a corridor below it, every planner ended exhausted short of the rest).
sim::FlightSpaceConfig flightSpaceConfig(const Scenario& scenario);

// Calls f on every file path the scenario holds (world mesh and file, model folders, mesh parts,
// object meshes, the DNN detector's network files): the one list that reading resolves against
// the scenario's folder and that writing makes relative again.
void forEachPath(Scenario* scenario, const std::function<void(std::string*)>& f);

// The scenario `ooe maze --scenario-out` writes before people are placed: world this maze
// (generated in memory), bounds its footprint and height, the start in cell (0, 0) at 1.2 m (at
// most half the wall height). config must be valid.
Scenario mazeScenario(const worlds::MazeConfig& config, const std::string& name);

// Reads and validates a scenario file. Throws InputError "FILE:LINE: KEY: message" for unknown
// keys, wrong types, invalid values (Config::isValid), missing meshes, a start pose outside the
// bounds or inside a wall.
Scenario loadScenario(const std::string& path);
// Builds the meshes of a scenario (generates the maze, loads meshes). Throws InputError naming the
// file.
LoadedWorld loadWorld(const Scenario& scenario);
// The fully resolved scenario (every default filled in) as YAML.
std::string toYaml(const Scenario& scenario);

}  // namespace ooe::scenarios
