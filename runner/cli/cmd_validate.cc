// `ooe validate FILE.yaml`: checks a scenario file and prints it resolved (defaults filled in).
#include <cstdio>
#include <string>

#include "common/status.h"
#include "runner/cli/args.h"
#include "scenarios/scenario.h"

namespace {

int runValidate(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "quiet"});
  if (args.has("help")) {
    std::printf(
        "usage: ooe validate FILE.yaml [--quiet]\n\n"
        "Checks a scenario file: unknown keys, wrong types, out-of-range values (each Config's\n"
        "isValid), missing meshes, the start pose outside the bounds or within the vehicle's\n"
        "collision radius of the world. Errors name file, line and key (exit 2). On success "
        "prints\n"
        "the resolved scenario, every default filled in, as YAML (--quiet: print nothing).\n");
    return 0;
  }
  args.allowOnly({"help", "quiet"}, 1);
  if (args.positionals().size() != 1) {
    throw ooe::InputError("validate: expected one scenario file (see ooe validate --help)");
  }
  const ooe::scenarios::Scenario s = ooe::scenarios::loadScenario(args.positional(0, "FILE.yaml"));
  if (!args.has("quiet")) std::fputs(ooe::scenarios::toYaml(s).c_str(), stdout);
  return 0;
}

}  // namespace

OOE_REGISTER_COMMAND(validate, "check a scenario file and print it resolved", runValidate);
