// `ooe analyze DIR`: found times recomputed from the checkpoints (paper §IV-A), summary.csv and
// stats.json in DIR.
#include <cmath>
#include <cstdio>
#include <string>

#include "ooe/analysis/analyze.h"
#include "ooe/analysis/io.h"
#include "ooe/analysis/object_search.h"
#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/provenance.h"

namespace {
namespace cmd_analyze {

// A median with `decimals` decimals, "-" when no value.
std::string medianText(const ooe::analysis::BoxStats& b, int decimals) {
  if (b.n == 0) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, b.median);
  return buf;
}

int runAnalyze(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "from-trial-json", "quiet"});
  const double default_radius = ooe::analysis::kObjectPrecisionRadiusM;
  if (args.has("help")) {
    std::printf(
        "usage: ooe analyze DIR [--from-trial-json] [--precision-radius M] [--quiet]\n\n"
        "Reads every trial.json under DIR (a sweep folder or an `ooe run --out` folder), "
        "recomputes\n"
        "each object's found time offline from the checkpoint maps (first checkpoint with >=\n"
        "found_min_voxels labelled voxels of its class inside its ground-truth box, paper IV-A), "
        "and\n"
        "writes DIR/summary.csv (one row per trial x object) and DIR/stats.json (per scenario,\n"
        "planner and k: median, quartiles (type 7), min, max of the time to find k objects "
        "censored\n"
        "at the mission length; runs that found all; Mann-Whitney U and Cliff's delta between\n"
        "planners). Failed trials are counted and listed, not used for times. Per object its\n"
        "first detection and the detection-to-localization latency; per trial the object\n"
        "precision (planning steps with g_obj > 0 whose goal lies within M of an object not\n"
        "yet found); time_to_k.csv with the path flown to each find.\n\n"
        "  --from-trial-json     take found times from trial.json found_checkpoints instead of\n"
        "                        maps\n"
        "  --precision-radius M  object precision radius [m] (default %.0f)\n"
        "  --quiet               no per-planner summary on stdout\n",
        default_radius);
    return 0;
  }
  args.allowOnly({"help", "from-trial-json", "precision-radius", "quiet"}, 1);
  const std::string dir = args.positional(0, "DIR");
  ooe::analysis::AnalyzeOptions opt;
  opt.from_checkpoints = !args.has("from-trial-json");
  opt.object_precision_radius_m = args.getDouble("precision-radius", default_radius);
  if (!(opt.object_precision_radius_m >= 0) || !std::isfinite(opt.object_precision_radius_m))
    throw ooe::InputError("--precision-radius: must be a finite number >= 0 [m]");
  const auto a = ooe::analysis::analyzeDir(dir, opt);
  ooe::analysis::printWarnings("ooe analyze", a->warnings);
  ooe::analysis::writeAnalysis(*a, nlohmann::json(ooe::runner::provenanceJson()));
  if (!args.has("quiet")) {
    std::printf("%zu trials in %s\n", a->trials.size(), dir.c_str());
    for (const auto& s : a->stats) {
      std::printf("scenario %s (%d objects, mission %.0f s)\n", s.scenario.c_str(), s.num_objects,
                  s.mission_s);
      for (const auto& p : s.planners) {
        const int completed = p.trials - p.failed - p.collided - p.exhausted;
        std::printf(
            "  %-12s trials %d (completed %d, exhausted %d, collided %d, failed %d)  found all %d "
            "%d/%d  median time to find k [s]:",
            p.label().c_str(), p.trials, completed, p.exhausted, p.collided, p.failed,
            s.num_objects, p.found_all, p.trials - p.failed);
        for (const auto& b : p.box) std::printf(" %.1f%s", b.median, b.censored ? "*" : "");
        std::printf("\n");
        const auto& os = p.object_search;
        if (os.runs > 0 || os.object_precision.n > 0) {
          std::printf(
              "  %-12s detected %d/%d  median first detection %s s  median latency %s s  "
              "median object precision %s (%d runs, pooled %d/%d)\n",
              "", os.detected, os.objects, medianText(os.first_detection, 1).c_str(),
              medianText(os.latency, 1).c_str(), medianText(os.object_precision, 3).c_str(),
              os.object_precision.n, os.precision_toward, os.precision_steps);
        }
      }
      // One line per pair, every k on it (stats.json has U, z and the method).
      for (size_t i = 0; i < s.comparisons.size(); ++i) {
        const auto& c = s.comparisons[i];
        const bool first = i == 0 || s.comparisons[i - 1].label_a != c.label_a ||
                           s.comparisons[i - 1].label_b != c.label_b;
        if (first) std::printf("  %s vs %s:", c.label_a.c_str(), c.label_b.c_str());
        std::printf("%s k=%d p=%.3g delta=%+.2f", first ? "" : " |", c.k, c.test.p,
                    c.test.cliffs_delta);
        if (c.paired) std::printf(" paired p=%.3g", c.paired->p);
        const bool last = i + 1 == s.comparisons.size() ||
                          s.comparisons[i + 1].label_a != c.label_a ||
                          s.comparisons[i + 1].label_b != c.label_b;
        if (last) std::printf("\n");
      }
    }
    std::printf("wrote %s/summary.csv and %s/stats.json  (* = some runs censored)\n", dir.c_str(),
                dir.c_str());
  }
  return 0;
}

}  // namespace cmd_analyze
}  // namespace

OOE_REGISTER_COMMAND(analyze, "found times from checkpoints, summary.csv and stats.json",
                     cmd_analyze::runAnalyze);
