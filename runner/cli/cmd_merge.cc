// `ooe merge OUT DIR...`: joins the folders of sweep shards.
#include <cstdio>
#include <string>
#include <vector>

#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/sweep.h"

namespace {
namespace cmd_merge {

constexpr const char* kUsage =
    "usage: ooe merge OUT DIR...\n"
    "\n"
    "Joins the results folders of one sweep's shards (ooe sweep --shard I/N) into OUT: copies\n"
    "every complete trial folder, keeps one copy of trials present in several inputs when their\n"
    "trial.json agree (timing and provenance date/host/cpu aside), refuses inputs of different\n"
    "sweeps and differing duplicates (exit 2, nothing lost), and writes OUT/manifest.json with "
    "the\n"
    "union and the trials still missing. OUT may already hold a merge of the same sweep.\n"
    "Files are hard-linked where OUT and the inputs share a file system, copied otherwise.\n"
    "\n"
    "  --allow-incomplete  exit 0 even when planned trials are missing from every input\n"
    "\n"
    "Exit status: 0 merged and complete; 3 merged but planned trials are missing (they are\n"
    "listed, and OUT/manifest.json names them; rerun their shards with --resume and merge\n"
    "again); 2 bad input; 4 OUT cannot be written; 1 internal error.\n";

int runMerge(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "allow-incomplete"});
  if (args.has("help")) {
    std::printf("%s", kUsage);
    return 0;
  }
  args.allowOnly({"allow-incomplete"});
  const std::string out = args.positional(0, "OUT");
  if (args.positionals().size() < 2)
    throw ooe::InputError("DIR: give at least one folder to merge");
  const std::vector<std::string> dirs(args.positionals().begin() + 1, args.positionals().end());
  const ooe::runner::MergeReport rep = ooe::runner::mergeSweeps(out, dirs);
  std::printf(
      "merged %zu folder(s) into %s: %d trial(s) brought in (%d file(s) hard-linked, %d "
      "copied), %d identical duplicate(s), %zu missing\n",
      dirs.size(), out.c_str(), rep.copied, rep.files_linked, rep.files_copied,
      rep.identical_duplicates, rep.missing.size());
  if (rep.missing.empty()) return 0;
  for (size_t i = 0; i < rep.missing.size() && i < 20; ++i) {
    std::fprintf(stderr, "  missing %s\n", rep.missing[i].c_str());
  }
  if (rep.missing.size() > 20)
    std::fprintf(stderr, "  ... and %zu more\n", rep.missing.size() - 20);
  if (args.has("allow-incomplete")) return 0;
  std::fprintf(stderr,
               "ooe merge: %zu planned trial(s) are in no input (listed in %s/manifest.json); "
               "pass --allow-incomplete to accept an incomplete merge\n",
               rep.missing.size(), out.c_str());
  return 3;
}

}  // namespace cmd_merge
}  // namespace

OOE_REGISTER_COMMAND(merge, "join the results folders of sweep shards", cmd_merge::runMerge);
