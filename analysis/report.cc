#include "ooe/analysis/report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "ooe/analysis/io.h"
#include "ooe/common/status.h"

namespace ooe::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

std::string base64(const std::string& in) {
  static const char* kChars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += kChars[(v >> 18) & 63];
    out += kChars[(v >> 12) & 63];
    out += kChars[(v >> 6) & 63];
    out += kChars[v & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += kChars[(v >> 18) & 63];
    out += kChars[(v >> 12) & 63];
    out += i + 1 < in.size() ? kChars[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string safeName(const std::string& s) {
  std::string o;
  for (char c : s)
    o += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return o.empty() ? "scenario" : o;
}

std::string num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

std::string pValue(double p) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), p < 1e-4 ? "%.2e" : "%.4f", p);
  return buf;
}

// Flat "key: value" rows of a JSON object (nested objects dotted); arrays shown as JSON.
void provenanceRows(const json& j, const std::string& prefix, std::ostringstream& h) {
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object() && key.find("config") == std::string::npos) {
      provenanceRows(*it, key, h);
    } else if (it->is_string()) {
      h << "<tr><th>" << esc(key) << "</th><td>" << esc(it->get<std::string>()) << "</td></tr>\n";
    } else if (!it->is_object()) {
      h << "<tr><th>" << esc(key) << "</th><td>" << esc(it->dump()) << "</td></tr>\n";
    }
  }
}

// <figure> with the PNG inline and links to the three files (relative to index.html).
std::string figureHtml(const FigureFiles& f, const std::string& caption) {
  std::ostringstream h;
  const std::string png = fs::path(f.png).filename().string();
  const std::string svg = fs::path(f.svg).filename().string();
  const std::string pdf = fs::path(f.pdf).filename().string();
  h << "<figure><img alt=\"" << esc(caption) << "\" width=\"" << f.png_width_px / 2
    << "\" src=\"data:image/png;base64," << base64(readFile(f.png)) << "\">\n<figcaption>"
    << esc(caption) << " Files: <a href=\"" << esc(png) << "\">PNG</a> | <a href=\"" << esc(svg)
    << "\">SVG</a> | <a href=\"" << esc(pdf) << "\">PDF</a></figcaption></figure>\n";
  return h.str();
}

std::vector<TopViewPanel> topViewPanels(const ScenarioStats& st,
                                        std::vector<std::string>* warnings) {
  std::vector<TopViewPanel> panels;
  for (const auto& pl : st.planners) {
    const int i = fastestRun(pl);
    if (i < 0) continue;
    const TrialOutcome& o = *pl.runs[static_cast<size_t>(i)];
    const TrialRecord& t = *o.trial;
    TopViewPanel p;
    p.planner = pl.label();
    p.seed = t.seed;
    p.objects = t.objects;
    p.world_extent_W = t.world_extent_W;
    p.bounds_W = t.bounds_W;
    int found = 0;
    double t_end = t.sim_time_s;
    for (const auto& tk : pl.times) {
      if (!tk[static_cast<size_t>(i)].censored) {
        ++found;
        t_end = tk[static_cast<size_t>(i)].value_s;
      }
    }
    const bool all = found == st.num_objects && found > 0;
    p.caption = all ? "all " + std::to_string(found) + " found at " + num(t_end, 0) + " s"
                    : std::to_string(found) + " of " + std::to_string(st.num_objects) +
                          " found in " + num(t.sim_time_s, 0) + " s";
    if (!all) t_end = t.sim_time_s;
    // Paper Fig. 4: the run until it locates the last object: the checkpoint at that time (first
    // one at or after t_end) and the trajectory up to it.
    if (canLoadCheckpointMaps() && !t.checkpoints.empty()) {
      const CheckpointRef* cp = &t.checkpoints.back();
      for (const auto& c : t.checkpoints) {
        if (c.time_s >= t_end - 1e-9) {
          cp = &c;
          break;
        }
      }
      const fs::path f =
          fs::path(cp->file).is_absolute() ? fs::path(cp->file) : fs::path(t.dir) / cp->file;
      p.map = loadMapSnapshot(f.string());
    } else {
      warnings->push_back(t.path + ": top view without voxels (no checkpoint map readable)");
    }
    const fs::path traj = fs::path(t.dir) / "trajectory.csv";
    if (fs::exists(traj)) {
      for (const auto& s : readTrajectory(traj.string())) {
        if (s.time_s <= t_end + 1e-9) p.trajectory.push_back(s);
      }
    } else {
      warnings->push_back(traj.string() + ": missing; top view without trajectory");
    }
    panels.push_back(std::move(p));
  }
  return panels;
}

// The scenario's variants in the order of its planner groups ("" alone: the sweep has none).
std::vector<std::string> variantsOf(const ScenarioStats& st) {
  std::vector<std::string> out;
  for (const auto& pl : st.planners) {
    if (std::find(out.begin(), out.end(), pl.variant) == out.end()) out.push_back(pl.variant);
  }
  return out;
}

// The planners of one variant, named by planner alone (the title names the variant).
ScenarioStats variantView(const ScenarioStats& st, const std::string& variant) {
  ScenarioStats v = st;
  v.scenario = st.scenario + ", variant " + variant;
  v.planners.clear();
  v.comparisons.clear();
  for (const auto& pl : st.planners) {
    if (pl.variant != variant) continue;
    v.planners.push_back(pl);
    v.planners.back().variant.clear();
  }
  return v;
}

// One planner in every variant, each named by its variant.
ScenarioStats plannerView(const ScenarioStats& st, const std::string& planner) {
  ScenarioStats v = st;
  v.scenario = st.scenario + ", " + planner + " by variant";
  v.planners.clear();
  v.comparisons.clear();
  for (const auto& pl : st.planners) {
    if (pl.planner != planner) continue;
    v.planners.push_back(pl);
    v.planners.back().planner = pl.variant;
    v.planners.back().variant.clear();
  }
  return v;
}

// A median cell; "–" when no run records the value.
std::string medianCell(const BoxStats& b, int decimals, double scale = 1.0,
                       const std::string& unit = "") {
  return b.n > 0 ? num(b.median * scale, decimals) + unit : "&ndash;";
}

// A median of counts: whole unless it falls between two.
std::string countCell(const BoxStats& b) {
  return medianCell(b, b.median == std::floor(b.median) ? 0 : 1);
}

// Median time to a coverage level; "&ge;" marks a median resting on never-reached runs.
std::string coverageTimeCell(const CoverageTimeStats& c) {
  if (c.n == 0) return "&ndash;";
  return (c.medianCensored() ? "&ge; " : "") + num(c.box.median, 1) + " (" +
         std::to_string(c.reached) + "/" + std::to_string(c.n) + ")";
}

// The coverage figure and table of one scenario, or a note when no run records coverage.
std::string coverageSection(const ScenarioStats& st, const std::string& base,
                            const FigureOptions& figure, std::vector<std::string>* files) {
  std::ostringstream h;
  h << "<h3>Coverage of the explorable free volume</h3>\n";
  bool any = false, any_curve = false;
  for (const auto& pl : st.planners) {
    any |= pl.coverage.runs > 0;
    for (const auto* o : pl.runs) {
      for (const auto& c : o->trial->checkpoints) any_curve |= c.coverage.has_value();
    }
  }
  if (!any) {
    h << "<p class=\"note\">No coverage data in these trials (trial.json without "
         "<code>coverage</code>): coverage figure and table skipped.</p>\n";
    return h.str();
  }
  if (any_curve) {
    const auto f = coverageOverTime(st, base + "_coverage", figure);
    h << figureHtml(f,
                    "Observed fraction of the explorable free volume over simulated time: median "
                    "over each planner's runs at each checkpoint, band from the first to the third "
                    "quartile.");
    for (const auto* p : {&f.png, &f.svg, &f.pdf}) files->push_back(*p);
  } else {
    h << "<p class=\"note\">No checkpoint records coverage: coverage figure skipped.</p>\n";
  }
  h << "<table><tr><th class=\"l\">planner</th><th>runs</th><th>final coverage</th>"
       "<th>time to 50 % [s]</th><th>time to 90 % [s]</th><th>object-gain share</th>"
       "<th>labelled surface voxels</th><th>labelled frontier voxels</th><th>exhausted</th>"
       "</tr>\n";
  for (const auto& pl : st.planners) {
    const auto& c = pl.coverage;
    h << "<tr><td class=\"l\">" << esc(pl.label()) << "</td><td>" << c.runs << "/" << pl.runs.size()
      << "</td><td>" << medianCell(c.final, 3) << "</td><td>" << coverageTimeCell(c.t50)
      << "</td><td>" << coverageTimeCell(c.t90) << "</td><td>"
      << medianCell(c.object_gain_share, 1, 100.0, " %") << "</td><td>"
      << countCell(c.labelled_surface_last) << "</td><td>" << countCell(c.labelled_frontier_last)
      << "</td><td>" << c.exhausted << "</td></tr>\n";
  }
  h << "</table>\n<p>Medians over the runs that record each value (runs: with coverage data / "
       "all non-failed). Time to 50 % / 90 %: first checkpoint at that coverage, (reached/runs); "
       "runs that never reached it count at the mission length, &ge; marks a median resting on "
       "them. Object-gain share: planning steps whose chosen node had g<sub>obj</sub> &gt; 0. "
       "Labelled voxels: at the last checkpoint.</p>\n";
  return h.str();
}

// Whether some run of the view records first detections.
bool recordsDetections(const ScenarioStats& st) {
  for (const auto& pl : st.planners) {
    if (pl.object_search.runs > 0) return true;
  }
  return false;
}

// The object-search table of one scenario: first detection, latency, object precision.
std::string objectSearchSection(const ScenarioStats& st) {
  std::ostringstream h;
  h << "<h3>Detection and object search</h3>\n";
  bool precision = false;
  for (const auto& pl : st.planners) precision |= pl.object_search.object_precision.n > 0;
  if (!recordsDetections(st) && !precision) {
    h << "<p class=\"note\">No run records first detections (trial.json without "
         "<code>first_detections</code>) or object precision (no planner_steps.csv): table "
         "skipped.</p>\n";
    return h.str();
  }
  const auto quartiles = [](const BoxStats& b, int decimals, double scale = 1.0) {
    if (b.n == 0) return std::string("&ndash;");
    return num(b.median * scale, decimals) + " [" + num(b.q1 * scale, decimals) + ", " +
           num(b.q3 * scale, decimals) + "]";
  };
  h << "<table><tr><th class=\"l\">planner</th><th>runs</th><th>objects detected</th>"
       "<th>first detection [s]</th><th>latency found &minus; detected [s]</th>"
       "<th>found undetected</th><th>object precision [%] (runs)</th>"
       "<th>pooled [%] (steps)</th></tr>\n";
  double radius = kObjectPrecisionRadiusM;
  for (const auto& pl : st.planners) {
    const auto& o = pl.object_search;
    radius = o.precision_radius_m;
    h << "<tr><td class=\"l\">" << esc(pl.label()) << "</td><td>" << o.runs << "/" << pl.runs.size()
      << "</td><td>" << o.detected << "/" << o.objects << "</td><td>"
      << quartiles(o.first_detection, 1) << "</td><td>" << quartiles(o.latency, 1) << "</td><td>"
      << o.found_undetected << "</td><td>" << quartiles(o.object_precision, 1, 100.0) << " ("
      << o.object_precision.n << ")</td><td>"
      << (o.precision_steps > 0 ? num(100.0 * o.precision_toward / o.precision_steps, 1) + " (" +
                                      std::to_string(o.precision_steps) + ")"
                                : std::string("&ndash;"))
      << "</td></tr>\n";
  }
  h << "</table>\n<p>Median [first quartile, third quartile] (type 7) over the detected objects "
       "(first detection), the objects detected and found (latency: found time as above minus the "
       "first camera frame whose detections reported the object; found times are checkpoint "
       "times, so it includes up to one checkpoint period) and the runs with a value "
       "(object precision: of the planning steps whose chosen node had g<sub>obj</sub> &gt; 0 "
       "while an object was not yet found, the share whose goal lies within "
    << num(radius, 1)
    << " m of an object not yet found). Runs: recording first detections / all non-failed.</p>\n";
  return h.str();
}

}  // namespace

ReportFiles writeReport(const Analysis& a, const json& provenance, const std::string& out_dir,
                        const ReportOptions& options) {
  ReportFiles out;
  createDirectories(out_dir);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    << "<title>ooe report: " << esc(a.dir) << "</title>\n<style>\n"
    << "body{font-family:'DejaVu Sans',Arial,sans-serif;margin:2em;max-width:1200px;color:#222}\n"
    << "table{border-collapse:collapse;margin:1em 0;font-size:0.9em}\n"
    << "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}\n"
    << "th{background:#eee}td.l,th.l{text-align:left}\n"
    << "figure{margin:1.5em 0}figcaption{font-size:0.9em;color:#444}\n"
    << "img{max-width:100%;height:auto}\n.warn{color:#a40}\n.note{color:#555}\n</style></"
       "head><body>\n"
    << "<h1>Object-oriented exploration: time to find</h1>\n<p>Results folder: <code>" << esc(a.dir)
    << "</code>, " << a.trials.size() << " trials.</p>\n";
  if (!a.missing.empty()) {
    h << "<p class=\"warn\"><b>Incomplete: " << a.missing.size() << " of " << a.planned
      << " planned trials are missing</b> (no trial.json; a shard not run or not merged), e.g. "
      << esc(a.missing.front()) << ". Every figure and table below covers only the "
      << a.trials.size() << " trials present.</p>\n";
  }

  for (const auto& st : a.stats) {
    const std::string base = (fs::path(out_dir) / safeName(st.scenario)).string();
    h << "<h2>Scenario " << esc(st.scenario) << "</h2>\n<p>" << st.num_objects
      << " objects, mission " << num(st.mission_s, 0) << " s (" << num(st.mission_s / 60.0, 1)
      << " min); all times in seconds. Time to find k = time the k-th object was localised (&ge; "
         "found_min_voxels "
         "labelled voxels in its ground-truth box at a checkpoint), censored at the mission "
         "length.</p>\n";
    // The paper's figures for a set of planners (the scenario's, or one variant's).
    const auto figures = [&](const ScenarioStats& view, const std::string& fbase, bool top_view) {
      const auto box = boxPlot(view, fbase + "_time_to_find", options.figure);
      h << figureHtml(box, "Time to find k objects per planner (paper Fig. 3).");
      const auto frac = foundFraction(view, fbase + "_found_fraction", options.figure);
      h << figureHtml(frac, "Mean fraction of objects found over mission time.");
      for (const auto& f : {box, frac}) {
        for (const auto* p : {&f.png, &f.svg, &f.pdf}) out.files.push_back(*p);
      }
      if (recordsDetections(view)) {
        const auto det = detectionVsFound(view, fbase + "_detection_vs_found", options.figure);
        h << figureHtml(det,
                        "First detection vs found time of each detected object, per planner: "
                        "the height above y = x is the detection-to-localization latency; "
                        "crosses: detected, never found.");
        for (const auto* p : {&det.png, &det.svg, &det.pdf}) out.files.push_back(*p);
      }
      const auto panels =
          top_view ? topViewPanels(view, &out.warnings) : std::vector<TopViewPanel>{};
      if (!panels.empty()) {
        const auto top = topView(panels, fbase + "_top_view", options.top_view);
        h << figureHtml(top,
                        "Fastest run of each planner until it found its last object (paper "
                        "Fig. 4): trajectory, labelled voxels, ground-truth boxes.");
        for (const auto* f : {&top.png, &top.svg, &top.pdf}) out.files.push_back(*f);
      }
    };
    const std::vector<std::string> variants = variantsOf(st);
    if (variants.size() <= 1) {
      figures(st, base, true);
    } else {
      // Grouped by variant: the planners within each variant, then each planner across variants.
      std::set<std::string> used;
      const auto fileBase = [&](const std::string& name) {
        std::string b = base + "_" + safeName(name);
        for (int i = 2; !used.insert(b).second; ++i)
          b = base + "_" + safeName(name) + "_" + std::to_string(i);
        return b;
      };
      for (const std::string& v : variants) {
        h << "<h3>Variant " << esc(v) << "</h3>\n";
        figures(variantView(st, v), fileBase(v), true);
      }
      std::set<std::string> planners;
      for (const auto& pl : st.planners) planners.insert(pl.planner);
      for (const std::string& p : planners) {
        const ScenarioStats view = plannerView(st, p);
        if (view.planners.size() < 2) continue;
        h << "<h3>Planner " << esc(p) << " across variants</h3>\n";
        figures(view, fileBase(p + "_variants"), false);
      }
    }

    // How the runs ended: a median rests on these (runs that stopped early are censored).
    h << "<h3>How the runs ended</h3>\n<table><tr><th class=\"l\">planner</th><th>runs</th>"
         "<th>completed</th><th>exhausted</th><th>collided</th><th>failed</th><th>found all "
      << st.num_objects << "</th></tr>\n";
    for (const auto& pl : st.planners) {
      const int completed = pl.trials - pl.failed - pl.collided - pl.exhausted;
      h << "<tr><td class=\"l\">" << esc(pl.label()) << "</td><td>" << pl.trials << "</td><td>"
        << completed << "</td><td>" << pl.exhausted << "</td><td>" << pl.collided << "</td><td>"
        << pl.failed << "</td><td>" << pl.found_all << "</td></tr>\n";
    }
    h << "</table>\n<p>completed: the mission ran its length (or stopped with every object "
         "found); exhausted: the planner found nothing left to explore; collided: the vehicle "
         "touched the world; failed: the trial did not run (its message is in trial.json).</p>\n";

    h << "<h3>Time to find k objects [s]</h3>\n<table><tr><th class=\"l\">planner</th><th>k</th>"
         "<th>runs</th><th>censored</th><th>min</th><th>Q1</th><th>median</th><th>Q3</th>"
         "<th>max</th><th>found all</th><th>failed</th></tr>\n";
    for (const auto& pl : st.planners) {
      for (size_t k = 0; k < pl.box.size(); ++k) {
        const auto& b = pl.box[k];
        h << "<tr><td class=\"l\">" << esc(pl.label()) << "</td><td>" << k + 1 << "</td><td>" << b.n
          << "</td><td>" << b.censored << "</td><td>" << num(b.min, 1) << "</td><td>"
          << num(b.q1, 1) << "</td><td>" << num(b.median, 1) << "</td><td>" << num(b.q3, 1)
          << "</td><td>" << num(b.max, 1) << "</td><td>" << pl.found_all << "/" << pl.runs.size()
          << "</td><td>" << pl.failed << "</td></tr>\n";
      }
    }
    h << "</table>\n<p>Quartiles: type 7 (linear interpolation); censored runs count at the "
         "mission length.</p>\n";
    if (!st.comparisons.empty()) {
      h << "<h3>Mann&ndash;Whitney U between planners</h3>\n<table><tr><th class=\"l\">a</th>"
           "<th class=\"l\">b</th><th>k</th><th>n<sub>a</sub></th><th>n<sub>b</sub></th>"
           "<th>U<sub>a</sub></th><th>p (two-sided)</th><th class=\"l\">method</th>"
           "<th>Cliff's &delta;</th><th>paired p (seeds)</th></tr>\n";
      for (const auto& c : st.comparisons) {
        h << "<tr><td class=\"l\">" << esc(c.label_a) << "</td><td class=\"l\">" << esc(c.label_b)
          << "</td><td>" << c.k << "</td><td>" << c.test.n_a << "</td><td>" << c.test.n_b
          << "</td><td>" << num(c.test.u_a, 1) << "</td><td>" << pValue(c.test.p)
          << "</td><td class=\"l\">" << (c.test.exact ? "exact" : "normal, tie + continuity corr.")
          << "</td><td>" << num(c.test.cliffs_delta, 3) << "</td><td>"
          << (c.paired ? pValue(c.paired->p) + " (" + std::to_string(c.paired->pairs) + ")"
                       : std::string("&ndash;"))
          << "</td></tr>\n";
      }
      h << "</table>\n<p>Censored times rank above every observed time (tied with each other). "
           "&delta; &gt; 0: planner a takes longer. Paired: for two variants of one planner, the "
           "Wilcoxon signed-rank test on the seeds both ran (the same seed draws the same random "
           "numbers in both).</p>\n";
    }
    h << coverageSection(st, base, options.figure, &out.files);
    h << objectSearchSection(st);
    bool any_failed = false;
    for (const auto& pl : st.planners) any_failed |= !pl.failed_trials.empty();
    if (any_failed) {
      h << "<h3>Failed trials (excluded from the times)</h3>\n<ul>\n";
      for (const auto& pl : st.planners) {
        for (const auto& f : pl.failed_trials) h << "<li><code>" << esc(f) << "</code></li>\n";
      }
      h << "</ul>\n";
    }
  }

  h << "<h2>Provenance</h2>\n<table>\n";
  provenanceRows(analysisProvenance(a, provenance), "", h);
  h << "</table>\n";
  std::vector<std::string> warnings = a.warnings;
  warnings.insert(warnings.end(), out.warnings.begin(), out.warnings.end());
  if (!warnings.empty()) {
    h << "<h2>Warnings</h2>\n<ul class=\"warn\">\n";
    for (const auto& w : warnings) h << "<li>" << esc(w) << "</li>\n";
    h << "</ul>\n";
  }
  h << "</body></html>\n";
  out.index_html = (fs::path(out_dir) / "index.html").string();
  writeFileAtomic(out.index_html, h.str());
  out.files.push_back(out.index_html);
  return out;
}

}  // namespace ooe::analysis
