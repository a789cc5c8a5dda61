#include "ooe/runner/cli/args.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "ooe/common/numbers.h"
#include "ooe/common/status.h"
#include "ooe/runner/io.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/scenarios/scenario_io.h"

namespace ooe::cli {

Args::Args(int argc, char** argv, const std::vector<std::string>& flags) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-h") a = "--help";
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      std::string key = a.substr(2);
      const size_t eq = key.find('=');
      if (eq != std::string::npos) {
        options_[key.substr(0, eq)] = key.substr(eq + 1);
        all_.emplace_back(key.substr(0, eq), key.substr(eq + 1));
      } else if (std::find(flags.begin(), flags.end(), key) != flags.end() || key == "help") {
        options_[key] = "true";
      } else {
        // Reported by allowOnly(), after unknown options: a misspelt flag at the end is "unknown".
        if (i + 1 >= argc) {
          missing_value_ = key;
          options_[key] = "";
          continue;
        }
        options_[key] = argv[++i];
        all_.emplace_back(key, options_[key]);
      }
    } else {
      positionals_.push_back(a);
    }
  }
}

bool Args::has(const std::string& key) const { return options_.count(key) > 0; }

std::optional<std::string> Args::get(const std::string& key) const {
  if (key == missing_value_) throw InputError("option --" + key + " needs a value");
  auto it = options_.find(key);
  if (it == options_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Args::getAll(const std::string& key) const {
  if (key == missing_value_) throw InputError("option --" + key + " needs a value");
  std::vector<std::string> out;
  for (const auto& [k, v] : all_)
    if (k == key) out.push_back(v);
  return out;
}

std::string Args::getOr(const std::string& key, const std::string& fallback) const {
  return get(key).value_or(fallback);
}

std::string Args::require(const std::string& key) const {
  auto v = get(key);
  if (!v) throw InputError("missing required option --" + key);
  return *v;
}

double Args::getDouble(const std::string& key, double fallback) const {
  auto v = get(key);
  if (!v) return fallback;
  double d = 0;
  std::string why;
  if (!parseNumber(*v, &d, &why)) throw InputError("option --" + key + ": " + why);
  return d;
}

int64_t Args::getInt(const std::string& key, int64_t fallback) const {
  auto v = get(key);
  if (!v) return fallback;
  int64_t n = 0;
  std::string why;
  if (!parseNumber(*v, &n, &why)) throw InputError("option --" + key + ": " + why);
  return n;
}

std::string Args::positional(size_t i, const std::string& what) const {
  if (i >= positionals_.size()) throw InputError("missing argument " + what);
  return positionals_[i];
}

void Args::allowOnly(const std::vector<std::string>& known, size_t max_positionals) const {
  for (const auto& [key, value] : options_) {
    if (key == "help") continue;
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw InputError("unknown option --" + key);
  }
  if (!missing_value_.empty()) throw InputError("option --" + missing_value_ + " needs a value");
  if (positionals_.size() > max_positionals) {
    throw InputError("unexpected argument '" + positionals_[max_positionals] + "'" +
                     (positionals_[max_positionals].find('=') != std::string::npos
                          ? " (options are --key value; a positional key=value is not an override)"
                          : ""));
  }
}

std::vector<double> parseNumberList(const std::string& text, size_t count,
                                    const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double d = 0;
    std::string why;
    if (!parseNumber(item, &d, &why)) throw InputError(what + ": " + why + " in '" + text + "'");
    out.push_back(d);
  }
  if (out.size() != count)
    throw InputError(what + ": expected " + std::to_string(count) +
                     " comma-separated numbers, got '" + text + "'");
  return out;
}

std::vector<double> parsePose(const std::string& text, const std::string& what) {
  std::vector<double> pose = parseNumberList(text, 4, what);
  for (int a = 0; a < 3; ++a) {
    if (!(std::fabs(pose[a]) <= scenarios::kMaxCoordinateM))
      throw InputError(what + ": x, y and z must be within +-10000 m, got '" + text + "'");
  }
  if (!(std::fabs(pose[3]) <= 360.0))
    throw InputError(what + ": yaw must be in [-360, 360] degrees, got '" + text + "'");
  return pose;
}

std::vector<Command>& commandRegistry() {
  static std::vector<Command> registry;
  return registry;
}

namespace {

// p relative to dir, as a scenario file's paths are read, when the two share a folder below the
// root (a repository, a results tree); otherwise absolute: a file written to /tmp about a world
// in a checkout keeps loading where it is.
std::string relativeTo(const std::string& p, const std::filesystem::path& dir) {
  if (p.empty()) return p;
  const std::filesystem::path abs = std::filesystem::absolute(p).lexically_normal();
  auto a = abs.begin(), d = dir.begin();
  int shared = 0;
  for (; a != abs.end() && d != dir.end() && *a == *d; ++a, ++d) ++shared;
  const std::filesystem::path rel = abs.lexically_relative(dir);
  // shared counts the root: a common folder below it needs two.
  return shared < 2 || rel.empty() ? abs.string() : rel.generic_string();
}

}  // namespace

void writeScenarioWithPeople(const scenarios::Scenario& scenario, const std::string& path,
                             const std::string& how) {
  // World and mesh paths relative to the written file's folder: the scenario and its world can
  // move together (another clone, a cluster node's checkout) and still load.
  const std::filesystem::path dir =
      std::filesystem::absolute(path).parent_path().lexically_normal();
  scenarios::Scenario s = scenario;
  scenarios::forEachPath(&s, [&](std::string* p) { *p = relativeTo(*p, dir); });
  const std::string yaml = scenarios::toYaml(s);
  scenarios::parseScenario(yaml, path, dir.string());
  runner::writeFileAtomic(path, yaml);
  std::printf("wrote %s: scenario '%s' with %zu people (%s)\n", path.c_str(), scenario.name.c_str(),
              scenario.objects.size(), how.c_str());
  for (const auto& o : scenario.objects) {
    std::printf("  %s: foot (%.3f, %.3f, %.3f), yaw %.1f deg\n", o.id.c_str(), o.position_m[0],
                o.position_m[1], o.position_m[2], o.yaw_deg);
  }
}

}  // namespace ooe::cli
