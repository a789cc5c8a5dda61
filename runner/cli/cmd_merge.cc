// `ooe merge OUT DIR...`: joins the folders of sweep shards.
#include <cstdio>
#include <string>
#include <vector>

#include "common/status.h"
#include "runner/cli/args.h"
#include "runner/sweep.h"

namespace {

constexpr const char* kUsage =
    "usage: ooe merge OUT DIR...\n"
    "\n"
    "Joins the results folders of one sweep's shards (ooe sweep --shard I/N) into OUT: copies\n"
    "every complete trial folder, keeps one copy of trials present in several inputs when their\n"
    "trial.json agree (timing and provenance date/host/cpu aside), refuses inputs of different\n"
    "sweeps and differing duplicates (exit 2, nothing lost), and writes OUT/manifest.json with "
    "the\n"
    "union and the trials still missing. OUT may already hold a merge of the same sweep.\n";

int runMerge(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help"});
  if (args.has("help")) {
    std::printf("%s", kUsage);
    return 0;
  }
  args.allowOnly({});
  const std::string out = args.positional(0, "OUT");
  if (args.positionals().size() < 2)
    throw ooe::InputError("DIR: give at least one folder to merge");
  const std::vector<std::string> dirs(args.positionals().begin() + 1, args.positionals().end());
  const ooe::runner::MergeReport rep = ooe::runner::mergeSweeps(out, dirs);
  std::printf(
      "merged %zu folder(s) into %s: %d trial(s) copied, %d identical duplicate(s), %zu "
      "missing\n",
      dirs.size(), out.c_str(), rep.copied, rep.identical_duplicates, rep.missing.size());
  for (size_t i = 0; i < rep.missing.size() && i < 20; ++i) {
    std::printf("  missing %s\n", rep.missing[i].c_str());
  }
  return 0;
}

}  // namespace

OOE_REGISTER_COMMAND(merge, "join the results folders of sweep shards", runMerge);
