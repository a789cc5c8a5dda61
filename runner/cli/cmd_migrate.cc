// `ooe migrate FILE...`: rewrites scenario and sweep files written for an older ooe.
#include <cstdio>
#include <string>
#include <vector>

#include "ooe/common/files.h"
#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/scenarios/migrate.h"

namespace {
namespace cmd_migrate {

constexpr const char* kUsage =
    "usage: ooe migrate FILE.yaml... [--check | --out FILE]\n"
    "\n"
    "Rewrites scenario and sweep files written for an older ooe: each key that moved goes to its\n"
    "new place (a planner's own keys into its section, planner.object_gain_factor to\n"
    "planner.ours.object_gain_factor; the vehicle limits and the camera model, given to the\n"
    "planner before, once under vehicle: and camera:). Block mappings keep their comments and\n"
    "order; one-line flow mappings are written again in flow style; a file in another layout is\n"
    "written anew, without its comments (said so). Each change is printed. Old files load as\n"
    "they are too, with a warning per moved key; an old key whose new place holds another\n"
    "value is an error naming both, here as there.\n"
    "\n"
    "  --check     change nothing: exit 1 when a file has old keys\n"
    "  --out FILE  write the one FILE.yaml given to FILE instead of over it\n"
    "\n"
    "Exit status: 0 done (or nothing to do); 1 with --check, old keys found; 2 bad input.\n";

int runMigrate(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "check"});
  if (args.has("help")) {
    std::printf("%s", kUsage);
    return 0;
  }
  args.allowOnly({"check", "out"});
  const std::vector<std::string> files = args.positionals();
  if (files.empty()) throw ooe::InputError("migrate: expected a file (see ooe migrate --help)");
  if (args.has("out") && files.size() != 1)
    throw ooe::InputError("migrate: --out takes one input file, got " +
                          std::to_string(files.size()));
  if (args.has("out") && args.has("check"))
    throw ooe::InputError("migrate: --check writes nothing: give it without --out");
  bool old_keys = false;
  for (const std::string& file : files) {
    const std::string text = ooe::readFile(file);
    std::vector<std::string> changes;
    const std::string out = ooe::scenarios::migrateFileText(text, file, &changes);
    for (const std::string& c : changes) std::printf("%s\n", c.c_str());
    if (changes.empty()) {
      std::printf("%s: nothing to migrate\n", file.c_str());
      if (!args.has("out")) continue;
    }
    old_keys = old_keys || !changes.empty();
    if (!args.has("check")) ooe::writeFileAtomic(args.has("out") ? args.require("out") : file, out);
  }
  return args.has("check") && old_keys ? 1 : 0;
}

}  // namespace cmd_migrate
}  // namespace

OOE_REGISTER_COMMAND(migrate, "rewrite scenario and sweep files written for an older ooe",
                     cmd_migrate::runMigrate);
