// Sweep files: scenarios x planners x seeds (grid expansion; format in sweep.h).
#include "ooe/scenarios/sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "ooe/common/status.h"
#include "ooe/common/trial_key.h"
#include "ooe/scenarios/migrate.h"
#include "ooe/scenarios/scenario_io.h"
#include "ooe/scenarios/yaml_io.h"

namespace ooe::scenarios {

namespace fs = std::filesystem;
using yamlio::ErrorSink;

std::string TrialSpec::key() const { return trialKey(scenario_name, variant, planner, seed); }

std::string TrialSpec::scenarioKey() const {
  return variant.empty() ? scenario_name : scenario_name + "/" + variant;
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

// {a: {b: {c: value}}} from the key parts [a, b, c]. `value` is used as is (its marks stay, so
// errors in it name its line).
// Recursive, not a loop over `node = parent`: assigning a YAML::Node that shares `value` would
// overwrite `value` itself (yaml-cpp's reference semantics).
YAML::Node nestKey(const std::vector<std::string>& names, const YAML::Node& value, size_t i = 0) {
  if (i == names.size()) return value;
  YAML::Node map(YAML::NodeType::Map);
  map[names[i]] = nestKey(names, value, i + 1);
  return map;
}

// True when the map `node` holds names[i].names[i+1]... (recursive: see nestKey).
bool hasKeyPath(const YAML::Node& node, const std::vector<std::string>& names, size_t i = 0) {
  if (i == names.size()) return true;
  if (!node.IsMap()) return false;
  const YAML::Node child = node[names[i]];
  return child.IsDefined() && hasKeyPath(child, names, i + 1);
}

std::vector<std::string> splitKey(const std::string& key) {
  std::stringstream parts(key);
  std::vector<std::string> names;
  for (std::string part; std::getline(parts, part, '.');) names.push_back(part);
  if (!key.empty() && key.back() == '.') names.push_back("");
  return names;
}

std::string flowYaml(const YAML::Node& node) {
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

// Checks overrides against the scenario schema; each error goes to `sink` at `line0` under `key`
// (the location inside a synthesized node would be meaningless).
void checkOverrides(const YAML::Node& overrides, int line0, const std::string& key,
                    ErrorSink* sink) {
  ErrorSink local{"", {}};
  Scenario probe;
  yamlio::readConfig(overrides, "", &probe, &local);
  for (std::string e : local.errors) {
    // Drop the local sink's ":LINE: " / ": " prefix.
    const size_t colon = e.find(": ");
    if (colon != std::string::npos) e = e.substr(colon + 2);
    sink->add(line0, key, e);
  }
}

constexpr size_t kMaxVariants = 10000;
constexpr const char* kNameFixed =
    "a variant cannot change the scenario's name (it names the results folder; the variant is "
    "a folder level of its own)";

// grid: {dotted.key: [values]} -> one variant per combination (first key slowest).
std::vector<Variant> readGrid(const YAML::Node& grid, int grid_line, ErrorSink* sink) {
  struct Dim {
    std::string key;
    std::vector<std::string> names;
    std::vector<YAML::Node> values;
    std::vector<std::string> texts;
  };
  std::vector<Dim> dims;
  if (!grid.IsMap() || grid.size() == 0) {
    sink->add(grid_line, "grid", "expected a mapping of scenario keys to lists of values");
    return {};
  }
  bool ok = true;
  for (auto it = grid.begin(); it != grid.end(); ++it) {
    Dim d;
    d.key = it->first.Scalar();
    const int line = it->first.Mark().line;
    if (const auto to = movedKey(d.key)) {
      warnOnce({sink->file + ":" + std::to_string(line + 1) + ": grid key " + d.key + " is now " +
                *to + " (ooe migrate FILE rewrites the file)"});
      d.key = *to;
    }
    const std::string what = "grid." + d.key;
    d.names = splitKey(d.key);
    if (d.names.size() == 1 && d.names[0] == "name") {
      sink->add(line, what, kNameFixed);
      ok = false;
      continue;
    }
    if (std::any_of(d.names.begin(), d.names.end(), [](const auto& n) { return n.empty(); })) {
      sink->add(line, what, "empty key part (write dotted scenario keys: planner.ceiling_m)");
      ok = false;
      continue;
    }
    const YAML::Node values = it->second;  // A copy: it-> is a temporary proxy.
    if (!values.IsSequence() || values.size() == 0) {
      sink->add(line, what, "expected a non-empty list of values, e.g. [0, 3000]");
      ok = false;
      continue;
    }
    std::set<std::string> seen;
    for (size_t i = 0; i < values.size(); ++i) {
      const YAML::Node v = values[i];
      const std::string vwhat = what + "[" + std::to_string(i) + "]";
      if (!v.IsScalar()) {
        sink->add(v.Mark().line, vwhat,
                  "grid values are scalars (give lists or maps as named `variants:`)");
        ok = false;
        continue;
      }
      if (!validName(v.Scalar())) {
        sink->add(v.Mark().line, vwhat,
                  "value '" + v.Scalar() +
                      "' cannot name a results folder (letters, digits, _ - . only); give it "
                      "as a named `variants:` entry");
        ok = false;
        continue;
      }
      if (!seen.insert(v.Scalar()).second) {
        sink->add(v.Mark().line, vwhat, "duplicate value '" + v.Scalar() + "'");
        ok = false;
        continue;
      }
      const size_t before = sink->errors.size();
      checkOverrides(nestKey(d.names, v), v.Mark().line, vwhat, sink);
      if (sink->errors.size() != before) {
        ok = false;
        continue;
      }
      d.values.push_back(v);
      d.texts.push_back(v.Scalar());
    }
    dims.push_back(std::move(d));
  }
  if (!ok) return {};
  // A key's label: its last part, or the whole key when two keys share the last part.
  std::map<std::string, int> last_count;
  for (const auto& d : dims) ++last_count[d.names.back()];
  size_t total = 1;
  for (const auto& d : dims) {
    total *= d.values.size();
    if (total > kMaxVariants) {
      sink->add(grid_line, "grid", "more than " + std::to_string(kMaxVariants) + " combinations");
      return {};
    }
  }
  std::vector<Variant> out;
  std::vector<size_t> index(dims.size(), 0);
  for (size_t n = 0; n < total; ++n) {
    Variant v;
    YAML::Node merged(YAML::NodeType::Map);
    for (size_t i = 0; i < dims.size(); ++i) {
      const Dim& d = dims[i];
      const std::string label = last_count[d.names.back()] > 1 ? d.key : d.names.back();
      v.name += (i ? "+" : "") + label + "=" + d.texts[index[i]];
      merged = mergeYaml(merged, nestKey(d.names, YAML::Clone(d.values[index[i]])));
    }
    v.overrides_yaml = flowYaml(merged);
    out.push_back(v);
    // Odometer: the last key fastest.
    for (size_t i = dims.size(); i-- > 0;) {
      if (++index[i] < dims[i].values.size()) break;
      index[i] = 0;
    }
  }
  return out;
}

// variants: {name: {scenario keys}} in file order.
std::vector<Variant> readVariants(const YAML::Node& variants, int line, ErrorSink* sink) {
  if (!variants.IsMap() || variants.size() == 0) {
    sink->add(line, "variants", "expected a mapping of variant names to scenario overrides");
    return {};
  }
  std::vector<Variant> out;
  std::set<std::string> names;
  for (auto it = variants.begin(); it != variants.end(); ++it) {
    Variant v;
    v.name = it->first.Scalar();
    const int kline = it->first.Mark().line;
    const std::string what = "variants." + v.name;
    if (!validName(v.name)) {
      sink->add(kline, what, "a variant name is letters, digits, _ - . (it names a folder)");
      continue;
    }
    if (!names.insert(v.name).second) {
      sink->add(kline, what, "duplicate variant");
      continue;
    }
    const YAML::Node o = it->second;  // A copy: it-> is a temporary proxy.
    if (o.IsNull()) {
      v.overrides_yaml = "{}";  // The sweep's settings as they are: a reference variant.
    } else if (!o.IsMap()) {
      sink->add(kline, what, "expected a mapping of scenario keys ({} for none)");
      continue;
    } else if (o["name"].IsDefined()) {
      sink->add(kline, what + ".name", kNameFixed);
      continue;
    } else {
      const YAML::Node now = o;  // Moved in place (a clone would lose the lines).
      warnOnce(migrateScenarioTree(now, sink));
      Scenario probe;
      yamlio::readConfig(now, what, &probe, sink);
      v.overrides_yaml = flowYaml(now);
    }
    out.push_back(v);
  }
  return out;
}

// `key:` (`plugins:` shared libraries, `python:` Python files), a list of files relative to the
// sweep file, as absolute paths.
std::vector<std::string> readFiles(const YAML::Node& root, const char* key, const char* what,
                                   const std::string& base, ErrorSink* sink) {
  std::vector<std::string> out;
  const YAML::Node& croot = root;
  if (!croot[key].IsDefined()) return out;
  const int line = yamlio::lineOfKey(root, key);
  std::vector<std::string> files;
  std::string err;
  if (!yamlio::parseScalar(croot[key], &files, &err)) {
    sink->add(line, key, err + " (a list of " + what + " files)");
    return out;
  }
  std::error_code ec;
  for (const auto& f : files) {
    fs::path p(f);
    if (p.is_relative()) p = fs::path(base) / p;
    const std::string abs = p.lexically_normal().string();
    if (!fs::is_regular_file(abs, ec))
      sink->add(line, key, std::string(what) + " file not found: " + abs);
    out.push_back(abs);
  }
  return out;
}

YAML::Node loadSweepYaml(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": sweep file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(path + ": expected a mapping of sweep keys");
  return root;
}

}  // namespace

namespace {

// One list of files of a sweep file alone (readFiles), as absolute paths.
std::vector<std::string> sweepFiles(const std::string& path, const char* key, const char* what) {
  const YAML::Node root = loadSweepYaml(path);
  ErrorSink sink{path, {}};
  std::error_code ec;
  const std::vector<std::string> files =
      readFiles(root, key, what, fs::absolute(path, ec).parent_path().string(), &sink);
  if (!sink.errors.empty()) throw InputError(sink.joined());
  return files;
}

}  // namespace

std::vector<std::string> sweepPlugins(const std::string& path) {
  return sweepFiles(path, "plugins", "plugin");
}

std::vector<std::string> sweepPython(const std::string& path) {
  return sweepFiles(path, "python", "Python");
}

SweepSpec loadSweep(const std::string& path) {
  std::error_code ec;
  const YAML::Node root = loadSweepYaml(path);
  ErrorSink sink{path, {}};
  auto lineOf = [&](const std::string& key) { return yamlio::lineOfKey(root, key); };
  SweepSpec sweep;
  sweep.source_path = path;
  const std::string base = fs::absolute(path, ec).parent_path().string();
  const std::set<std::string> known = {"scenarios", "planners",        "seeds",
                                       "grid",      "mission_minutes", "overrides",
                                       "variants",  "plugins",         "python"};
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (!known.count(it->first.Scalar())) {
      sink.add(it->first.Mark().line, it->first.Scalar(),
               "unknown key (known: scenarios, planners, seeds, mission_minutes, overrides, grid, "
               "variants, plugins, python)");
    }
  }
  sweep.plugins = readFiles(root, "plugins", "plugin", base, &sink);
  sweep.python = readFiles(root, "python", "Python", base, &sink);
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
      const YAML::Node now = overrides;  // Moved in place (a clone would lose the lines).
      warnOnce(migrateScenarioTree(now, &sink));
      Scenario probe;
      yamlio::readConfig(now, "overrides", &probe, &sink);
      YAML::Emitter e;
      e << now;
      sweep.overrides_yaml = e.c_str();
    }
  }
  // variants x grid points.
  std::vector<Variant> named, points;
  if (croot["variants"].IsDefined()) {
    named = readVariants(croot["variants"], lineOf("variants"), &sink);
  }
  if (croot["grid"].IsDefined()) points = readGrid(croot["grid"], lineOf("grid"), &sink);
  if (named.empty() || points.empty()) {
    sweep.variants = named.empty() ? points : named;
  } else if (named.size() * points.size() > kMaxVariants) {
    sink.add(lineOf("grid"), "grid",
             "variants x grid is more than " + std::to_string(kMaxVariants) + " combinations");
  } else {
    for (const auto& v : named) {
      for (const auto& g : points) {
        sweep.variants.push_back(
            {v.name + "+" + g.name,
             flowYaml(mergeYaml(YAML::Load(v.overrides_yaml), YAML::Load(g.overrides_yaml)))});
      }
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
      throw InputError(what +
                       ": expected key=value (e.g. planner.ours.object_gain_factor=0), got '" +
                       set + "'");
    std::string key = set.substr(0, eq);
    if (const auto to = movedKey(key)) {
      warnOnce({what + " " + key + " is now " + *to});
      key = *to;
    }
    YAML::Node value;
    try {
      value = YAML::Load(set.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw InputError(what + " " + key + ": invalid value: " + e.msg);
    }
    // a.b.c=v as {a: {b: {c: v}}}.
    const std::vector<std::string> names = splitKey(key);
    for (const auto& part : names) {
      if (part.empty()) throw InputError(what + ": empty key part in '" + key + "'");
    }
    // A key a variant sets (or a section holding one) would make the variants equal.
    for (const Variant& v : sweep->variants) {
      if (hasKeyPath(YAML::Load(v.overrides_yaml), names)) {
        throw InputError(what + " " + key + ": the sweep's variant '" + v.name +
                         "' sets it (grid or variants): change it there");
      }
    }
    merged = mergeYaml(merged, nestKey(names, value));
  }
  // The keys must be scenario keys: checked as the file's overrides are.
  ErrorSink sink{what, {}};
  Scenario probe;
  yamlio::readConfig(merged, "", &probe, &sink);
  if (!sink.errors.empty()) throw InputError(sink.joined());
  sweep->overrides_yaml = flowYaml(merged);
}

Scenario loadScenarioForSweep(const std::string& scenario_path, const SweepSpec& sweep,
                              const Variant* variant) {
  if (sweep.overrides_yaml.empty() && !sweep.mission_minutes && variant == nullptr)
    return loadScenario(scenario_path);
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
  {
    // The file's old keys move before the sweep's keys go over them.
    ErrorSink sink{scenario_path, {}};
    warnOnce(migrateScenarioTree(root, &sink));
    if (!sink.errors.empty()) throw InputError(sink.joined());
  }
  if (!sweep.overrides_yaml.empty()) root = mergeYaml(root, YAML::Load(sweep.overrides_yaml));
  if (variant != nullptr) root = mergeYaml(root, YAML::Load(variant->overrides_yaml));
  if (sweep.mission_minutes) root["mission_s"] = *sweep.mission_minutes * 60.0;
  const std::string base = fs::absolute(scenario_path, ec).parent_path().string();
  Scenario s = readScenarioNode(
      root,
      scenario_path + " (with overrides from " + sweep.source_path +
          (variant != nullptr ? ", variant " + variant->name : std::string()) + ")",
      base);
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
    std::vector<std::string> variants;
    for (const auto& v : sweep.variants) variants.push_back(v.name);
    if (variants.empty()) variants.push_back("");
    for (const auto& variant : variants) {
      for (const auto& planner : sweep.planners) {
        for (uint64_t seed : sweep.seeds) {
          TrialSpec t;
          t.scenario_path = path;
          t.scenario_name = s.name;
          t.variant = variant;
          t.planner = planner;
          t.seed = seed;
          out.push_back(t);
        }
      }
    }
  }
  return out;
}

}  // namespace ooe::scenarios
