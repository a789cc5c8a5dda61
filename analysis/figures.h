#pragma once
// The paper-style figures, drawn with Cairo and written as PNG, SVG and PDF:
//  - boxPlot: time to find k = 1..K objects, one box per planner side by side (paper Fig. 3).
//    Box = quartiles (type 7), thick line = median, whiskers = min and max (no outlier rule).
//    Censored times count at the mission length; a cross on the dashed mission-end line marks each
//    box that holds censored runs, labelled with how many.
//  - foundFraction: mean over trials of the fraction of objects found by time t (step curve).
//  - coverageOverTime: per planner, the median over its runs of the observed fraction of the
//    explorable free volume at each checkpoint time (coverageCurve), with a band from the first to
//    the third quartile; planners without checkpoint coverage are left out.
//  - topView: per planner, the fastest run seen from above (paper Fig. 4): occupied voxels in gray
//    by height (the top-most voxel of each column), labelled voxels red (surface) or blue
//    (frontier), the trajectory, the ground-truth boxes and the start.

#include <optional>
#include <string>
#include <vector>

#include "analysis/found_times.h"
#include "analysis/results.h"
#include "analysis/stats.h"

namespace ooe::analysis {

struct FigureOptions {
  double width_pt = 720;   // Figure width [pt] (SVG / PDF units).
  double height_pt = 432;  // Figure height [pt].
  double png_scale = 2.0;  // PNG pixels per pt.
};

struct FigureFiles {
  std::string png, svg, pdf;  // Paths written.
  int png_width_px = 0, png_height_px = 0;
};

FigureFiles boxPlot(const ScenarioStats& stats, const std::string& base_path,
                    const FigureOptions& options = {});

FigureFiles foundFraction(const ScenarioStats& stats, const std::string& base_path,
                          const FigureOptions& options = {});

FigureFiles coverageOverTime(const ScenarioStats& stats, const std::string& base_path,
                             const FigureOptions& options = {});

struct TopViewPanel {
  std::string planner;
  long long seed = 0;
  std::string caption;                       // E.g. "all 4 found at 4.5 min".
  std::optional<MapSnapshot> map;            // Empty: no checkpoint map available.
  std::vector<TrajectorySample> trajectory;  // Up to the time shown.
  std::vector<ObjectInfo> objects;
};

FigureFiles topView(const std::vector<TopViewPanel>& panels, const std::string& base_path,
                    const FigureOptions& options = {});

// Fastest non-failed run of a planner in stats order: most objects found, then the earliest time
// at which its last one was found. Returns the index into stats.planners[p] trials (seeds), or -1.
int fastestRun(const PlannerStats& planner);

}  // namespace ooe::analysis
