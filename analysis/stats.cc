#include "ooe/analysis/stats.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include "ooe/common/status.h"

namespace ooe::analysis {

using nlohmann::json;

bool censoredLess(const CensoredTime& a, const CensoredTime& b) {
  if (a.censored != b.censored) return b.censored;  // Observed < censored.
  if (a.censored) return false;                     // Censored tie with each other.
  return a.value_s < b.value_s;
}

namespace {
// -1, 0, +1 in the censored-last order.
int compare(const CensoredTime& a, const CensoredTime& b) {
  if (censoredLess(a, b)) return -1;
  if (censoredLess(b, a)) return 1;
  return 0;
}
}  // namespace

CensoredTime timeToFindK(const std::vector<std::optional<double>>& found_times_s, int k,
                         double mission_s) {
  std::vector<double> t;
  for (const auto& f : found_times_s) {
    if (f && *f <= mission_s) t.push_back(*f);
  }
  if (k < 1 || static_cast<size_t>(k) > t.size()) return {mission_s, true};
  std::sort(t.begin(), t.end());
  return {t[static_cast<size_t>(k - 1)], false};
}

double quantileType7(std::vector<double> values, double p) {
  if (values.empty()) throw std::invalid_argument("quantileType7: empty sample");
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
  const size_t j = static_cast<size_t>(std::floor(h));
  if (j + 1 >= values.size()) return values.back();
  return values[j] + (h - static_cast<double>(j)) * (values[j + 1] - values[j]);
}

BoxStats boxStats(const std::vector<CensoredTime>& times) {
  BoxStats b;
  b.n = static_cast<int>(times.size());
  if (times.empty()) return b;
  std::vector<double> v;
  double sum = 0;
  for (const auto& t : times) {
    v.push_back(t.value_s);
    sum += t.value_s;
    if (t.censored) ++b.censored;
  }
  b.min = *std::min_element(v.begin(), v.end());
  b.max = *std::max_element(v.begin(), v.end());
  b.q1 = quantileType7(v, 0.25);
  b.median = quantileType7(v, 0.5);
  b.q3 = quantileType7(v, 0.75);
  b.mean = sum / static_cast<double>(v.size());
  return b;
}

Whiskers tukeyWhiskers(const std::vector<CensoredTime>& times, const BoxStats& box) {
  Whiskers w;
  if (times.empty()) return w;
  const double iqr = box.q3 - box.q1;
  const double lo_fence = box.q1 - 1.5 * iqr, hi_fence = box.q3 + 1.5 * iqr;
  // Start inside the box: a whisker never turns back into it.
  w.low = box.q1;
  w.high = box.q3;
  std::vector<CensoredTime> sorted = times;
  std::sort(sorted.begin(), sorted.end(), censoredLess);
  for (const auto& t : sorted) {
    if (t.value_s < lo_fence || t.value_s > hi_fence) {
      w.outliers.push_back(t);
    } else {
      w.low = std::min(w.low, t.value_s);
      w.high = std::max(w.high, t.value_s);
    }
  }
  return w;
}

WilcoxonSignedRank wilcoxonSignedRank(const std::vector<CensoredTime>& a,
                                      const std::vector<CensoredTime>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("wilcoxonSignedRank: unpaired samples");
  WilcoxonSignedRank r;
  r.pairs = static_cast<int>(a.size());
  std::vector<double> d;
  for (size_t i = 0; i < a.size(); ++i) {
    const double x = a[i].value_s - b[i].value_s;
    if (x != 0) d.push_back(x);
  }
  const int n = static_cast<int>(d.size());
  r.nonzero = n;
  if (n == 0) return r;
  std::vector<size_t> order(d.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t i, size_t j) { return std::abs(d[i]) < std::abs(d[j]); });
  std::vector<double> rank(d.size());
  double tie_term = 0;
  bool ties = false;
  for (size_t s = 0; s < order.size();) {
    size_t e = s;
    while (e + 1 < order.size() && std::abs(d[order[e + 1]]) == std::abs(d[order[s]])) ++e;
    const double avg = 0.5 * static_cast<double>(s + e) + 1.0;
    for (size_t q = s; q <= e; ++q) rank[order[q]] = avg;
    const double t = static_cast<double>(e - s + 1);
    if (t > 1) {
      ties = true;
      tie_term += t * t * t - t;
    }
    s = e + 1;
  }
  for (size_t i = 0; i < d.size(); ++i) (d[i] > 0 ? r.w_plus : r.w_minus) += rank[i];
  const double mean = n * (n + 1) / 4.0;
  if (!ties && n <= 30) {
    // Counts of sign patterns by W+ (ranks 1..n): a subset-sum table.
    const int max_sum = n * (n + 1) / 2;
    std::vector<double> count(static_cast<size_t>(max_sum) + 1, 0.0);
    count[0] = 1;
    for (int k = 1; k <= n; ++k)
      for (int s = max_sum; s >= k; --s) count[s] += count[s - k];
    const int w = static_cast<int>(std::lround(std::min(r.w_plus, r.w_minus)));
    double tail = 0;
    for (int s = 0; s <= w; ++s) tail += count[s];
    r.exact = true;
    r.p = std::min(1.0, 2.0 * tail / std::ldexp(1.0, n));
    return r;
  }
  const double var = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term / 48.0;
  if (!(var > 0)) return r;
  r.z = std::max(0.0, (std::abs(r.w_plus - mean) - 0.5) / std::sqrt(var));
  r.p = std::min(1.0, std::erfc(r.z / std::sqrt(2.0)));
  return r;
}

BoxStats boxStatsOf(const std::vector<double>& values) {
  std::vector<CensoredTime> t;
  t.reserve(values.size());
  for (double v : values) t.push_back({v, false});
  return boxStats(t);
}

namespace {

// Exact two-sided p of U (no ties): counts of U over all C(n, n_a) arrangements are the
// coefficients of the Gaussian binomial prod_{i=1..n_a} (1 - q^{n_b + i}) / (1 - q^i).
double exactP(int n_a, int n_b, double u) {
  const int max_u = n_a * n_b;
  std::vector<double> c(static_cast<size_t>(max_u) + 1, 0.0);
  c[0] = 1.0;
  for (int i = 1; i <= n_a; ++i) {
    const int m = n_b + i;
    for (int j = max_u; j >= m; --j) c[j] -= c[j - m];  // Multiply by (1 - q^m).
    for (int j = i; j <= max_u; ++j) c[j] += c[j - i];  // Divide by (1 - q^i).
  }
  double total = 0, le = 0, ge = 0;
  for (int j = 0; j <= max_u; ++j) {
    total += c[j];
    if (j <= u + 1e-9) le += c[j];
    if (j >= u - 1e-9) ge += c[j];
  }
  return std::min(1.0, 2.0 * std::min(le, ge) / total);
}

}  // namespace

MannWhitney mannWhitneyU(const std::vector<CensoredTime>& a, const std::vector<CensoredTime>& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("mannWhitneyU: empty sample");
  MannWhitney r;
  r.n_a = static_cast<int>(a.size());
  r.n_b = static_cast<int>(b.size());
  const double na = r.n_a, nb = r.n_b, n = na + nb;
  // U_a by pair counting (equals R_a - n_a (n_a + 1) / 2 with average ranks).
  long long greater = 0, less = 0;
  for (const auto& x : a) {
    for (const auto& y : b) {
      const int c = compare(x, y);
      if (c > 0) ++greater;
      if (c < 0) ++less;
    }
  }
  const double ties_ab = na * nb - static_cast<double>(greater + less);
  r.u_a = static_cast<double>(greater) + 0.5 * ties_ab;
  r.u_b = na * nb - r.u_a;
  r.cliffs_delta = static_cast<double>(greater - less) / (na * nb);

  // Tie groups in the pooled sample.
  std::vector<CensoredTime> pooled(a);
  pooled.insert(pooled.end(), b.begin(), b.end());
  std::sort(pooled.begin(), pooled.end(), censoredLess);
  double tie_term = 0;
  bool any_tie = false;
  for (size_t i = 0; i < pooled.size();) {
    size_t j = i + 1;
    while (j < pooled.size() && compare(pooled[i], pooled[j]) == 0) ++j;
    const double t = static_cast<double>(j - i);
    if (t > 1) any_tie = true;
    tie_term += t * t * t - t;
    i = j;
  }
  if (!any_tie && r.n_a <= 30 && r.n_b <= 30) {
    r.exact = true;
    r.p = exactP(r.n_a, r.n_b, r.u_a);
    return r;
  }
  const double var = na * nb / 12.0 * ((n + 1.0) - tie_term / (n * (n - 1.0)));
  if (!(var > 0)) {  // Every value tied: no evidence of a difference.
    r.z = 0;
    r.p = 1;
    return r;
  }
  r.z = std::max(0.0, std::abs(r.u_a - na * nb / 2.0) - 0.5) / std::sqrt(var);
  r.p = std::min(1.0, std::erfc(r.z / std::sqrt(2.0)));
  return r;
}

namespace {

CoverageTimeStats coverageTimeStats(const std::vector<const TrialOutcome*>& runs,
                                    CoverageTime CoverageSummary::*level, double mission_s) {
  CoverageTimeStats c;
  std::vector<CensoredTime> times;
  for (const auto* o : runs) {
    const auto& cov = o->trial->coverage;
    if (!cov || !((*cov).*level).known) continue;
    const auto& t = ((*cov).*level).time_s;
    times.push_back(t ? CensoredTime{*t, false} : CensoredTime{mission_s, true});
    if (t) ++c.reached;
  }
  c.n = static_cast<int>(times.size());
  c.box = boxStats(times);
  return c;
}

// The value at the run's last checkpoint that records it.
std::optional<long long> lastCheckpointCount(const TrialRecord& t,
                                             std::optional<long long> CheckpointRef::*field) {
  for (auto it = t.checkpoints.rbegin(); it != t.checkpoints.rend(); ++it) {
    if ((*it).*field) return (*it).*field;
  }
  return std::nullopt;
}

CoverageStats coverageStats(const PlannerStats& p, double mission_s) {
  CoverageStats c;
  std::vector<double> final, share, surface, frontier;
  for (const auto* o : p.runs) {
    const TrialRecord& t = *o->trial;
    if (t.status == "exhausted") ++c.exhausted;
    if (t.hasCoverage()) ++c.runs;
    if (t.coverage && t.coverage->final) final.push_back(*t.coverage->final);
    if (t.planner_stats.object_gain_share) share.push_back(*t.planner_stats.object_gain_share);
    if (const auto n = lastCheckpointCount(t, &CheckpointRef::labelled_surface)) {
      surface.push_back(static_cast<double>(*n));
    }
    if (const auto n = lastCheckpointCount(t, &CheckpointRef::labelled_frontier)) {
      frontier.push_back(static_cast<double>(*n));
    }
  }
  c.final = boxStatsOf(final);
  c.t50 = coverageTimeStats(p.runs, &CoverageSummary::time_to_50, mission_s);
  c.t90 = coverageTimeStats(p.runs, &CoverageSummary::time_to_90, mission_s);
  c.object_gain_share = boxStatsOf(share);
  c.labelled_surface_last = boxStatsOf(surface);
  c.labelled_frontier_last = boxStatsOf(frontier);
  return c;
}

ObjectSearchStats objectSearchStats(const PlannerStats& p, double radius_m) {
  ObjectSearchStats s;
  s.precision_radius_m = radius_m;
  std::vector<double> first, latency, precision;
  for (const auto* o : p.runs) {
    const TrialRecord& t = *o->trial;
    if (t.records_first_detections) {
      ++s.runs;
      for (size_t i = 0; i < t.objects.size(); ++i) {
        ++s.objects;
        const bool detected = i < o->first_detection_s.size() && o->first_detection_s[i];
        const bool found = i < o->found.times_s.size() && o->found.times_s[i];
        if (detected) {
          ++s.detected;
          first.push_back(*o->first_detection_s[i]);
          if (found) latency.push_back(*o->found.times_s[i] - *o->first_detection_s[i]);
        } else if (found) {
          ++s.found_undetected;
        }
      }
    }
    if (const auto v = o->objectPrecision()) {
      precision.push_back(*v);
      s.precision_steps += o->precision.steps;
      s.precision_toward += o->precision.toward_unfound;
    }
  }
  s.first_detection = boxStatsOf(first);
  s.latency = boxStatsOf(latency);
  s.object_precision = boxStatsOf(precision);
  return s;
}

}  // namespace

CoverageCurve coverageCurve(const PlannerStats& p) {
  CoverageCurve c;
  // Each run's (time, coverage) at its checkpoints that record coverage (already time-sorted).
  std::vector<std::vector<std::pair<double, double>>> series;
  std::vector<double> times;
  for (const auto* o : p.runs) {
    std::vector<std::pair<double, double>> s;
    for (const auto& cp : o->trial->checkpoints) {
      if (!cp.coverage) continue;
      s.emplace_back(cp.time_s, *cp.coverage);
      times.push_back(cp.time_s);
    }
    if (!s.empty()) series.push_back(std::move(s));
  }
  c.runs = static_cast<int>(series.size());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  std::vector<double> at(series.size());
  for (double t : times) {
    for (size_t r = 0; r < series.size(); ++r) {
      double v = 0;  // Before the run's first checkpoint.
      for (const auto& [ts, cov] : series[r]) {
        if (ts > t) break;
        v = cov;
      }
      at[r] = v;
    }
    c.time_s.push_back(t);
    c.q1.push_back(quantileType7(at, 0.25));
    c.median.push_back(quantileType7(at, 0.5));
    c.q3.push_back(quantileType7(at, 0.75));
  }
  return c;
}

std::vector<ScenarioStats> computeStats(const std::vector<TrialOutcome>& outcomes,
                                        const std::vector<std::string>& variant_order,
                                        double precision_radius_m) {
  // scenario -> (variant rank, variant, planner) -> outcomes (std::map: deterministic order).
  std::map<std::string, size_t> rank;
  for (size_t i = 0; i < variant_order.size(); ++i) rank.emplace(variant_order[i], i);
  const auto rankOf = [&](const std::string& v) {
    const auto it = rank.find(v);
    return it != rank.end() ? it->second : variant_order.size();
  };
  using Group = std::tuple<size_t, std::string, std::string>;
  std::map<std::string, std::map<Group, std::vector<const TrialOutcome*>>> groups;
  for (const auto& o : outcomes) {
    groups[o.trial->scenario][{rankOf(o.trial->variant), o.trial->variant, o.trial->planner}]
        .push_back(&o);
  }

  std::vector<ScenarioStats> out;
  for (const auto& [scenario, planners] : groups) {
    ScenarioStats s;
    s.scenario = scenario;
    const TrialRecord* ref = nullptr;
    for (const auto& [name, list] : planners) {
      for (const auto* o : list) {
        if (o->trial->failed()) continue;
        if (ref == nullptr) {
          ref = o->trial;
          continue;
        }
        if (o->trial->objects.size() != ref->objects.size()) {
          throw InputError(o->trial->path + ": has " + std::to_string(o->trial->objects.size()) +
                           " objects but " + ref->path + " of the same scenario has " +
                           std::to_string(ref->objects.size()));
        }
        if (std::abs(o->trial->mission_s - ref->mission_s) > 1e-9) {
          throw InputError(o->trial->path + ": mission_s differs from " + ref->path +
                           " of the same scenario");
        }
      }
    }
    s.num_objects = ref != nullptr ? static_cast<int>(ref->objects.size()) : 0;
    s.mission_s = ref != nullptr ? ref->mission_s : 0;
    const int K = s.num_objects;
    for (const auto& [name, list] : planners) {
      PlannerStats p;
      p.variant = std::get<1>(name);
      p.planner = std::get<2>(name);
      p.times.resize(static_cast<size_t>(K));
      for (const auto* o : list) {
        ++p.trials;
        const auto& st = o->trial->status;
        if (o->trial->failed()) {
          ++p.failed;
          p.failed_trials.push_back(o->trial->path);
          continue;
        }
        if (st == "collided") ++p.collided;
        if (st == "exhausted") ++p.exhausted;
        p.seeds.push_back(o->trial->seed);
        p.runs.push_back(o);
        bool all = K > 0;
        for (int k = 1; k <= K; ++k) {
          const auto t = timeToFindK(o->found.times_s, k, s.mission_s);
          p.times[static_cast<size_t>(k - 1)].push_back(t);
          if (k == K && t.censored) all = false;
        }
        if (all) ++p.found_all;
      }
      for (int k = 1; k <= K; ++k) p.box.push_back(boxStats(p.times[static_cast<size_t>(k - 1)]));
      p.coverage = coverageStats(p, s.mission_s);
      p.object_search = objectSearchStats(p, precision_radius_m);
      s.planners.push_back(std::move(p));
    }
    for (size_t i = 0; i < s.planners.size(); ++i) {
      for (size_t j = i + 1; j < s.planners.size(); ++j) {
        const PlannerStats& a = s.planners[i];
        const PlannerStats& b = s.planners[j];
        if (a.variant != b.variant && a.planner != b.planner) continue;
        for (int k = 1; k <= K; ++k) {
          const auto& ta = a.times[static_cast<size_t>(k - 1)];
          const auto& tb = b.times[static_cast<size_t>(k - 1)];
          if (ta.empty() || tb.empty()) continue;
          Comparison c{a.planner,   b.planner, a.variant, b.variant,
                       a.label(),   b.label(), k,         mannWhitneyU(ta, tb),
                       std::nullopt};
          if (a.planner == b.planner) {
            // Matched by seed: the seeds both variants ran.
            std::vector<CensoredTime> pa, pb;
            for (size_t x = 0; x < a.seeds.size(); ++x)
              for (size_t y = 0; y < b.seeds.size(); ++y)
                if (a.seeds[x] == b.seeds[y]) {
                  pa.push_back(ta[x]);
                  pb.push_back(tb[y]);
                }
            if (!pa.empty()) c.paired = wilcoxonSignedRank(pa, pb);
          }
          s.comparisons.push_back(c);
        }
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

namespace {

// Quantiles of plain values; null when there is none.
json valueBoxJson(const BoxStats& b) {
  json j = json::object();
  j["n"] = b.n;
  const auto v = [&](double x) { return b.n > 0 ? json(x) : json(nullptr); };
  j["min"] = v(b.min);
  j["q1"] = v(b.q1);
  j["median"] = v(b.median);
  j["q3"] = v(b.q3);
  j["max"] = v(b.max);
  return j;
}

json coverageTimeJson(const CoverageTimeStats& c) {
  json j = json::object();
  j["n"] = c.n;
  j["reached"] = c.reached;
  j["censored"] = c.box.censored;
  const auto v = [&](double x) { return c.n > 0 ? json(x) : json(nullptr); };
  j["q1_s"] = v(c.box.q1);
  j["median_s"] = v(c.box.median);
  j["q3_s"] = v(c.box.q3);
  j["median_censored"] = c.medianCensored();
  return j;
}

json coverageJson(const CoverageStats& c) {
  json j = json::object();
  j["runs"] = c.runs;
  j["final"] = valueBoxJson(c.final);
  j["time_to_50"] = coverageTimeJson(c.t50);
  j["time_to_90"] = coverageTimeJson(c.t90);
  j["object_gain_share"] = valueBoxJson(c.object_gain_share);
  j["labelled_surface_last"] = valueBoxJson(c.labelled_surface_last);
  j["labelled_frontier_last"] = valueBoxJson(c.labelled_frontier_last);
  j["exhausted"] = c.exhausted;
  return j;
}

json objectSearchJson(const ObjectSearchStats& s) {
  json j = json::object();
  j["runs"] = s.runs;
  j["objects"] = s.objects;
  j["detected"] = s.detected;
  j["first_detection_s"] = valueBoxJson(s.first_detection);
  j["found_undetected"] = s.found_undetected;
  j["latency_s"] = valueBoxJson(s.latency);
  json prec = valueBoxJson(s.object_precision);
  prec["radius_m"] = s.precision_radius_m;
  prec["steps"] = s.precision_steps;
  prec["toward_unfound"] = s.precision_toward;
  prec["pooled"] =
      s.precision_steps > 0
          ? json(static_cast<double>(s.precision_toward) / static_cast<double>(s.precision_steps))
          : json(nullptr);
  j["object_precision"] = prec;
  return j;
}

}  // namespace

json statsToJson(const std::vector<ScenarioStats>& stats, const json& provenance) {
  json j = json::object();
  j["format"] = "ooe.stats/1";
  j["definitions"] = {
      {"time_to_find_k", "k-th smallest found time; censored at mission_s when fewer than k found"},
      {"quantiles", "type 7 (linear interpolation, R default), censored values at mission_s"},
      {"mann_whitney",
       "two-sided; censored ranked last (tied); average ranks; exact when no ties "
       "and n <= 30 per sample, else normal approximation with tie and continuity "
       "correction"},
      {"cliffs_delta", "(#(a>b) - #(a<b)) / (n_a n_b); positive: planner_a takes longer"},
      {"paired",
       "variants of one planner, matched by seed: Wilcoxon signed-rank, two-sided, censored at "
       "mission_s, zero differences dropped, average ranks; exact without ties and n <= 30, else "
       "normal with tie and continuity correction"},
      {"coverage",
       "observed fraction of the explorable free volume; time_to_50 / time_to_90: first "
       "checkpoint with coverage >= 0.5 / 0.9, censored at mission_s when never reached; type 7 "
       "quantiles over the runs that record each value"},
      {"first_detection",
       "first camera frame whose detections reported the object (trial.json first_detections); "
       "type 7 quantiles over the detected objects of the runs that record it"},
      {"detection_latency",
       "found time (as time_to_find_k) minus first detection, over objects detected and found; "
       "negative when the map located an object before any box was matched to it"},
      {"object_precision",
       "per run: of the planning steps with gain_obj > 0 while an object was not yet found, the "
       "share whose goal lies within radius_m of an object not yet found (distance to its "
       "ground-truth box); no value without such steps; type 7 quantiles over runs, pooled = sum "
       "toward_unfound / sum steps"}};
  json scenarios = json::array();
  for (const auto& s : stats) {
    json js = json::object();
    js["scenario"] = s.scenario;
    js["num_objects"] = s.num_objects;
    js["mission_s"] = s.mission_s;
    json planners = json::array();
    for (const auto& p : s.planners) {
      json jp = json::object();
      jp["planner"] = p.planner;
      jp["variant"] = p.variant;
      jp["trials"] = p.trials;
      jp["failed"] = p.failed;
      jp["failed_trials"] = p.failed_trials;
      jp["collided"] = p.collided;
      jp["exhausted"] = p.exhausted;
      jp["found_all"] = p.found_all;
      jp["seeds"] = p.seeds;
      json ks = json::array();
      for (size_t k = 0; k < p.box.size(); ++k) {
        const auto& b = p.box[k];
        json jk = json::object();
        jk["k"] = k + 1;
        jk["n"] = b.n;
        jk["censored"] = b.censored;
        jk["min_s"] = b.min;
        jk["q1_s"] = b.q1;
        jk["median_s"] = b.median;
        jk["q3_s"] = b.q3;
        jk["max_s"] = b.max;
        jk["mean_s"] = b.mean;
        json times = json::array(), cens = json::array();
        for (const auto& t : p.times[k]) {
          times.push_back(t.value_s);
          cens.push_back(t.censored);
        }
        jk["times_s"] = times;
        jk["censored_flags"] = cens;
        ks.push_back(jk);
      }
      jp["k"] = ks;
      jp["coverage"] = coverageJson(p.coverage);
      jp["object_search"] = objectSearchJson(p.object_search);
      planners.push_back(jp);
    }
    js["planners"] = planners;
    json comps = json::array();
    for (const auto& c : s.comparisons) {
      json jc = json::object();
      jc["planner_a"] = c.planner_a;
      jc["planner_b"] = c.planner_b;
      jc["variant_a"] = c.variant_a;
      jc["variant_b"] = c.variant_b;
      jc["k"] = c.k;
      jc["n_a"] = c.test.n_a;
      jc["n_b"] = c.test.n_b;
      jc["u_a"] = c.test.u_a;
      jc["u_b"] = c.test.u_b;
      jc["z"] = c.test.z;
      jc["p"] = c.test.p;
      jc["method"] = c.test.exact ? "exact" : "normal";
      jc["cliffs_delta"] = c.test.cliffs_delta;
      if (c.paired) {
        jc["paired"] = {{"test", "wilcoxon_signed_rank"},
                        {"pairs", c.paired->pairs},
                        {"nonzero", c.paired->nonzero},
                        {"w_plus", c.paired->w_plus},
                        {"w_minus", c.paired->w_minus},
                        {"z", c.paired->z},
                        {"p", c.paired->p},
                        {"method", c.paired->exact ? "exact" : "normal"}};
      } else {
        jc["paired"] = nullptr;
      }
      comps.push_back(jc);
    }
    js["comparisons"] = comps;
    scenarios.push_back(js);
  }
  j["scenarios"] = scenarios;
  j["provenance"] = provenance;
  return j;
}

}  // namespace ooe::analysis
