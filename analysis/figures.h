#pragma once
// The paper-style figures, drawn with Cairo and written as PNG, SVG and PDF:
//  - boxPlot: time to find k = 1..K objects, one box per planner side by side (paper Fig. 3).
//    Box = quartiles (type 7), thick line = median, whiskers = Tukey's 1.5 IQR (tukeyWhiskers, as
//    matplotlib), runs beyond them as open circles. Censored times count at the mission length;
//    a cross on the dashed mission-end line marks each box that holds censored runs, labelled
//    with how many.
//  - foundFraction: mean over trials of the fraction of objects found by time t (step curve),
//    each planner in its own line width and dash pattern, so that equal curves stay visible.
//  Times are in seconds in every figure, as in the tables and the results files.
//  - coverageOverTime: per planner, the median over its runs of the observed fraction of the
//    explorable free volume at each checkpoint time (coverageCurve), with a band from the first to
//    the third quartile; planners without checkpoint coverage are left out.
//  - detectionVsFound: per planner whose runs record first detections, one square panel: each
//    detected object of each run as a point (x its first detection, y its found time), the
//    objects detected but never found as crosses on the mission-end line, and y = x (found when
//    first detected): the height above that line is the detection-to-localization latency. As
//    tall as its panels need (height_pt bounds them).
//  - topView: per planner, the fastest run seen from above (paper Fig. 4): occupied voxels in gray
//    by height (the top-most voxel of each column), labelled voxels red (surface) or blue
//    (frontier), the trajectory, every ground-truth box, the world's extent, the bounds and the
//    start; the figure is as tall as its panels need. The gray columns are merged into
//    rectangles (one path per gray level), so the SVG of a 20 x 20 m maze stays well under 1 MB.

#include <optional>
#include <string>
#include <vector>

#include "ooe/analysis/found_times.h"
#include "ooe/analysis/results.h"
#include "ooe/analysis/stats.h"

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

FigureFiles detectionVsFound(const ScenarioStats& stats, const std::string& base_path,
                             const FigureOptions& options = {});

struct TopViewPanel {
  std::string planner;
  long long seed = 0;
  std::string caption;                       // E.g. "all 4 found at 4.5 min".
  std::optional<MapSnapshot> map;            // Empty: no checkpoint map available.
  std::vector<TrajectorySample> trajectory;  // Up to the time shown.
  std::vector<ObjectInfo> objects;
  std::optional<AlignedBox> world_extent_W;  // The world mesh's extent (trial.json "world").
  std::optional<AlignedBox> bounds_W;        // The exploration bounds (config).
};

FigureFiles topView(const std::vector<TopViewPanel>& panels, const std::string& base_path,
                    const FigureOptions& options = {});

// The top view's gray layer: the top-most occupied voxel of each map column as one of
// kGrayLevels levels of its height in [zlo, zhi] (0 = lowest), merged into rectangles that cover
// every column exactly once: runs of one level along x, stacked along y while a run of the next
// row has the same extent and level. A 20 x 20 m map at 0.2 m has 10^4 columns: drawn one
// rectangle each, three panels made a 6 MB SVG.
constexpr int kGrayLevels = 16;
struct GrayRect {
  long x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // Voxel index ranges [x0, x1) x [y0, y1).
  int level = 0;
};
std::vector<GrayRect> topViewColumns(const MapSnapshot& map, double zlo, double zhi);

// Douglas-Peucker: the points of a polyline kept so that no dropped point is farther than
// `tolerance` from the simplified line; the first and last are always kept.
std::vector<Eigen::Vector2d> simplifyPolyline(const std::vector<Eigen::Vector2d>& points,
                                              double tolerance);

// A tick label: v with `decimals` decimals, never "-0".
std::string tickLabel(double v, int decimals);

// Fastest non-failed run of a planner in stats order: most objects found, then the earliest time
// at which its last one was found. Returns the index into stats.planners[p] trials (seeds), or -1.
int fastestRun(const PlannerStats& planner);

}  // namespace ooe::analysis
