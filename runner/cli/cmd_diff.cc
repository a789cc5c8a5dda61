// `ooe diff A B`: are two results folders the same trials with the same results?
#include <cstdio>
#include <string>

#include "ooe/runner/cli/args.h"
#include "ooe/runner/sweep.h"

namespace {
namespace cmd_diff {

constexpr const char* kUsage =
    "usage: ooe diff DIR_A DIR_B\n"
    "\n"
    "Compares two results folders trial by trial (the folders under trials/): trials only in one\n"
    "of them, and for trials in both every file: trial.json without its timing and provenance\n"
    "date, host and cpu; trajectory.csv, planner_steps.csv (without its wall-clock time_ms\n"
    "column) and the checkpoint maps byte for byte.\n"
    "Checks that a sweep is reproducible (the same seeds and config give the same results), or\n"
    "that a sharded and merged sweep equals the unsharded one.\n"
    "\n"
    "  --quiet         print nothing, only set the exit status\n"
    "  --results-only  trial.json without its config and provenance too: two builds, or a\n"
    "                  scenario in another layout (ooe migrate), that should give the same\n"
    "                  results\n"
    "\n"
    "Exit status: 0 identical; 1 they differ (the differences are listed, 20 of each kind);\n"
    "2 bad input.\n";

void list(const char* what, const std::vector<std::string>& items) {
  for (size_t i = 0; i < items.size() && i < 20; ++i)
    std::printf("  %s %s\n", what, items[i].c_str());
  if (items.size() > 20) std::printf("  ... and %zu more\n", items.size() - 20);
}

int runDiff(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "quiet", "results-only"});
  if (args.has("help")) {
    std::printf("%s", kUsage);
    return 0;
  }
  args.allowOnly({"quiet", "results-only"}, 2);
  const std::string a = args.positional(0, "DIR_A");
  const std::string b = args.positional(1, "DIR_B");
  const ooe::runner::DiffReport r = ooe::runner::diffResults(a, b, args.has("results-only"));
  if (!args.has("quiet")) {
    list("only in A:", r.only_a);
    list("only in B:", r.only_b);
    list("differs:", r.different);
    std::printf("%d trial(s) identical, %zu only in %s, %zu only in %s, %zu file(s) differ\n",
                r.same, r.only_a.size(), a.c_str(), r.only_b.size(), b.c_str(), r.different.size());
  }
  return r.identical() ? 0 : 1;
}

}  // namespace cmd_diff
}  // namespace

OOE_REGISTER_COMMAND(diff, "compare two results folders trial by trial (reproducibility)",
                     cmd_diff::runDiff);
