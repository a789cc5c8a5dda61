// `ooe report DIR`: DIR/report/index.html with the paper-style figures (PNG, SVG, PDF beside it).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "ooe/analysis/io.h"
#include "ooe/analysis/object_search.h"
#include "ooe/analysis/report.h"
#include "ooe/common/status.h"
#include "ooe/runner/cli/args.h"
#include "ooe/runner/provenance.h"

namespace {
namespace cmd_report {

int runReport(int argc, char** argv) {
  ooe::cli::Args args(argc, argv, {"help", "from-trial-json"});
  if (args.has("help")) {
    std::printf(
        "usage: ooe report DIR [--out REPORT_DIR] [--from-trial-json] [--precision-radius M]\n\n"
        "Analyses DIR as `ooe analyze` does and writes REPORT_DIR (default DIR/report): "
        "index.html\n"
        "(self-contained: figures inline, no scripts) with the box plot of time to find 1..K\n"
        "objects per planner (paper Fig. 3), the top view of each planner's fastest run (Fig. 4),\n"
        "the fraction of objects found over time, the coverage of the explorable free volume over\n"
        "time (median and quartile band per planner) with its table (times to 50 / 90 %%, the "
        "share\n"
        "of planning steps the object term steered, labelled voxels), each object's first "
        "detection\n"
        "against its found time per planner with the detection and object-precision table, the\n"
        "statistics tables and the provenance; each figure also as .png, .svg and .pdf.\n\n"
        "  --out REPORT_DIR   where to write (default DIR/report)\n"
        "  --from-trial-json  take found times from trial.json found_checkpoints instead of "
        "maps\n"
        "  --precision-radius M  object precision radius [m] (default %.0f, as ooe analyze)\n",
        ooe::analysis::kObjectPrecisionRadiusM);
    return 0;
  }
  args.allowOnly({"help", "from-trial-json", "out", "precision-radius"}, 1);
  const std::string dir = args.positional(0, "DIR");
  const std::string out = args.getOr("out", (std::filesystem::path(dir) / "report").string());
  ooe::analysis::AnalyzeOptions opt;
  opt.from_checkpoints = !args.has("from-trial-json");
  opt.object_precision_radius_m =
      args.getDouble("precision-radius", ooe::analysis::kObjectPrecisionRadiusM);
  if (!(opt.object_precision_radius_m >= 0) || !std::isfinite(opt.object_precision_radius_m))
    throw ooe::InputError("--precision-radius: must be a finite number >= 0 [m]");
  const auto a = ooe::analysis::analyzeDir(dir, opt);
  const nlohmann::json prov(ooe::runner::provenanceJson());
  const auto files = ooe::analysis::writeReport(*a, prov, out);
  ooe::analysis::printWarnings("ooe report", a->warnings);
  ooe::analysis::printWarnings("ooe report", files.warnings);
  std::printf("wrote %s (%zu files)\n", files.index_html.c_str(), files.files.size());
  return 0;
}

}  // namespace cmd_report
}  // namespace

OOE_REGISTER_COMMAND(report, "HTML report with the paper's figures (PNG, SVG, PDF)",
                     cmd_report::runReport);
