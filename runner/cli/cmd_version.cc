#include <cstdio>

#include "ooe/runner/cli/args.h"
#include "ooe/runner/provenance.h"
#include "ooe_version.h"

namespace {
namespace cmd_version {

int runVersion(int argc, char** argv) {
  ooe::cli::Args args(argc, argv);
  if (args.has("help")) {
    std::printf(
        "usage: ooe version\n\nPrints the version, the git hash it was built from, and the "
        "host.\n");
    return 0;
  }
  args.allowOnly({}, 0);
  const auto p = ooe::runner::currentProvenance();
  std::printf("ooe %s %s\nhost %s\ncpu %s\n", p.version.c_str(), p.git_hash.c_str(), p.host.c_str(),
              p.cpu.c_str());
  return 0;
}

}  // namespace cmd_version
}  // namespace

OOE_REGISTER_COMMAND(version, "print version, git hash and host", cmd_version::runVersion);
