// `ooe validate FILE.yaml`: checks a scenario file and prints it resolved (defaults filled in).
#include <cstdio>
#include <string>

#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/scenarios/scenario.h"

namespace {
namespace cmd_validate {

int runValidate(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "quiet"});
  if (args.has("help")) {
    std::printf(
        "usage: ooe validate FILE.yaml [--quiet]\n\n"
        "Checks a scenario file: unknown keys, wrong types, out-of-range values (each Config's\n"
        "isValid), missing meshes, the start pose outside the bounds or within the vehicle's\n"
        "collision radius of the world. Errors name file, line and key (exit 2). On success "
        "prints\n"
        "the resolved scenario, every default filled in, as YAML, and on stderr the world's size;\n"
        "warns (exit 0) when the world looks wrong though valid: taller than wide (up axis),\n"
        "a few cm or km across (scale), beside the bounds, a person floating or sunk\n"
        "(--quiet: only the warnings).\n");
    return 0;
  }
  args.allowOnly({"help", "quiet"}, 1);
  if (args.positionals().size() != 1) {
    throw ooe::InputError("validate: expected one scenario file (see ooe validate --help)");
  }
  const ooe::scenarios::Scenario s = ooe::scenarios::loadScenario(args.positional(0, "FILE.yaml"));
  const ooe::scenarios::WorldSummary w =
      ooe::scenarios::describeWorld(s, ooe::scenarios::loadWorld(s));
  if (!args.has("quiet")) {
    std::fputs(ooe::scenarios::toYaml(s).c_str(), stdout);
    const Eigen::Vector3d e = w.extent_W.size();
    std::fprintf(stderr,
                 "ooe validate: world %zu triangles, extent (%.2f, %.2f, %.2f) - (%.2f, %.2f, "
                 "%.2f) m = %.2f x %.2f x %.2f m; %zu objects\n",
                 w.triangles, w.extent_W.min.x(), w.extent_W.min.y(), w.extent_W.min.z(),
                 w.extent_W.max.x(), w.extent_W.max.y(), w.extent_W.max.z(), e.x(), e.y(), e.z(),
                 s.objects.size());
    for (const auto& note : w.notes) std::fprintf(stderr, "ooe validate: %s\n", note.c_str());
  }
  for (const auto& warning : w.warnings)
    std::fprintf(stderr, "ooe validate: warning: %s: %s\n", s.source_path.c_str(), warning.c_str());
  return 0;
}

}  // namespace cmd_validate
}  // namespace

OOE_REGISTER_COMMAND(validate, "check a scenario file and print it resolved",
                     cmd_validate::runValidate);
