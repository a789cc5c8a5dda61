// `ooe maze`: writes a seeded maze mesh and, optionally, a scenario file with people in it.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/scenarios/placement.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/sim/mesh.h"
#include "ooe/worlds/maze.h"

namespace {
namespace cmd_maze {

namespace fs = std::filesystem;
using ooe::createDirectories;
using ooe::InputError;
using ooe::OutputError;

constexpr const char* kHelp =
    "usage: ooe maze --seed N [--rows R --cols C --cell-m S --wall-m T --height-m H\n"
    "                [--extra-openings F] [--no-floor]] [--out FILE.{obj,ply,stl}]\n"
    "                [--scenario-out FILE.yaml [--people K] [--placement MODE] [--name NAME]]\n"
    "\n"
    "Generates a seeded perfect maze (every cell reachable; --extra-openings removes that "
    "fraction\n"
    "of the remaining interior walls to make loops) with a floor and no roof, Z up, metres.\n"
    "Defaults are the paper's maze: 8 x 8 cells of 2.5 m, walls 0.2 m thick and 2.5 m high,\n"
    "extra openings 0.1. Corridors must be at least 2 m wide.\n"
    "  --out FILE           mesh written with assimp's exporter (format from the extension)\n"
    "  --scenario-out FILE  a complete scenario (world: this maze, generated in memory) with K\n"
    "                       people (default 4), the start in cell (0, 0)\n"
    "  --placement MODE     anywhere (default) or against_walls: placed as `ooe place` does, on\n"
    "                       the floor, clear of walls, reachable, none closing a passage; cells:\n"
    "                       one per cell at random in it, two cells from the start (how the\n"
    "                       paper maze's people were made: seed 7), passages not checked\n"
    "  --name NAME          scenario name (default: the file's stem)\n"
    "Same arguments give byte-identical files.\n";

// Writes via a temporary file in the same folder and a rename, so readers never see half a file.
template <class WriteFn>
void writeAtomically(const std::string& path, WriteFn write) {
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  createDirectories(dir.string());
  const fs::path tmp = dir / (".tmp-" + std::to_string(::getpid()) + "-" + p.stem().string() +
                              p.extension().string());
  try {
    write(tmp.string());
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, p, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw OutputError(path + ": cannot write: " + ec.message());
  }
}

int runMaze(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "no-floor"});
  if (args.has("help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  args.allowOnly({"help", "seed", "rows", "cols", "cell-m", "wall-m", "height-m", "extra-openings",
                  "no-floor", "out", "scenario-out", "people", "name", "placement"},
                 0);
  if (!args.has("out") && !args.has("scenario-out")) {
    throw InputError("maze: give --out FILE and/or --scenario-out FILE (see ooe maze --help)");
  }
  const std::string seed_text = args.require("seed");
  if (seed_text.empty() || seed_text[0] == '-') throw InputError("--seed: must be >= 0");
  ooe::worlds::MazeConfig maze_config;
  maze_config.seed = static_cast<uint64_t>(args.getInt("seed", 1));
  maze_config.rows = static_cast<int>(args.getInt("rows", maze_config.rows));
  maze_config.cols = static_cast<int>(args.getInt("cols", maze_config.cols));
  maze_config.cell_m = args.getDouble("cell-m", maze_config.cell_m);
  maze_config.wall_m = args.getDouble("wall-m", maze_config.wall_m);
  maze_config.height_m = args.getDouble("height-m", maze_config.height_m);
  maze_config.extra_openings = args.getDouble("extra-openings", maze_config.extra_openings);
  maze_config.floor = !args.has("no-floor");
  std::string why;
  if (!maze_config.isValid(&why)) throw InputError("maze: " + why);

  const ooe::worlds::Maze maze = ooe::worlds::generateMaze(maze_config);
  const ooe::AlignedBox b = maze.mesh_W.bounds();
  if (const auto out = args.get("out")) {
    writeAtomically(*out, [&](const std::string& tmp) { ooe::sim::saveMesh(maze.mesh_W, tmp); });
    std::printf(
        "wrote %s: %d x %d cells, %zu wall boxes, %zu triangles, bounds (%g, %g, %g) - "
        "(%g, %g, %g)\n",
        out->c_str(), maze_config.rows, maze_config.cols, maze.wall_boxes_W.size(),
        maze.mesh_W.numTriangles(), b.min.x(), b.min.y(), b.min.z(), b.max.x(), b.max.y(),
        b.max.z());
  }
  if (const auto out = args.get("scenario-out")) {
    const int people = static_cast<int>(args.getInt("people", 4));
    ooe::scenarios::Scenario s = ooe::scenarios::mazeScenario(
        maze_config, args.getOr("name", fs::path(*out).stem().string()));
    const std::string placement = args.getOr("placement", "anywhere");
    if (placement == "cells") {
      for (const auto& p : ooe::worlds::placePeople(maze, people, 0, 0)) {
        ooe::scenarios::ObjectSpec o;
        o.id = "person_" + std::to_string(s.objects.size() + 1);
        o.class_name = "person";
        o.position_m = {p.foot_W.x(), p.foot_W.y(), 0.0};
        o.yaw_deg = p.yaw_deg;
        s.objects.push_back(o);
      }
    } else {
      ooe::scenarios::PlacementConfig pc;
      pc.people = people;
      pc.seed = maze_config.seed;
      pc.mode = placement;
      std::string why;
      if (!pc.isValid(&why))
        throw InputError("--placement / --people: " + why +
                         " (modes: anywhere, against_walls, cells)");
      s.objects = ooe::scenarios::placePeople(s, pc);
    }
    ooe::cli::writeScenarioWithPeople(s, *out, "placement " + placement);
  }
  return 0;
}

}  // namespace cmd_maze
}  // namespace

OOE_REGISTER_COMMAND(maze, "generate a seeded maze mesh (and a scenario with people in it)",
                     cmd_maze::runMaze);
