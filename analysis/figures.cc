#include "ooe/analysis/figures.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

namespace ooe::analysis {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFont = "DejaVu Sans";

struct Rgb {
  double r, g, b;
};

// Colour-blind-safe palette (Okabe-Ito), one colour per planner in name order.
Rgb plannerColor(size_t i) {
  static const Rgb kPalette[] = {
      {0.000, 0.447, 0.698}, {0.902, 0.624, 0.000}, {0.000, 0.620, 0.451}, {0.800, 0.475, 0.655},
      {0.337, 0.706, 0.914}, {0.835, 0.369, 0.000}, {0.941, 0.894, 0.259}};
  return kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

void setColor(cairo_t* cr, const Rgb& c, double a = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, a);
}

void font(cairo_t* cr, double size_pt, bool bold = false) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_pt);
}

// Text anchored at (x, y): ax, ay in [0, 1] (0 = left / top, 0.5 = centre, 1 = right / bottom).
void text(cairo_t* cr, const std::string& s, double x, double y, double ax, double ay,
          double angle_rad = 0) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle_rad);
  const double h = fe.ascent;
  cairo_move_to(cr, -ax * e.x_advance, -ay * h + h);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

double textWidth(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

std::string fmt(double v, int decimals) { return tickLabel(v, decimals); }

// "Nice" tick step for a range (1, 2, 5 x 10^n) giving about `target` ticks.
double niceStep(double range, int target) {
  if (!(range > 0)) return 1;
  const double raw = range / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

int decimalsFor(double step) {
  return step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
}

// A plot area mapping data (x, y) to the page.
struct Axes {
  double left, top, width, height;  // Page rectangle [pt].
  double x0, x1, y0, y1;            // Data range.
  double px(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double py(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
};

void drawFrame(cairo_t* cr, const Axes& ax) {
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, ax.left, ax.top, ax.width, ax.height);
  cairo_stroke(cr);
}

void drawYTicks(cairo_t* cr, const Axes& ax, double step, bool grid) {
  font(cr, 11);
  const int dec = decimalsFor(step);
  for (double v = std::ceil(ax.y0 / step) * step; v <= ax.y1 + 1e-9 * step; v += step) {
    const double y = ax.py(v);
    if (grid) {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_set_line_width(cr, 0.6);
      cairo_move_to(cr, ax.left, y);
      cairo_line_to(cr, ax.left + ax.width, y);
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_set_line_width(cr, 1.0);
    cairo_move_to(cr, ax.left - 4, y);
    cairo_line_to(cr, ax.left, y);
    cairo_stroke(cr);
    text(cr, fmt(v, dec), ax.left - 7, y, 1.0, 0.5);
  }
}

void drawXTicks(cairo_t* cr, const Axes& ax, double step) {
  font(cr, 11);
  const int dec = decimalsFor(step);
  for (double v = std::ceil(ax.x0 / step) * step; v <= ax.x1 + 1e-9 * step; v += step) {
    const double x = ax.px(v);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_set_line_width(cr, 1.0);
    cairo_move_to(cr, x, ax.top + ax.height);
    cairo_line_to(cr, x, ax.top + ax.height + 4);
    cairo_stroke(cr);
    text(cr, fmt(v, dec), x, ax.top + ax.height + 7, 0.5, 0.0);
  }
}

void axisLabels(cairo_t* cr, const Axes& ax, const std::string& xlabel, const std::string& ylabel) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  font(cr, 13);
  text(cr, xlabel, ax.left + ax.width / 2, ax.top + ax.height + 26, 0.5, 0.0);
  text(cr, ylabel, ax.left - 48, ax.top + ax.height / 2, 0.5, 0.5, -M_PI / 2);
}

void title(cairo_t* cr, const std::string& s, double width_pt) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  font(cr, 15, true);
  text(cr, s, width_pt / 2, 12, 0.5, 0.0);
}

// Legend entries: a swatch drawer and a label, in a framed box with top-right corner at (x, y).
struct LegendEntry {
  std::function<void(cairo_t*, double x, double y)> swatch;  // Draws in [x, x+18] x [y-6, y+6].
  std::string label;
};

// Width of legend() for these entries [pt].
double legendWidth(cairo_t* cr, const std::vector<LegendEntry>& entries) {
  font(cr, 11);
  double w = 0;
  for (const auto& e : entries) w = std::max(w, textWidth(cr, e.label));
  return w + 18 + 3 * 6;
}

void legend(cairo_t* cr, const std::vector<LegendEntry>& entries, double right, double top) {
  font(cr, 11);
  double w = 0;
  for (const auto& e : entries) w = std::max(w, textWidth(cr, e.label));
  const double row = 17, pad = 6;
  const double bw = w + 18 + 3 * pad, bh = row * static_cast<double>(entries.size()) + pad;
  const double left = right - bw;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, left, top, bw, bh);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 0.8);
  cairo_stroke(cr);
  for (size_t i = 0; i < entries.size(); ++i) {
    const double y = top + pad / 2 + row * (static_cast<double>(i) + 0.5);
    entries[i].swatch(cr, left + pad, y);
    cairo_set_source_rgb(cr, 0, 0, 0);
    font(cr, 11);
    text(cr, entries[i].label, left + 2 * pad + 18, y, 0.0, 0.5);
  }
}

LegendEntry boxSwatch(const Rgb& c, const std::string& label) {
  return {[c](cairo_t* cr, double x, double y) {
            setColor(cr, c, 0.55);
            cairo_rectangle(cr, x, y - 6, 18, 12);
            cairo_fill_preserve(cr);
            setColor(cr, c);
            cairo_set_line_width(cr, 1.2);
            cairo_stroke(cr);
          },
          label};
}

LegendEntry bandSwatch(const Rgb& c, double alpha, const std::string& label) {
  return {[c, alpha](cairo_t* cr, double x, double y) {
            setColor(cr, c, alpha);
            cairo_rectangle(cr, x, y - 6, 18, 12);
            cairo_fill(cr);
          },
          label};
}

LegendEntry lineSwatch(const Rgb& c, double width, const std::string& label, bool dashed = false) {
  return {[c, width, dashed](cairo_t* cr, double x, double y) {
            setColor(cr, c);
            cairo_set_line_width(cr, width);
            if (dashed) {
              const double d[] = {4, 3};
              cairo_set_dash(cr, d, 2, 0);
            }
            cairo_move_to(cr, x, y);
            cairo_line_to(cr, x + 18, y);
            cairo_stroke(cr);
            cairo_set_dash(cr, nullptr, 0, 0);
          },
          label};
}

// Per planner index a line width and dash pattern: curves that coincide stay visible (a later,
// thinner or dashed one over an earlier, wider one).
struct LineStyle {
  double width = 2.0;
  std::vector<double> dash;  // Empty: solid.
  void apply(cairo_t* cr) const {
    cairo_set_line_width(cr, width);
    cairo_set_dash(cr, dash.empty() ? nullptr : dash.data(), static_cast<int>(dash.size()), 0);
  }
};

LineStyle lineStyle(size_t i) {
  static const std::vector<double> kDashes[] = {{}, {7, 3}, {2, 2}, {8, 3, 2, 3}};
  return {std::max(1.2, 3.4 - 0.7 * static_cast<double>(i % 4)), kDashes[i % 4]};
}

LegendEntry styledSwatch(const Rgb& c, const LineStyle& style, const std::string& label) {
  return {[c, style](cairo_t* cr, double x, double y) {
            setColor(cr, c);
            style.apply(cr);
            cairo_move_to(cr, x, y);
            cairo_line_to(cr, x + 18, y);
            cairo_stroke(cr);
            cairo_set_dash(cr, nullptr, 0, 0);
          },
          label};
}

void cross(cairo_t* cr, double x, double y, double r) {
  cairo_move_to(cr, x - r, y - r);
  cairo_line_to(cr, x + r, y + r);
  cairo_move_to(cr, x - r, y + r);
  cairo_line_to(cr, x + r, y - r);
  cairo_stroke(cr);
}

LegendEntry crossSwatch(const std::string& label) {
  return {[](cairo_t* cr, double x, double y) {
            cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
            cairo_set_line_width(cr, 1.6);
            cross(cr, x + 9, y, 4);
          },
          label};
}

LegendEntry outlierSwatch(const std::string& label) {
  return {[](cairo_t* cr, double x, double y) {
            cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
            cairo_set_line_width(cr, 1.2);
            cairo_new_path(cr);
            cairo_arc(cr, x + 9, y, 3, 0, 2 * M_PI);
            cairo_stroke(cr);
          },
          label};
}

LegendEntry squareSwatch(const Rgb& c, const std::string& label) {
  return {[c](cairo_t* cr, double x, double y) {
            setColor(cr, c);
            cairo_rectangle(cr, x + 4, y - 5, 10, 10);
            cairo_fill(cr);
          },
          label};
}

void checkSurface(cairo_surface_t* s, const std::string& path) {
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(path + ": cairo: " + cairo_status_to_string(cairo_surface_status(s)));
  }
}

// Renders draw() to base.png, base.svg and base.pdf, each written to a temp name then renamed.
FigureFiles render(const std::string& base, const FigureOptions& o,
                   const std::function<void(cairo_t*)>& draw) {
  const fs::path bp(base);
  if (bp.has_parent_path()) createDirectories(bp.parent_path().string());
  const std::string suffix = ".tmp." + std::to_string(::getpid());
  FigureFiles files;
  files.png = base + ".png";
  files.svg = base + ".svg";
  files.pdf = base + ".pdf";
  auto paint = [&](cairo_surface_t* s, double scale) {
    cairo_t* cr = cairo_create(s);
    cairo_scale(cr, scale, scale);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    draw(cr);
    const cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (st != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(base + ": cairo: " + cairo_status_to_string(st));
  };
  {
    files.png_width_px = static_cast<int>(std::lround(o.width_pt * o.png_scale));
    files.png_height_px = static_cast<int>(std::lround(o.height_pt * o.png_scale));
    cairo_surface_t* s =
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, files.png_width_px, files.png_height_px);
    checkSurface(s, files.png);
    paint(s, o.png_scale);
    const std::string tmp = files.png + suffix;
    const cairo_status_t st = cairo_surface_write_to_png(s, tmp.c_str());
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) throw OutputError(tmp + ": cannot write PNG");
    fs::rename(tmp, files.png);
  }
  // The vector formats: one surface constructor each, the same paint / finish / rename.
  const auto writeVector = [&](const std::string& path, auto create) {
    const std::string tmp = path + suffix;
    cairo_surface_t* s = create(tmp.c_str(), o.width_pt, o.height_pt);
    checkSurface(s, tmp);
    paint(s, 1.0);
    cairo_surface_finish(s);
    checkSurface(s, tmp);
    cairo_surface_destroy(s);
    fs::rename(tmp, path);
  };
  writeVector(files.svg, cairo_svg_surface_create);
  writeVector(files.pdf, cairo_pdf_surface_create);
  return files;
}

}  // namespace

FigureFiles boxPlot(const ScenarioStats& st, const std::string& base, const FigureOptions& o) {
  return render(base, o, [&](cairo_t* cr) {
    const int K = std::max(1, st.num_objects);
    const size_t P = std::max<size_t>(1, st.planners.size());
    const double mission_s = st.mission_s;
    std::vector<LegendEntry> entries;
    for (size_t p = 0; p < st.planners.size(); ++p) {
      entries.push_back(boxSwatch(
          plannerColor(p),
          st.planners[p].label() + " (" + std::to_string(st.planners[p].runs.size()) + " runs)"));
    }
    entries.push_back(outlierSwatch("run beyond the whiskers"));
    entries.push_back(crossSwatch("censored at mission end (count)"));
    // Legend right of the plot, as wide as its longest label, where no box can hide it.
    const double legend_w = legendWidth(cr, entries);
    Axes ax{70,
            40,
            std::max(160.0, o.width_pt - 70 - 20 - legend_w),
            o.height_pt - 40 - 62,
            0.5,
            K + 0.5,
            0,
            std::max(1e-3, mission_s * 1.08)};
    title(cr, "Time to find k objects: " + st.scenario, o.width_pt);
    drawYTicks(cr, ax, niceStep(ax.y1, 6), true);
    // Mission end: where censored runs sit.
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 1.0);
    const double dash[] = {5, 4};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, ax.left, ax.py(mission_s));
    cairo_line_to(cr, ax.left + ax.width, ax.py(mission_s));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    font(cr, 10);
    text(cr, "mission end " + fmt(mission_s, 0) + " s", ax.left + 4, ax.py(mission_s) - 3, 0.0,
         1.0);
    const double group_w = ax.width / K;
    const double box_w = std::min(40.0, 0.8 * group_w / static_cast<double>(P));
    for (int k = 1; k <= K; ++k) {
      const double cx = ax.px(k);
      // k tick and label.
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      cairo_move_to(cr, cx, ax.top + ax.height);
      cairo_line_to(cr, cx, ax.top + ax.height + 4);
      cairo_stroke(cr);
      font(cr, 11);
      text(cr, std::to_string(k), cx, ax.top + ax.height + 7, 0.5, 0.0);
      for (size_t p = 0; p < st.planners.size(); ++p) {
        const auto& pl = st.planners[p];
        if (static_cast<size_t>(k) > pl.box.size() || pl.box[k - 1].n == 0) continue;
        const auto& b = pl.box[k - 1];
        const Whiskers wh = tukeyWhiskers(pl.times[static_cast<size_t>(k - 1)], b);
        const double x =
            cx + (static_cast<double>(p) - (static_cast<double>(P) - 1) / 2) * box_w * 1.15;
        const Rgb c = plannerColor(p);
        // Whiskers: Tukey's 1.5 IQR.
        setColor(cr, c);
        cairo_set_line_width(cr, 1.2);
        cairo_move_to(cr, x, ax.py(wh.low));
        cairo_line_to(cr, x, ax.py(b.q1));
        cairo_move_to(cr, x, ax.py(b.q3));
        cairo_line_to(cr, x, ax.py(wh.high));
        cairo_move_to(cr, x - box_w / 4, ax.py(wh.low));
        cairo_line_to(cr, x + box_w / 4, ax.py(wh.low));
        cairo_move_to(cr, x - box_w / 4, ax.py(wh.high));
        cairo_line_to(cr, x + box_w / 4, ax.py(wh.high));
        cairo_stroke(cr);
        // Box: quartiles.
        const double y3 = ax.py(b.q3), y1 = ax.py(b.q1);
        cairo_rectangle(cr, x - box_w / 2, y3, box_w, std::max(0.8, y1 - y3));
        setColor(cr, c, 0.45);
        cairo_fill_preserve(cr);
        setColor(cr, c);
        cairo_stroke(cr);
        // Median.
        cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
        cairo_set_line_width(cr, 2.4);
        cairo_move_to(cr, x - box_w / 2, ax.py(b.median));
        cairo_line_to(cr, x + box_w / 2, ax.py(b.median));
        cairo_stroke(cr);
        // Outliers: open circles (censored ones are the cross at the mission end).
        setColor(cr, c);
        cairo_set_line_width(cr, 1.2);
        for (const auto& t : wh.outliers) {
          if (t.censored) continue;
          cairo_new_sub_path(cr);
          cairo_arc(cr, x, ax.py(t.value_s), 3, 0, 2 * M_PI);
        }
        cairo_stroke(cr);
        if (b.censored > 0) {
          cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
          cairo_set_line_width(cr, 1.6);
          cross(cr, x, ax.py(mission_s), 4);
          font(cr, 10);
          text(cr, std::to_string(b.censored), x, ax.py(mission_s) - 7, 0.5, 1.0);
        }
      }
    }
    drawFrame(cr, ax);
    axisLabels(cr, ax, "objects found k", "time to find k objects [s]");
    legend(cr, entries, o.width_pt - 8, ax.top);
    font(cr, 10);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    const double note_y = ax.top + 17.0 * static_cast<double>(entries.size()) + 16;
    text(cr, "box: quartiles (type 7); bar: median", o.width_pt - 8, note_y, 1.0, 0.0);
    text(cr, "whiskers: furthest runs within 1.5 IQR", o.width_pt - 8, note_y + 14, 1.0, 0.0);
    text(cr, "censored runs count at mission end", o.width_pt - 8, note_y + 28, 1.0, 0.0);
  });
}

FigureFiles foundFraction(const ScenarioStats& st, const std::string& base,
                          const FigureOptions& o) {
  return render(base, o, [&](cairo_t* cr) {
    const double mission_s = st.mission_s;
    Axes ax{70, 40, o.width_pt - 90, o.height_pt - 40 - 62, 0, std::max(1e-3, mission_s), 0, 1.05};
    title(cr, "Fraction of objects found over time: " + st.scenario, o.width_pt);
    drawYTicks(cr, ax, 0.2, true);
    drawXTicks(cr, ax, niceStep(ax.x1, 8));
    std::vector<LegendEntry> entries;
    const int K = st.num_objects;
    for (size_t p = 0; p < st.planners.size(); ++p) {
      const auto& pl = st.planners[p];
      const size_t n = pl.runs.size();
      if (K == 0 || n == 0) continue;
      // Events: each observed time to find k adds 1 / (K n) to the mean fraction.
      std::vector<double> events;
      for (const auto& tk : pl.times) {
        for (const auto& t : tk) {
          if (!t.censored) events.push_back(t.value_s);
        }
      }
      std::sort(events.begin(), events.end());
      const double inc = 1.0 / (static_cast<double>(K) * static_cast<double>(n));
      const Rgb c = plannerColor(p);
      const LineStyle style = lineStyle(p);
      setColor(cr, c);
      style.apply(cr);
      double f = 0;
      cairo_move_to(cr, ax.px(0), ax.py(0));
      for (double e : events) {
        cairo_line_to(cr, ax.px(e), ax.py(f));
        f += inc;
        cairo_line_to(cr, ax.px(e), ax.py(f));
      }
      cairo_line_to(cr, ax.px(ax.x1), ax.py(f));
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      entries.push_back(
          styledSwatch(c, style, pl.label() + " (mean of " + std::to_string(n) + " runs)"));
    }
    drawFrame(cr, ax);
    axisLabels(cr, ax, "mission time [s]", "objects found [fraction of " + std::to_string(K) + "]");
    legend(cr, entries, ax.left + ax.width - 6, ax.top + ax.height - 6 - 17.0 * entries.size() - 6);
  });
}

FigureFiles coverageOverTime(const ScenarioStats& st, const std::string& base,
                             const FigureOptions& o) {
  std::vector<CoverageCurve> curves;
  double t_max = st.mission_s;
  for (const auto& pl : st.planners) {
    curves.push_back(coverageCurve(pl));
    if (!curves.back().time_s.empty()) t_max = std::max(t_max, curves.back().time_s.back());
  }
  return render(base, o, [&](cairo_t* cr) {
    Axes ax{70, 40, o.width_pt - 90, o.height_pt - 40 - 62, 0, std::max(1e-3, t_max), 0, 1.05};
    title(cr, "Coverage over time: " + st.scenario, o.width_pt);
    drawYTicks(cr, ax, 0.2, true);
    drawXTicks(cr, ax, niceStep(ax.x1, 8));
    // Bands first, so that no band hides another planner's median.
    for (size_t p = 0; p < curves.size(); ++p) {
      const auto& c = curves[p];
      if (c.time_s.empty()) continue;
      setColor(cr, plannerColor(p), 0.18);
      cairo_move_to(cr, ax.px(c.time_s[0]), ax.py(c.q1[0]));
      for (size_t i = 1; i < c.time_s.size(); ++i)
        cairo_line_to(cr, ax.px(c.time_s[i]), ax.py(c.q1[i]));
      for (size_t i = c.time_s.size(); i-- > 0;)
        cairo_line_to(cr, ax.px(c.time_s[i]), ax.py(c.q3[i]));
      cairo_close_path(cr);
      cairo_fill(cr);
    }
    std::vector<LegendEntry> entries;
    for (size_t p = 0; p < curves.size(); ++p) {
      const auto& c = curves[p];
      if (c.time_s.empty()) continue;  // No checkpoint coverage: not drawn.
      const Rgb col = plannerColor(p);
      cairo_save(cr);
      setColor(cr, col);
      lineStyle(p).apply(cr);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      cairo_move_to(cr, ax.px(c.time_s[0]), ax.py(c.median[0]));
      for (size_t i = 1; i < c.time_s.size(); ++i) {
        cairo_line_to(cr, ax.px(c.time_s[i]), ax.py(c.median[i]));
      }
      if (c.time_s.size() == 1) {  // One checkpoint: a dot, not an invisible line.
        cairo_new_path(cr);
        cairo_arc(cr, ax.px(c.time_s[0]), ax.py(c.median[0]), 2.5, 0, 2 * M_PI);
      }
      cairo_stroke(cr);
      cairo_restore(cr);
      entries.push_back(styledSwatch(
          col, lineStyle(p),
          st.planners[p].label() + " (median of " + std::to_string(c.runs) + " runs)"));
    }
    drawFrame(cr, ax);
    axisLabels(cr, ax, "simulated time [s]", "observed fraction of explorable volume");
    entries.push_back(bandSwatch({0.3, 0.3, 0.3}, 0.25, "band: first to third quartile"));
    legend(cr, entries, ax.left + ax.width - 6, ax.top + ax.height - 6 - 17.0 * entries.size() - 6);
  });
}

FigureFiles detectionVsFound(const ScenarioStats& st, const std::string& base,
                             const FigureOptions& options) {
  // The planners whose runs record first detections, each its own panel.
  std::vector<size_t> shown;
  for (size_t p = 0; p < st.planners.size(); ++p) {
    if (st.planners[p].object_search.runs > 0) shown.push_back(p);
  }
  // Layout: square panels side by side; the figure is as tall as they need (as topView).
  const size_t n = std::max<size_t>(1, shown.size());
  const double top = 48, gap = 64, below = 70, legend_h = 44;
  const double side = std::max(
      60.0,
      std::min((options.width_pt - 16 - gap * static_cast<double>(n)) / static_cast<double>(n),
               options.height_pt - top - below - legend_h));
  FigureOptions o = options;
  if (!shown.empty()) o.height_pt = std::ceil(top + side + below + legend_h);
  return render(base, o, [&](cairo_t* cr) {
    title(cr, "First detection vs found time: " + st.scenario, o.width_pt);
    const double mission_s = std::max(1e-3, st.mission_s);
    const Rgb kGray{0.3, 0.3, 0.3};
    // Two rows: the marks, then the lines.
    const std::vector<std::vector<LegendEntry>> rows = {
        {{[](cairo_t* c, double x, double y) {
            cairo_set_source_rgba(c, 0.2, 0.2, 0.2, 0.6);
            cairo_new_path(c);
            cairo_arc(c, x + 9, y, 3, 0, 2 * M_PI);
            cairo_fill(c);
          },
          "an object of a run: x its first detection, y its found time"},
         crossSwatch("detected, never found (on the mission end)")},
        {lineSwatch(kGray, 1.0, "y = x: found when first detected", true),
         lineSwatch({0.6, 0.6, 0.6}, 1.0, "mission end", true)}};
    if (shown.empty()) {
      cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
      font(cr, 13);
      text(cr, "no run records first detections (trial.json first_detections)", o.width_pt / 2,
           o.height_pt / 2, 0.5, 0.5);
      return;
    }
    const double used = static_cast<double>(n) * (side + gap);
    const double x_start = std::max(0.0, (o.width_pt - 16 - used) / 2);
    const double step = niceStep(mission_s, 5);
    for (size_t i = 0; i < n; ++i) {
      const PlannerStats& pl = st.planners[shown[i]];
      const Rgb c = plannerColor(shown[i]);
      Axes ax{x_start + gap + static_cast<double>(i) * (side + gap),
              top,
              side,
              side,
              0,
              mission_s * 1.08,
              0,
              mission_s * 1.08};
      drawYTicks(cr, ax, step, true);
      drawXTicks(cr, ax, step);
      // y = x: found the moment it was first detected; above it: the latency.
      cairo_set_source_rgb(cr, kGray.r, kGray.g, kGray.b);
      cairo_set_line_width(cr, 1.0);
      const double dash[] = {5, 4};
      cairo_set_dash(cr, dash, 2, 0);
      cairo_move_to(cr, ax.px(0), ax.py(0));
      cairo_line_to(cr, ax.px(ax.x1), ax.py(ax.y1));
      cairo_stroke(cr);
      // Mission end: where the never-found sit.
      cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
      cairo_move_to(cr, ax.left, ax.py(mission_s));
      cairo_line_to(cr, ax.left + ax.width, ax.py(mission_s));
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      int never_found = 0;
      for (const auto* run : pl.runs) {
        if (!run->trial->records_first_detections) continue;
        for (size_t k = 0; k < run->first_detection_s.size(); ++k) {
          const auto& d = run->first_detection_s[k];
          if (!d) continue;
          if (k < run->found.times_s.size() && run->found.times_s[k]) {
            const double f = *run->found.times_s[k];
            setColor(cr, c, 0.6);
            cairo_new_path(cr);
            cairo_arc(cr, ax.px(*d), ax.py(std::min(f, ax.y1)), 3, 0, 2 * M_PI);
            cairo_fill(cr);
          } else {
            ++never_found;
            setColor(cr, c);
            cairo_set_line_width(cr, 1.4);
            cross(cr, ax.px(*d), ax.py(mission_s), 3.5);
          }
        }
      }
      drawFrame(cr, ax);
      const ObjectSearchStats& os = pl.object_search;
      cairo_set_source_rgb(cr, 0, 0, 0);
      font(cr, 12, true);
      text(cr, pl.label() + " (" + std::to_string(os.runs) + " runs)", ax.left + ax.width / 2,
           ax.top - 4, 0.5, 1.0);
      font(cr, 11);
      text(cr, "first detection [s]", ax.left + ax.width / 2, ax.top + ax.height + 22, 0.5, 0.0);
      text(cr, "found [s]", ax.left - 44, ax.top + ax.height / 2, 0.5, 0.5, -M_PI / 2);
      font(cr, 10);
      std::string line1 = std::to_string(os.detected) + "/" + std::to_string(os.objects) +
                          " detected, " + std::to_string(never_found) + " never found";
      if (os.found_undetected > 0)
        line1 += ", " + std::to_string(os.found_undetected) + " found undetected";
      const std::string line2 = os.latency.n > 0
                                    ? "median latency " + fmt(os.latency.median, 1) + " s"
                                    : std::string("no object detected and found");
      text(cr, line1, ax.left + ax.width / 2, ax.top + ax.height + 40, 0.5, 0.0);
      text(cr, line2, ax.left + ax.width / 2, ax.top + ax.height + 53, 0.5, 0.0);
    }
    // Legend along the bottom.
    for (size_t r = 0; r < rows.size(); ++r) {
      double x = 20;
      const double y = o.height_pt - 32 + 18 * static_cast<double>(r);
      for (const auto& e : rows[r]) {
        e.swatch(cr, x, y);
        cairo_set_source_rgb(cr, 0, 0, 0);
        font(cr, 11);
        text(cr, e.label, x + 24, y, 0.0, 0.5);
        x += 24 + textWidth(cr, e.label) + 16;
      }
    }
  });
}

int fastestRun(const PlannerStats& pl) {
  int best = -1;
  int best_found = -1;
  double best_time = 0;
  for (size_t i = 0; i < pl.runs.size(); ++i) {
    int found = 0;
    double last = 0;
    for (const auto& tk : pl.times) {
      if (!tk[i].censored) {
        ++found;
        last = tk[i].value_s;
      }
    }
    if (found > best_found || (found == best_found && last < best_time)) {
      best = static_cast<int>(i);
      best_found = found;
      best_time = last;
    }
  }
  return best;
}

std::vector<GrayRect> topViewColumns(const MapSnapshot& map, double zlo, double zhi) {
  const double r = map.voxel_size_m;
  std::map<std::pair<long, long>, double> top_z;  // (y, x) -> top z: rows in order.
  for (const auto& c : map.occupied_W) {
    const auto key =
        std::make_pair(std::lround(std::floor(c.y() / r)), std::lround(std::floor(c.x() / r)));
    auto it = top_z.find(key);
    if (it == top_z.end() || c.z() > it->second) top_z[key] = c.z();
  }
  const auto levelOf = [&](double z) {
    const int l = static_cast<int>(std::floor((z - zlo) / (zhi - zlo) * kGrayLevels));
    return std::clamp(l, 0, kGrayLevels - 1);
  };
  std::vector<GrayRect> done;
  std::map<std::tuple<long, long, int>, GrayRect> open;  // Rectangles reaching the row before.
  long row = std::numeric_limits<long>::min();
  std::map<std::tuple<long, long, int>, GrayRect> next;
  const auto closeRow = [&] {
    for (auto& [k, rect] : open) done.push_back(rect);  // Not continued in this row.
    open.swap(next);
    next.clear();
  };
  for (auto it = top_z.begin(); it != top_z.end();) {
    const long y = it->first.first;
    if (y != row) {
      if (row != std::numeric_limits<long>::min()) {
        if (y != row + 1) {  // A gap of rows: nothing continues.
          closeRow();
          closeRow();
        } else {
          closeRow();
        }
      }
      row = y;
    }
    // One run: consecutive x of one level.
    const long x0 = it->first.second;
    const int level = levelOf(it->second);
    long x1 = x0 + 1;
    ++it;
    while (it != top_z.end() && it->first.first == y && it->first.second == x1 &&
           levelOf(it->second) == level) {
      ++x1;
      ++it;
    }
    const auto key = std::make_tuple(x0, x1, level);
    const auto prev = open.find(key);
    if (prev != open.end()) {
      GrayRect grown = prev->second;
      grown.y1 = y + 1;
      next[key] = grown;
      open.erase(prev);
    } else {
      next[key] = GrayRect{x0, x1, y, y + 1, level};
    }
  }
  closeRow();
  closeRow();
  return done;
}

std::vector<Eigen::Vector2d> simplifyPolyline(const std::vector<Eigen::Vector2d>& points,
                                              double tolerance) {
  if (points.size() <= 2) return points;
  std::vector<bool> keep(points.size(), false);
  keep.front() = keep.back() = true;
  // Douglas-Peucker with an explicit stack (a 15-minute trajectory has ~9000 samples).
  std::vector<std::pair<size_t, size_t>> stack = {{0, points.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const Eigen::Vector2d ab = points[b] - points[a];
    const double len = ab.norm();
    double worst = -1;
    size_t at = a;
    for (size_t i = a + 1; i < b; ++i) {
      const Eigen::Vector2d ap = points[i] - points[a];
      const double d = len > 1e-12 ? std::abs(ab.x() * ap.y() - ab.y() * ap.x()) / len : ap.norm();
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst > tolerance) {
      keep[at] = true;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < points.size(); ++i) {
    if (keep[i]) out.push_back(points[i]);
  }
  return out;
}

std::string tickLabel(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  // A tick at -0.0001 prints "-0": a zero has no sign.
  const std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) return s.substr(1);
  return s;
}

FigureFiles topView(const std::vector<TopViewPanel>& panels, const std::string& base,
                    const FigureOptions& options) {
  // One data range for all panels, so they compare directly: the map, the trajectories, every
  // ground-truth box, the world's extent and the exploration bounds.
  Eigen::Vector2d lo(1e18, 1e18), hi(-1e18, -1e18);
  double zlo = 1e18, zhi = -1e18;
  auto grow = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  };
  for (const auto& pn : panels) {
    if (pn.map) {
      for (const auto& c : pn.map->occupied_W) {
        grow(c);
        zlo = std::min(zlo, c.z());
        zhi = std::max(zhi, c.z());
      }
      for (const auto& v : pn.map->labelled) grow(v.center_W);
    }
    for (const auto& s : pn.trajectory) grow(s.p_W);
    for (const auto& ob : pn.objects) {
      grow(ob.gt_box_W.min);
      grow(ob.gt_box_W.max);
    }
    for (const auto* b : {&pn.world_extent_W, &pn.bounds_W}) {
      if (*b) {
        grow((*b)->min);
        grow((*b)->max);
      }
    }
  }
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();
  lo -= Eigen::Vector2d::Constant(0.5);
  hi += Eigen::Vector2d::Constant(0.5);
  if (!(zhi > zlo)) zhi = zlo + 1;
  // Layout: panels side by side; the figure is as tall as they need (no empty band).
  const size_t n = std::max<size_t>(1, panels.size());
  const double top = 48, gap = 60, below = 56, legend_h = 48;  // Legend: two rows.
  const double avail_w =
      (options.width_pt - 20 - gap * static_cast<double>(n)) / static_cast<double>(n);
  const double max_h = options.height_pt - top - below - legend_h;
  const double scale = std::min(avail_w / (hi.x() - lo.x()), max_h / (hi.y() - lo.y()));
  FigureOptions o = options;
  o.height_pt = std::ceil(top + scale * (hi.y() - lo.y()) + below + legend_h);
  return render(base, o, [&](cairo_t* cr) {
    title(cr, "Fastest run of each planner, seen from above", o.width_pt);
    const Rgb kLabel{0.85, 0.1, 0.1}, kFrontier{0.1, 0.3, 0.95}, kTraj{0.0, 0.55, 0.25};
    for (size_t i = 0; i < panels.size(); ++i) {
      const auto& pn = panels[i];
      const double w = scale * (hi.x() - lo.x()), h = scale * (hi.y() - lo.y());
      Axes ax{gap + static_cast<double>(i) * (avail_w + gap) + (avail_w - w) / 2,
              top,
              w,
              h,
              lo.x(),
              hi.x(),
              lo.y(),
              hi.y()};
      cairo_save(cr);
      cairo_rectangle(cr, ax.left, ax.top, ax.width, ax.height);
      cairo_clip(cr);
      if (pn.map) {
        const double r = pn.map->voxel_size_m;
        // Occupied columns in gray by height (low light, high dark): one path per level.
        std::vector<std::vector<GrayRect>> by_level(kGrayLevels);
        for (const GrayRect& g : topViewColumns(*pn.map, zlo, zhi)) by_level[g.level].push_back(g);
        for (int l = 0; l < kGrayLevels; ++l) {
          if (by_level[l].empty()) continue;
          const double g = 0.85 - 0.65 * (l + 0.5) / kGrayLevels;
          cairo_set_source_rgb(cr, g, g, g);
          for (const GrayRect& q : by_level[l]) {
            const double x0 = ax.px(static_cast<double>(q.x0) * r),
                         y1 = ax.py(static_cast<double>(q.y1) * r);
            cairo_rectangle(cr, x0, y1, static_cast<double>(q.x1 - q.x0) * r * scale + 0.3,
                            static_cast<double>(q.y1 - q.y0) * r * scale + 0.3);
          }
          cairo_fill(cr);
        }
        for (const bool frontier : {false, true}) {
          setColor(cr, frontier ? kFrontier : kLabel);
          for (const auto& v : pn.map->labelled) {
            if (v.frontier != frontier) continue;
            cairo_rectangle(cr, ax.px(v.center_W.x() - r / 2), ax.py(v.center_W.y() + r / 2),
                            r * scale + 0.3, r * scale + 0.3);
          }
          cairo_fill(cr);
        }
      }
      // The world's outline (its mesh's extent) and the exploration bounds.
      if (pn.world_extent_W) {
        const AlignedBox& b = *pn.world_extent_W;
        cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
        cairo_set_line_width(cr, 1.0);
        cairo_rectangle(cr, ax.px(b.min.x()), ax.py(b.max.y()), b.size().x() * scale,
                        b.size().y() * scale);
        cairo_stroke(cr);
      }
      if (pn.bounds_W) {
        const AlignedBox& b = *pn.bounds_W;
        cairo_set_source_rgb(cr, 0.55, 0.25, 0.65);
        cairo_set_line_width(cr, 1.0);
        const double d[] = {6, 3};
        cairo_set_dash(cr, d, 2, 0);
        cairo_rectangle(cr, ax.px(b.min.x()), ax.py(b.max.y()), b.size().x() * scale,
                        b.size().y() * scale);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
      }
      // Ground-truth boxes.
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 1.2);
      const double d[] = {3, 2};
      cairo_set_dash(cr, d, 2, 0);
      for (const auto& ob : pn.objects) {
        cairo_rectangle(cr, ax.px(ob.gt_box_W.min.x()), ax.py(ob.gt_box_W.max.y()),
                        ob.gt_box_W.size().x() * scale, ob.gt_box_W.size().y() * scale);
        cairo_stroke(cr);
      }
      cairo_set_dash(cr, nullptr, 0, 0);
      // Trajectory and start.
      if (!pn.trajectory.empty()) {
        setColor(cr, kTraj);
        cairo_set_line_width(cr, 1.6);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        // In page coordinates, simplified to within 0.2 pt: invisible, and the SVG stays small.
        std::vector<Eigen::Vector2d> page;
        page.reserve(pn.trajectory.size());
        for (const auto& s : pn.trajectory) page.emplace_back(ax.px(s.p_W.x()), ax.py(s.p_W.y()));
        page = simplifyPolyline(page, 0.2);
        cairo_move_to(cr, page[0].x(), page[0].y());
        for (const auto& q : page) cairo_line_to(cr, q.x(), q.y());
        cairo_stroke(cr);
        cairo_arc(cr, ax.px(pn.trajectory[0].p_W.x()), ax.py(pn.trajectory[0].p_W.y()), 5, 0,
                  2 * M_PI);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_fill_preserve(cr);
        setColor(cr, kTraj);
        cairo_set_line_width(cr, 2);
        cairo_stroke(cr);
      }
      cairo_restore(cr);
      drawFrame(cr, ax);
      const double step = niceStep(std::max(hi.x() - lo.x(), hi.y() - lo.y()), 5);
      drawXTicks(cr, ax, step);
      drawYTicks(cr, ax, step, false);
      cairo_set_source_rgb(cr, 0, 0, 0);
      font(cr, 12);
      text(cr, "x [m]", ax.left + ax.width / 2, ax.top + ax.height + 22, 0.5, 0.0);
      text(cr, "y [m]", ax.left - 40, ax.top + ax.height / 2, 0.5, 0.5, -M_PI / 2);
      font(cr, 12, true);
      text(cr, pn.planner + " (seed " + std::to_string(pn.seed) + ")", ax.left + ax.width / 2,
           ax.top - 4, 0.5, 1.0);
      font(cr, 10);
      text(cr, pn.caption + (pn.map ? "" : "; no checkpoint map"), ax.left + ax.width / 2,
           ax.top + ax.height + 36, 0.5, 0.0);
    }
    // Legend along the bottom, two rows: what the map shows, then the lines.
    const std::vector<std::vector<LegendEntry>> rows = {
        {squareSwatch({0.55, 0.55, 0.55}, "occupied (darker = higher)"),
         squareSwatch(kLabel, "labelled voxel"),
         squareSwatch(kFrontier, "labelled frontier voxel")},
        {lineSwatch(kTraj, 1.6, "trajectory (o = start)"),
         lineSwatch({0, 0, 0}, 1.2, "ground-truth box", true),
         lineSwatch({0.35, 0.35, 0.35}, 1.0, "world extent"),
         lineSwatch({0.55, 0.25, 0.65}, 1.0, "bounds", true)}};
    for (size_t r = 0; r < rows.size(); ++r) {
      double x = 20;
      const double y = o.height_pt - 32 + 18 * static_cast<double>(r);
      for (const auto& e : rows[r]) {
        e.swatch(cr, x, y);
        cairo_set_source_rgb(cr, 0, 0, 0);
        font(cr, 11);
        text(cr, e.label, x + 24, y, 0.0, 0.5);
        x += 24 + textWidth(cr, e.label) + 16;
      }
    }
  });
}

}  // namespace ooe::analysis
