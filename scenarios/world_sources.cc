#include "ooe/scenarios/world_sources.h"

#include <cstdio>
#include <filesystem>
#include <utility>

#include "ooe/common/config.h"
#include "ooe/worlds/building.h"
#include "ooe/worlds/maze.h"
#include "ooe/worlds/warehouse.h"
#include "ooe/worlds/world_files.h"
#include "ooe/worlds/yard.h"

namespace ooe::scenarios {

namespace {

namespace fs = std::filesystem;
using Err = std::function<void(const std::string&, const std::string&)>;

// A file the source reads: given and there.
bool needFile(const Err& err, const std::string& key, const std::string& path, const char* what,
              const std::string& type) {
  std::error_code ec;
  if (path.empty()) {
    err(key, "required for world type " + type);
    return false;
  }
  if (!fs::is_regular_file(path, ec)) {
    err(key, std::string(what) + " not found: " + path);
    return false;
  }
  return true;
}

// A generator: its section of WorldSpec is its one key.
template <class Config>
WorldSourceRegistration generator(const char* type, WorldSource build, Config WorldSpec::*section) {
  WorldSourceRegistration r;
  r.type = type;
  r.build = std::move(build);
  r.keys = [type, section](const WorldSpec& w) {
    return std::vector<std::pair<std::string, bool>>{{type, !sameConfig(w.*section, Config{})}};
  };
  return r;
}

}  // namespace

WorldSourceRegistration mazeSource() {
  return generator(
      "maze",
      [](const WorldSpec& w, const WorldSourceContext&) {
        worlds::Maze maze = worlds::generateMaze(w.maze);
        return WorldGeometry{std::move(maze.mesh_W), std::move(maze.wall_boxes_W), {}};
      },
      &WorldSpec::maze);
}

WorldSourceRegistration buildingSource() {
  return generator(
      "building",
      [](const WorldSpec& w, const WorldSourceContext&) {
        worlds::Building building = worlds::generateBuilding(w.building);
        return WorldGeometry{std::move(building.mesh_W), std::move(building.wall_boxes_W), {}};
      },
      &WorldSpec::building);
}

WorldSourceRegistration warehouseSource() {
  return generator(
      "warehouse",
      [](const WorldSpec& w, const WorldSourceContext&) {
        worlds::Warehouse warehouse = worlds::generateWarehouse(w.warehouse);
        char note[160];
        std::snprintf(note, sizeof(note),
                      "warehouse: %d rack rows, %zu racks, %zu aisles %.2f m clear, %zu cross "
                      "aisles, %zu pallets",
                      warehouse.rows, warehouse.racks.size(), warehouse.aisles_W.size(),
                      warehouse.aisle_clear_m, warehouse.cross_aisles_W.size(),
                      warehouse.pallets.size());
        return WorldGeometry{
            std::move(warehouse.mesh_W), std::move(warehouse.wall_boxes_W), {note}};
      },
      &WorldSpec::warehouse);
}

WorldSourceRegistration yardSource() {
  return generator(
      "yard",
      [](const WorldSpec& w, const WorldSourceContext&) {
        worlds::Yard yard = worlds::generateYard(w.yard);
        char note[160];
        std::snprintf(note, sizeof(note),
                      "yard: %zu blocks covering %.1f %% of the floor (drawn %.1f %%), %zu low "
                      "obstacles",
                      yard.blocks_W.size(), 100.0 * yard.cover, 100.0 * yard.cover_target,
                      yard.low_W.size());
        return WorldGeometry{std::move(yard.mesh_W), std::move(yard.wall_boxes_W), {note}};
      },
      &WorldSpec::yard);
}

WorldSourceRegistration meshSource() {
  WorldSourceRegistration r;
  r.type = "mesh";
  r.build = [](const WorldSpec& w, const WorldSourceContext&) {
    return WorldGeometry{worlds::loadMeshFile(w.mesh, w.import), {}, {}};
  };
  r.keys = [](const WorldSpec& w) {
    return std::vector<std::pair<std::string, bool>>{
        {"mesh", !w.mesh.empty()}, {"import", !sameConfig(w.import, sim::MeshImportOptions{})}};
  };
  r.check = [](const WorldSpec& w, const Err& err) {
    return needFile(err, "world.mesh", w.mesh, "mesh file", "mesh");
  };
  r.build_key = "world.mesh";
  r.paths = [](WorldSpec* w, const std::function<void(std::string*)>& f) { f(&w->mesh); };
  return r;
}

WorldSourceRegistration meshesSource() {
  WorldSourceRegistration r;
  r.type = "meshes";
  r.build = [](const WorldSpec& w, const WorldSourceContext&) {
    return WorldGeometry{worlds::loadMeshParts(w.parts), {}, {}};
  };
  r.keys = [](const WorldSpec& w) {
    return std::vector<std::pair<std::string, bool>>{{"parts", !w.parts.empty()}};
  };
  r.check = [](const WorldSpec& w, const Err& err) {
    bool ok = true;
    if (w.parts.empty()) {
      err("world.parts", "required for world type meshes (at least one {file, pose})");
      ok = false;
    }
    for (size_t i = 0; i < w.parts.size(); ++i) {
      const std::string k = "world.parts[" + std::to_string(i) + "]";
      std::string why;
      if (!worlds::isValidPart(w.parts[i], &why)) {
        const auto colon = why.find(':');
        err(k + "." + why.substr(0, colon), why.substr(colon + 2));
        ok = false;
      } else {
        ok = needFile(err, k + ".file", w.parts[i].file, "mesh file", "meshes") && ok;
      }
    }
    return ok;
  };
  r.build_key = "world.parts";
  r.paths = [](WorldSpec* w, const std::function<void(std::string*)>& f) {
    for (auto& p : w->parts) f(&p.file);
  };
  return r;
}

WorldSourceRegistration sdfSource() {
  WorldSourceRegistration r;
  r.type = "sdf";
  r.build = [](const WorldSpec& w, const WorldSourceContext&) {
    worlds::SdfWorldInfo info;
    WorldGeometry g{worlds::loadSdfWorld(w.file, w.model_path, &info), {}, {}};
    g.notes.push_back("sdf: " + std::to_string(info.models) + " models, " +
                      std::to_string(info.visuals) + " visual geometries");
    for (const auto& n : info.notes) g.notes.push_back("sdf: " + n);
    return g;
  };
  r.keys = [](const WorldSpec& w) {
    return std::vector<std::pair<std::string, bool>>{{"file", !w.file.empty()},
                                                     {"model_path", !w.model_path.empty()}};
  };
  r.check = [](const WorldSpec& w, const Err& err) {
    bool ok = needFile(err, "world.file", w.file, "SDF file", "sdf");
    for (size_t i = 0; i < w.model_path.size(); ++i) {
      std::error_code ec;
      if (!fs::is_directory(w.model_path[i], ec)) {
        err("world.model_path[" + std::to_string(i) + "]", "folder not found: " + w.model_path[i]);
        ok = false;
      }
    }
    return ok;
  };
  r.build_key = "world.file";
  r.paths = [](WorldSpec* w, const std::function<void(std::string*)>& f) {
    f(&w->file);
    for (auto& d : w->model_path) f(&d);
  };
  return r;
}

}  // namespace ooe::scenarios
