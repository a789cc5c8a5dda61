#include "ooe/analysis/regress.h"

#include <algorithm>
#include <cmath>

#include "ooe/common/numbers.h"
#include "ooe/common/status.h"

namespace ooe::analysis {

using nlohmann::json;

double checkpointPeriod(const Analysis& a) {
  double configured = 0;
  for (const auto& t : a.trials) configured = std::max(configured, t.checkpoint_period_s);
  if (configured > 0) return configured;
  double period = 0;
  for (const auto& t : a.trials) {
    double prev = 0;
    const bool early = t.sim_time_s + 1e-9 < t.mission_s;
    for (size_t i = 0; i < t.checkpoints.size(); ++i) {
      const double time_s = t.checkpoints[i].time_s;
      const double d = time_s - prev;
      prev = time_s;
      if (early && i + 1 == t.checkpoints.size()) break;  // The closing checkpoint.
      if (d > 1e-9 && (period == 0 || d < period)) period = d;
    }
  }
  return period > 0 ? period : 30.0;
}

json makeBaseline(const Analysis& a, const json& provenance) {
  json j = json::object();
  j["format"] = "ooe.baseline/1";
  j["checkpoint_period_s"] = checkpointPeriod(a);
  json scenarios = json::array();
  for (const auto& s : a.stats) {
    json js = {
        {"scenario", s.scenario}, {"num_objects", s.num_objects}, {"mission_s", s.mission_s}};
    json planners = json::array();
    for (const auto& p : s.planners) {
      json ks = json::array();
      for (size_t k = 0; k < p.box.size(); ++k) {
        json times = json::array(), cens = json::array();
        for (const auto& t : p.times[k]) {
          times.push_back(t.value_s);
          cens.push_back(t.censored);
        }
        ks.push_back({{"k", k + 1},
                      {"median_s", p.box[k].median},
                      {"times_s", times},
                      {"censored_flags", cens}});
      }
      json jp = {{"planner", p.planner}, {"seeds", p.seeds}, {"k", ks}};
      if (!p.variant.empty()) jp["variant"] = p.variant;  // Absent: the sweep has no variants.
      planners.push_back(jp);
    }
    js["planners"] = planners;
    scenarios.push_back(js);
  }
  j["scenarios"] = scenarios;
  j["provenance"] = analysisProvenance(a, provenance);
  return j;
}

bool RegressResult::anyWorse() const {
  return std::any_of(rows.begin(), rows.end(), [](const auto& r) { return r.worse; });
}

namespace {

const json& need(const json& j, const char* key, const std::string& where,
                 const std::string& name) {
  if (!j.is_object() || !j.contains(key)) {
    throw InputError(name + ": missing field '" + where + key + "'");
  }
  return j.at(key);
}

}  // namespace

RegressResult compareToBaseline(const Analysis& a, const json& b, const RegressOptions& o,
                                const std::string& name) {
  if (!b.is_object() || b.value("format", "") != "ooe.baseline/1") {
    throw InputError(name + ": not an ooe baseline (\"format\": \"ooe.baseline/1\")");
  }
  RegressResult r;
  const double period = b.value("checkpoint_period_s", checkpointPeriod(a));
  r.min_increase_s = o.min_increase_s >= 0 ? o.min_increase_s : period;
  const json& scen = need(b, "scenarios", "", name);
  if (!scen.is_array()) throw InputError(name + ": 'scenarios' must be an array");
  for (const json& bs : scen) {
    const std::string sname = need(bs, "scenario", "scenarios[].", name).get<std::string>();
    const ScenarioStats* s = nullptr;
    for (const auto& x : a.stats) {
      if (x.scenario == sname) s = &x;
    }
    if (s == nullptr) {
      r.notes.push_back("scenario " + sname + " is in the baseline but not in the sweep");
      continue;
    }
    for (const json& bp : need(bs, "planners", "scenarios[].", name)) {
      const std::string planner = need(bp, "planner", "planners[].", name).get<std::string>();
      const json* bv = bp.is_object() && bp.contains("variant") ? &bp["variant"] : nullptr;
      if (bv != nullptr && !bv->is_string()) {
        throw InputError(name + ": " + sname + "/" + planner + ": 'variant' must be a string");
      }
      const std::string variant = bv != nullptr ? bv->get<std::string>() : "";
      const std::string pname = variant.empty() ? planner : variant + "/" + planner;
      const PlannerStats* p = nullptr;
      for (const auto& x : s->planners) {
        if (x.planner == planner && x.variant == variant) p = &x;
      }
      if (p == nullptr) {
        r.notes.push_back(sname + "/" + pname + " is in the baseline but not in the sweep");
        continue;
      }
      for (const json& bk : need(bp, "k", "planners[].", name)) {
        int k = 0;
        std::string why;
        const json& kj = need(bk, "k", "k[].", name);
        if (!kj.is_number() || !checkedNumber(kj.get<double>(), &k, &why)) {
          throw InputError(name + ": " + sname + "/" + pname + ": k must be an integer" +
                           (why.empty() ? "" : " (" + why + ")"));
        }
        const json& times = need(bk, "times_s", "k[].", name);
        const json& cens = need(bk, "censored_flags", "k[].", name);
        if (!times.is_array() || !cens.is_array() || times.size() != cens.size() || times.empty()) {
          throw InputError(name + ": " + sname + "/" + pname + " k=" + std::to_string(k) +
                           ": times_s and censored_flags must be equal-length, non-empty arrays");
        }
        if (k < 1 || static_cast<size_t>(k) > p->times.size() || p->times[k - 1].empty()) {
          r.notes.push_back(sname + "/" + pname + " k=" + std::to_string(k) +
                            " has no runs in the sweep");
          continue;
        }
        std::vector<CensoredTime> base;
        for (size_t i = 0; i < times.size(); ++i) {
          double t = 0;
          if (!times[i].is_number() || !checkedNumber(times[i].get<double>(), &t, &why) ||
              !cens[i].is_boolean()) {
            throw InputError(name + ": " + sname + "/" + pname + " k=" + std::to_string(k) +
                             ": times_s must be finite numbers, censored_flags true or false");
          }
          base.push_back({t, cens[i].get<bool>()});
        }
        RegressRow row;
        row.scenario = sname;
        row.planner = planner;
        row.variant = variant;
        row.k = k;
        row.base_median_s = boxStats(base).median;
        row.new_median_s = p->box[k - 1].median;
        row.test = mannWhitneyU(p->times[k - 1], base);
        row.worse = row.new_median_s > row.base_median_s * (1.0 + o.tolerance) &&
                    row.new_median_s - row.base_median_s > r.min_increase_s && row.test.p < o.alpha;
        r.rows.push_back(row);
      }
    }
  }
  for (const auto& s : a.stats) {
    for (const auto& p : s.planners) {
      bool in_base = false;
      for (const auto& row : r.rows)
        in_base |=
            row.scenario == s.scenario && row.planner == p.planner && row.variant == p.variant;
      if (!in_base) {
        r.notes.push_back(s.scenario + "/" + (p.variant.empty() ? "" : p.variant + "/") +
                          p.planner + " is not in the baseline");
      }
    }
  }
  if (r.rows.empty()) throw InputError(name + ": nothing in the baseline matches the sweep");
  return r;
}

}  // namespace ooe::analysis
