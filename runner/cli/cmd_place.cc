// `ooe place SCENARIO.yaml --people K --out FILE.yaml`: people placed fairly in any world.
#include <cstdio>
#include <filesystem>
#include <string>

#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/scenarios/placement.h"
#include "ooe/scenarios/scenario.h"

namespace {
namespace cmd_place {

constexpr const char* kHelp =
    "usage: ooe place SCENARIO.yaml --people K --out FILE.yaml [--seed S]\n"
    "                 [--mode anywhere|against_walls] [--min-separation-m M]\n"
    "                 [--mesh FILE [--mesh-up-axis y|z] [--mesh-scale F]]\n"
    "\n"
    "Writes the scenario (resolved, every default filled in) with its objects replaced by K\n"
    "people placed so that the scene stays fair, in any world (maze, mesh or a plugin's): each\n"
    "stands on the floor, clear of the world, where the vehicle can come within 1.5 m, at least\n"
    "M m (default 2) from the others and 3 m from the start, and no one closes a passage: the\n"
    "flight space the vehicle reaches without them (the planner's collision radius + ESDF\n"
    "margin from walls and people, between its floor and ceiling) stays reachable with them\n"
    "(pockets under 1 m^3 aside). `ooe validate` checks the same on any scenario.\n"
    "  --mode against_walls  backs to a wall or in a corner (within 0.55 m of the world at\n"
    "                        1 m height), as rescue scenes have them; anywhere (default)\n"
    "  --seed S              placement seed (default 1): candidate order and headings\n"
    "  --mesh FILE           the people's figure (any mesh assimp reads, e.g. a public person\n"
    "                        model), checked with its own extent and written as objects[].mesh;\n"
    "                        default: the built-in figure\n"
    "  --mesh-up-axis A      that file's up axis, y or z (default z; Collada, glTF and most\n"
    "                        OBJ exports: y); --mesh-scale F: its unit in metres (default 1)\n"
    "Same arguments give byte-identical files. Exit 2 when fewer than K fit (says how many).\n";

int runPlace(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help"});
  if (args.has("help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  args.allowOnly(
      {"people", "out", "seed", "mode", "min-separation-m", "mesh", "mesh-up-axis", "mesh-scale"},
      1);
  const std::string path = args.positional(0, "SCENARIO.yaml");
  const std::string out = args.require("out");
  ooe::scenarios::PlacementConfig pc;
  const int64_t people = args.getInt("people", -1);
  if (!args.has("people")) throw ooe::InputError("--people: required (how many to place)");
  if (people < 0 || people > 1000) throw ooe::InputError("--people: must be in [0, 1000]");
  pc.people = static_cast<int>(people);
  const int64_t seed = args.getInt("seed", 1);
  if (seed < 0) throw ooe::InputError("--seed: must be >= 0");
  pc.seed = static_cast<uint64_t>(seed);
  pc.mode = args.getOr("mode", pc.mode);
  pc.min_separation_m = args.getDouble("min-separation-m", pc.min_separation_m);
  if (args.has("mesh")) {
    pc.mesh = std::filesystem::absolute(args.require("mesh")).lexically_normal().string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(pc.mesh, ec))
      throw ooe::InputError("--mesh: mesh file not found: " + pc.mesh);
  } else if (args.has("mesh-up-axis") || args.has("mesh-scale")) {
    throw ooe::InputError("--mesh-up-axis / --mesh-scale: only with --mesh");
  }
  pc.import.up_axis = args.getOr("mesh-up-axis", pc.import.up_axis);
  pc.import.scale = args.getDouble("mesh-scale", pc.import.scale);
  std::string why;
  if (!pc.isValid(&why)) {
    throw ooe::InputError(why.rfind("import", 0) == 0 ? "--mesh-up-axis / --mesh-scale: " + why
                                                      : "--" + why);
  }

  ooe::scenarios::Scenario s = ooe::scenarios::loadScenario(path);
  s.objects = ooe::scenarios::placePeople(s, pc);
  ooe::cli::writeScenarioWithPeople(
      s, out,
      "mode " + pc.mode + ", seed " + std::to_string(static_cast<unsigned long long>(pc.seed)));
  return 0;
}

}  // namespace cmd_place
}  // namespace

OOE_REGISTER_COMMAND(place, "place people fairly in any scenario's world (ooe place --help)",
                     cmd_place::runPlace);
