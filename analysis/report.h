#pragma once
// `ooe report DIR`: DIR/report/index.html, self-contained (figures inline as base64 PNG data URIs,
// no scripts, inline CSS), plus each figure as PNG, SVG and PDF beside it: the box plot of time to
// find 1..K objects (Fig. 3), the top view of each planner's fastest run (Fig. 4), the fraction of
// objects found over time, the coverage of the explorable free volume over time (when the trials
// record it), the statistics tables and the provenance.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ooe/analysis/analyze.h"
#include "ooe/analysis/figures.h"

namespace ooe::analysis {

struct ReportOptions {
  FigureOptions figure;  // Size of the box-plot and found-fraction figures.
  FigureOptions top_view{.width_pt = 900, .height_pt = 520, .png_scale = 2.0};
};

struct ReportFiles {
  std::string index_html;
  std::vector<std::string> files;  // Every file written (figures and index.html).
  std::vector<std::string> warnings;
};

// RFC 4648 base64.
std::string base64(const std::string& bytes);

// Writes the report into out_dir (usually DIR/report). provenance: of the ooe making the report.
ReportFiles writeReport(const Analysis& a, const nlohmann::json& provenance,
                        const std::string& out_dir, const ReportOptions& options = {});

}  // namespace ooe::analysis
