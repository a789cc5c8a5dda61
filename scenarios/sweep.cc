// Sweep files: scenarios x planners x seeds (grid expansion; format in sweep.h).
#include "scenarios/sweep.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "common/status.h"
#include "scenarios/scenario_io.h"
#include "scenarios/yaml_io.h"

namespace ooe::scenarios {

namespace fs = std::filesystem;
using yamlio::ErrorSink;

std::string TrialSpec::key() const {
  return scenario_name + "/" + planner + "/" + std::to_string(seed);
}

YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& top) {
  if (!top.IsDefined() || top.IsNull()) return YAML::Clone(base);
  if (!base.IsMap() || !top.IsMap()) return YAML::Clone(top);
  YAML::Node out = YAML::Clone(base);
  for (auto it = top.begin(); it != top.end(); ++it) {
    const std::string key = it->first.Scalar();
    const YAML::Node& cout = out;
    const YAML::Node existing = cout[key];
    out[key] = existing.IsDefined() ? mergeYaml(existing, it->second) : YAML::Clone(it->second);
  }
  return out;
}

namespace {

bool validName(const std::string& s) {
  if (s.empty() || s == "." || s == "..") return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) {
      return false;
    }
  }
  return true;
}

}  // namespace

SweepSpec loadSweep(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": sweep file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(path + ": expected a mapping of sweep keys");
  ErrorSink sink{path, {}};
  auto lineOf = [&](const std::string& key) { return yamlio::lineOfKey(root, key); };
  SweepSpec sweep;
  sweep.source_path = path;
  const std::string base = fs::absolute(path, ec).parent_path().string();
  const std::set<std::string> known = {"scenarios", "planners", "seeds", "mission_minutes",
                                       "overrides"};
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (!known.count(it->first.Scalar())) {
      sink.add(it->first.Mark().line, it->first.Scalar(),
               "unknown key (known: scenarios, planners, seeds, mission_minutes, overrides)");
    }
  }
  const YAML::Node& croot = root;
  // scenarios
  std::vector<std::string> scenarios;
  std::string err;
  if (!croot["scenarios"].IsDefined()) {
    sink.add(-1, "scenarios", "required (a list of scenario files)");
  } else if (!yamlio::parseScalar(croot["scenarios"], &scenarios, &err)) {
    sink.add(lineOf("scenarios"), "scenarios", err);
  } else if (scenarios.empty()) {
    sink.add(lineOf("scenarios"), "scenarios", "must list at least one scenario file");
  }
  for (const auto& s : scenarios) {
    fs::path p(s);
    if (p.is_relative()) p = fs::path(base) / p;
    const std::string abs = p.lexically_normal().string();
    if (!fs::is_regular_file(abs, ec)) {
      sink.add(lineOf("scenarios"), "scenarios", "scenario file not found: " + abs);
    }
    sweep.scenario_paths.push_back(abs);
  }
  // planners
  if (!croot["planners"].IsDefined()) {
    sink.add(-1, "planners", "required (a list of planner names)");
  } else if (!yamlio::parseScalar(croot["planners"], &sweep.planners, &err)) {
    sink.add(lineOf("planners"), "planners", err);
  } else if (sweep.planners.empty()) {
    sink.add(lineOf("planners"), "planners", "must list at least one planner");
  }
  std::set<std::string> planner_set;
  for (const auto& p : sweep.planners) {
    if (!validName(p)) sink.add(lineOf("planners"), "planners", "bad planner name '" + p + "'");
    if (!planner_set.insert(p).second) {
      sink.add(lineOf("planners"), "planners", "duplicate planner '" + p + "'");
    }
  }
  // seeds: a list, or {from, count}
  const YAML::Node seeds = croot["seeds"];
  if (!seeds.IsDefined()) {
    sink.add(-1, "seeds", "required (a list, or {from: N, count: K})");
  } else if (seeds.IsSequence()) {
    for (size_t i = 0; i < seeds.size(); ++i) {
      uint64_t s = 0;
      if (!yamlio::parseScalar(seeds[i], &s, &err)) {
        sink.add(seeds[i].Mark().line, "seeds[" + std::to_string(i) + "]", err);
      } else {
        sweep.seeds.push_back(s);
      }
    }
    if (seeds.size() == 0) sink.add(lineOf("seeds"), "seeds", "must list at least one seed");
  } else if (seeds.IsMap()) {
    uint64_t from = 0, count = 0;
    bool ok = true;
    for (auto it = seeds.begin(); it != seeds.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (k != "from" && k != "count") {
        sink.add(it->first.Mark().line, "seeds." + k, "unknown key (known: from, count)");
        ok = false;
      }
    }
    for (const char* k : {"from", "count"}) {
      const YAML::Node& cs = seeds;
      const YAML::Node n = cs[k];
      if (!n.IsDefined()) {
        sink.add(seeds.Mark().line, std::string("seeds.") + k, "required");
        ok = false;
      } else if (!yamlio::parseScalar(n, std::string(k) == "from" ? &from : &count, &err)) {
        sink.add(n.Mark().line, std::string("seeds.") + k, err);
        ok = false;
      }
    }
    if (ok && (count < 1 || count > 1000000)) {
      sink.add(lineOf("seeds"), "seeds.count", "must be in [1, 1000000]");
      ok = false;
    }
    if (ok && from > UINT64_MAX - count) {
      sink.add(lineOf("seeds"), "seeds.from", "from + count overflows");
      ok = false;
    }
    for (uint64_t i = 0; ok && i < count; ++i) sweep.seeds.push_back(from + i);
  } else {
    sink.add(lineOf("seeds"), "seeds", "expected a list of seeds or {from: N, count: K}");
  }
  std::set<uint64_t> seed_set;
  for (uint64_t s : sweep.seeds) {
    if (!seed_set.insert(s).second) {
      sink.add(lineOf("seeds"), "seeds", "duplicate seed " + std::to_string(s));
      break;
    }
  }
  // mission_minutes
  if (croot["mission_minutes"].IsDefined()) {
    double m = 0;
    if (!yamlio::parseScalar(croot["mission_minutes"], &m, &err)) {
      sink.add(lineOf("mission_minutes"), "mission_minutes", err);
    } else if (!(m > 0 && m * 60.0 <= kMaxMissionS)) {
      sink.add(lineOf("mission_minutes"), "mission_minutes",
               "must be in (0, " + std::to_string(kMaxMissionS / 60.0) + "]");
    } else {
      sweep.mission_minutes = m;
    }
  }
  // overrides: scenario keys, checked against the scenario schema here (errors name this file).
  const YAML::Node overrides = croot["overrides"];
  if (overrides.IsDefined() && !overrides.IsNull()) {
    if (!overrides.IsMap()) {
      sink.add(lineOf("overrides"), "overrides", "expected a mapping of scenario keys");
    } else {
      Scenario probe;
      yamlio::readConfig(overrides, "overrides", &probe, &sink);
      YAML::Emitter e;
      e << overrides;
      sweep.overrides_yaml = e.c_str();
    }
  }
  if (!sink.errors.empty()) throw InputError(sink.joined());
  return sweep;
}

void addSetOverrides(const std::vector<std::string>& sets, const std::string& what,
                     SweepSpec* sweep) {
  if (sets.empty()) return;
  YAML::Node merged = sweep->overrides_yaml.empty() ? YAML::Node(YAML::NodeType::Map)
                                                    : YAML::Load(sweep->overrides_yaml);
  for (const std::string& set : sets) {
    const size_t eq = set.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == set.size())
      throw InputError(what + ": expected key=value (e.g. planner.object_gain_factor=0), got '" +
                       set + "'");
    const std::string key = set.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(set.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw InputError(what + " " + key + ": invalid value: " + e.msg);
    }
    // a.b.c=v as {a: {b: {c: v}}}.
    std::stringstream parts(key);
    std::vector<std::string> names;
    for (std::string part; std::getline(parts, part, '.');) {
      if (part.empty()) throw InputError(what + ": empty key part in '" + key + "'");
      names.push_back(part);
    }
    YAML::Node node = value;
    for (auto it = names.rbegin(); it != names.rend(); ++it) {
      YAML::Node parent(YAML::NodeType::Map);
      parent[*it] = node;
      node = parent;
    }
    merged = mergeYaml(merged, node);
  }
  // The keys must be scenario keys: checked as the file's overrides are.
  ErrorSink sink{what, {}};
  Scenario probe;
  yamlio::readConfig(merged, "", &probe, &sink);
  if (!sink.errors.empty()) throw InputError(sink.joined());
  YAML::Emitter e;
  e << YAML::Flow << merged;
  sweep->overrides_yaml = e.c_str();
}

Scenario loadScenarioForSweep(const std::string& scenario_path, const SweepSpec& sweep) {
  if (sweep.overrides_yaml.empty() && !sweep.mission_minutes) return loadScenario(scenario_path);
  std::error_code ec;
  if (!fs::is_regular_file(scenario_path, ec)) {
    throw InputError(scenario_path + ": scenario file not found");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(scenario_path);
  } catch (const YAML::Exception& e) {
    throw InputError(scenario_path + ":" + std::to_string(e.mark.line + 1) +
                     ": invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(scenario_path + ": expected a mapping of scenario keys");
  if (!sweep.overrides_yaml.empty()) root = mergeYaml(root, YAML::Load(sweep.overrides_yaml));
  if (sweep.mission_minutes) root["mission_s"] = *sweep.mission_minutes * 60.0;
  const std::string base = fs::absolute(scenario_path, ec).parent_path().string();
  Scenario s = readScenarioNode(
      root, scenario_path + " (with overrides from " + sweep.source_path + ")", base);
  s.source_path = scenario_path;
  return s;
}

std::vector<TrialSpec> expandTrials(const SweepSpec& sweep) {
  std::vector<TrialSpec> out;
  std::set<std::string> names;
  for (const auto& path : sweep.scenario_paths) {
    const Scenario s = loadScenarioForSweep(path, sweep);
    if (!names.insert(s.name).second) {
      throw InputError(sweep.source_path + ": scenarios: two scenarios are named '" + s.name +
                       "' (trial keys would collide)");
    }
    for (const auto& planner : sweep.planners) {
      for (uint64_t seed : sweep.seeds) {
        TrialSpec t;
        t.scenario_path = path;
        t.scenario_name = s.name;
        t.planner = planner;
        t.seed = seed;
        out.push_back(t);
      }
    }
  }
  return out;
}

}  // namespace ooe::scenarios
