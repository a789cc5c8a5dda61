// `ooe regress DIR --baseline FILE`: exit 1 when time to find got significantly worse.
#include <cstdio>
#include <filesystem>

#include "ooe/analysis/io.h"
#include "ooe/analysis/regress.h"
#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/provenance.h"

namespace {
namespace cmd_regress {

// "planner" or "variant/planner", as the trial folders name it.
std::string label(const ooe::analysis::RegressRow& row) {
  return row.variant.empty() ? row.planner : row.variant + "/" + row.planner;
}

int runRegress(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "from-trial-json"});
  if (args.has("help")) {
    std::printf(
        "usage: ooe regress DIR --baseline FILE [--tolerance 0.10] [--min-increase-s S]\n"
        "                       [--alpha 0.05] [--from-trial-json]\n"
        "       ooe regress DIR --write-baseline FILE\n\n"
        "Compares the time to find k objects of the sweep in DIR with a baseline written by\n"
        "--write-baseline (results/baselines/*.json). Exits 1, naming scenario, planner and k,\n"
        "when a median grew by more than the tolerance AND by more than --min-increase-s "
        "(default:\n"
        "one checkpoint period) AND the two-sided Mann-Whitney U test (censored runs ranked last)\n"
        "gives p < alpha. Exit 0 otherwise, 2 on bad input.\n");
    return 0;
  }
  args.allowOnly({"help", "from-trial-json", "baseline", "write-baseline", "tolerance",
                  "min-increase-s", "alpha"},
                 1);
  const std::string dir = args.positional(0, "DIR");
  const bool write = args.has("write-baseline");
  if (write == args.has("baseline")) {
    throw ooe::InputError("give exactly one of --baseline FILE or --write-baseline FILE");
  }
  ooe::analysis::AnalyzeOptions aopt;
  aopt.from_checkpoints = !args.has("from-trial-json");
  const auto a = ooe::analysis::analyzeDir(dir, aopt);
  ooe::analysis::printWarnings("ooe regress", a->warnings);
  if (write) {
    const nlohmann::json prov(ooe::runner::provenanceJson());
    const std::string file = args.require("write-baseline");
    ooe::analysis::writeFileAtomic(file, ooe::analysis::makeBaseline(*a, prov).dump(2) + "\n");
    std::printf("wrote baseline %s\n", file.c_str());
    return 0;
  }
  const std::string file = args.require("baseline");
  nlohmann::json baseline;
  try {
    baseline = nlohmann::json::parse(ooe::analysis::readFile(file));
  } catch (const nlohmann::json::parse_error& e) {
    throw ooe::InputError(file + ": invalid JSON: " + e.what());
  }
  ooe::analysis::RegressOptions opt;
  opt.tolerance = args.getDouble("tolerance", opt.tolerance);
  opt.min_increase_s = args.getDouble("min-increase-s", opt.min_increase_s);
  opt.alpha = args.getDouble("alpha", opt.alpha);
  if (opt.tolerance < 0) throw ooe::InputError("--tolerance: must be >= 0");
  if (!(opt.alpha > 0 && opt.alpha < 1)) throw ooe::InputError("--alpha: must be in (0, 1)");
  const auto r = ooe::analysis::compareToBaseline(*a, baseline, opt, file);
  for (const auto& n : r.notes) std::printf("note: %s\n", n.c_str());
  for (const auto& row : r.rows) {
    std::printf("%s %s/%s k=%d: median %.1f s -> %.1f s, p=%.4g, delta=%.3f\n",
                row.worse ? "WORSE" : "ok   ", row.scenario.c_str(), label(row).c_str(), row.k,
                row.base_median_s, row.new_median_s, row.test.p, row.test.cliffs_delta);
  }
  if (r.anyWorse()) {
    for (const auto& row : r.rows) {
      if (!row.worse) continue;
      std::fprintf(stderr,
                   "ooe regress: %s: planner %s, k=%d got worse: median time to find %.1f s -> "
                   "%.1f s (> %.0f %% and > %.1f s), Mann-Whitney p=%.4g < %.3g\n",
                   row.scenario.c_str(), label(row).c_str(), row.k, row.base_median_s,
                   row.new_median_s, 100 * opt.tolerance, r.min_increase_s, row.test.p, opt.alpha);
    }
    return 1;
  }
  std::printf("no significant regression against %s\n", file.c_str());
  return 0;
}

}  // namespace cmd_regress
}  // namespace

OOE_REGISTER_COMMAND(regress, "compare time-to-find with a baseline; exit 1 if worse",
                     cmd_regress::runRegress);
