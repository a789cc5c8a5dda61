#include "ooe/analysis/results.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "ooe/analysis/io.h"
#include "ooe/common/numbers.h"
#include "ooe/common/status.h"

namespace ooe::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void bad(const std::string& file, const std::string& field, const std::string& why) {
  throw InputError(file + ": field '" + field + "': " + why);
}

const json* member(const json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return nullptr;
  return &*it;
}

// A JSON number as a finite double (common/numbers.h): `field` names it in errors.
double numberAt(const json& v, const std::string& file, const std::string& field,
                const char* what = "must be a number") {
  if (!v.is_number()) bad(file, field, what);
  double d = 0;
  std::string why;
  if (!checkedNumber(v.get<double>(), &d, &why)) bad(file, field, why);
  return d;
}

std::string getString(const json& j, const char* key, const std::string& file, bool required,
                      const std::string& fallback = "") {
  const json* v = member(j, key);
  if (v == nullptr) {
    if (required) bad(file, key, "missing");
    return fallback;
  }
  if (!v->is_string()) bad(file, key, "must be a string");
  return v->get<std::string>();
}

double getNumber(const json& j, const char* key, const std::string& file, bool required,
                 double fallback = 0) {
  const json* v = member(j, key);
  if (v == nullptr) {
    if (required) bad(file, key, "missing");
    return fallback;
  }
  return numberAt(*v, file, key);
}

Eigen::Vector3d getVec3(const json& j, const char* key, const std::string& file,
                        const std::string& where) {
  const json* v = member(j, key);
  if (v == nullptr || !v->is_array() || v->size() != 3) bad(file, where + key, "must be [x, y, z]");
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    out[i] = numberAt((*v)[i], file, where + key, "must be [x, y, z] numbers");
  }
  return out;
}

// A box from two [x, y, z] keys, min <= max (finite).
AlignedBox boxOf(const json& j, const char* min_key, const char* max_key, const std::string& file,
                 const std::string& where) {
  AlignedBox b;
  b.min = getVec3(j, min_key, file, where);
  b.max = getVec3(j, max_key, file, where);
  if (!b.min.allFinite() || !b.max.allFinite() || (b.max.array() < b.min.array()).any()) {
    bad(file, where + max_key, std::string("must be finite and >= ") + min_key);
  }
  return b;
}

// found / found_checkpoints / first_detections. time_s and path_length_m (found[] only) are
// numbers or null; the newer keys (first_detections, path_length_m) must be >= 0.
std::vector<FoundEntry> getFound(const json& j, const char* key, const std::string& file) {
  std::vector<FoundEntry> out;
  const json* arr = member(j, key);
  if (arr == nullptr) return out;
  if (!arr->is_array()) bad(file, key, "must be an array");
  for (size_t i = 0; i < arr->size(); ++i) {
    const json& e = (*arr)[i];
    if (e.is_null()) continue;  // A failed trial's entries may be null.
    const std::string where = std::string(key) + "[" + std::to_string(i) + "].";
    if (!e.is_object()) bad(file, where, "must be an object");
    FoundEntry f;
    f.id = getString(e, "id", file, true);
    const json* t = member(e, "time_s");
    if (t != nullptr) {
      f.time_s = numberAt(*t, file, where + "time_s", "must be a number or null");
      if (std::string(key) == "first_detections" && *f.time_s < 0)
        bad(file, where + "time_s", "must be >= 0 or null");
    }
    if (const json* p = member(e, "path_length_m")) {
      f.path_length_m = numberAt(*p, file, where + "path_length_m", "must be a number or null");
      if (*f.path_length_m < 0) bad(file, where + "path_length_m", "must be >= 0 or null");
    }
    out.push_back(std::move(f));
  }
  return out;
}

// Optional finite number in [lo, hi] at j[key]; absent or null gives empty. `field` names it in
// errors ("coverage.final").
std::optional<double> optNumber(const json& j, const char* key, const std::string& file,
                                const std::string& field, double lo, double hi) {
  const json* v = member(j, key);
  if (v == nullptr) return std::nullopt;
  const double d = numberAt(*v, file, field);
  std::string why;
  if (!numberInRange(d, lo, hi, &why)) bad(file, field, why);
  return d;
}

// An int in [lo, hi] at j[key] (a whole number written as 20.0 too). The range is checked before
// the conversion: a double beyond int's range (1e300) converts with undefined behaviour, and 20.5
// would quietly become 20.
int getInt(const json& j, const char* key, const std::string& file, const std::string& field,
           bool required, int fallback, int lo, int hi) {
  const json* v = member(j, key);
  if (v == nullptr) {
    if (required) bad(file, field, "missing");
    return fallback;
  }
  const std::string want =
      "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  // JSON integers are compared exactly; a number written as a double is checked as one.
  if (v->is_number_unsigned()) {
    const unsigned long long u = v->get<unsigned long long>();
    if (hi < 0 || u > static_cast<unsigned long long>(hi) ||
        (lo > 0 && u < static_cast<unsigned long long>(lo)))
      bad(file, field, want + ", got " + std::to_string(u));
    return static_cast<int>(u);
  }
  if (v->is_number_integer()) {
    const long long n = v->get<long long>();
    if (n < lo || n > hi) bad(file, field, want + ", got " + std::to_string(n));
    return static_cast<int>(n);
  }
  int n = 0;
  std::string why;
  if (!checkedNumber(numberAt(*v, file, field, want.c_str()), &n, &why))
    bad(file, field, want + ": " + why);
  if (n < lo || n > hi) bad(file, field, want + ", got " + std::to_string(n));
  return n;
}

// A count: an integer >= 0.
long long countValue(const json& v, const std::string& file, const std::string& field) {
  if (!v.is_number_integer()) bad(file, field, "must be an integer");
  int64_t n = 0;
  std::string why;
  if (v.is_number_unsigned()
          ? !checkedNumber(static_cast<double>(v.get<unsigned long long>()), &n, &why)
          : !checkedNumber(static_cast<double>(v.get<long long>()), &n, &why)) {
    bad(file, field, why);
  }
  if (n < 0) bad(file, field, "must be >= 0");
  return n;
}

std::optional<long long> optCount(const json& j, const char* key, const std::string& file,
                                  const std::string& field) {
  const json* v = member(j, key);
  if (v == nullptr) return std::nullopt;
  return countValue(*v, file, field);
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// "time_to_50_s": a time >= 0, or null for never reached; absent: not known.
CoverageTime getCoverageTime(const json& j, const char* key, const std::string& file) {
  CoverageTime c;
  if (!j.contains(key)) return c;
  c.known = true;
  c.time_s = optNumber(j, key, file, std::string("coverage.") + key, 0, kInf);
  return c;
}

CoverageSummary getCoverage(const json& j, const std::string& file) {
  if (!j.is_object()) bad(file, "coverage", "must be an object");
  CoverageSummary c;
  c.explorable_voxels = optCount(j, "explorable_voxels", file, "coverage.explorable_voxels");
  c.voxel_size_m = optNumber(j, "voxel_size_m", file, "coverage.voxel_size_m", 0, kInf);
  if (c.voxel_size_m && !(*c.voxel_size_m > 0)) bad(file, "coverage.voxel_size_m", "must be > 0");
  c.ceiling_m = optNumber(j, "ceiling_m", file, "coverage.ceiling_m", -kInf, kInf);
  c.final = optNumber(j, "final", file, "coverage.final", 0, 1);
  c.time_to_50 = getCoverageTime(j, "time_to_50_s", file);
  c.time_to_90 = getCoverageTime(j, "time_to_90_s", file);
  return c;
}

TrialPlannerStats getPlannerStats(const json& j, const std::string& file) {
  if (!j.is_object()) bad(file, "planner_stats", "must be an object");
  TrialPlannerStats p;
  p.steps = optCount(j, "steps", file, "planner_stats.steps");
  p.steps_with_object_gain =
      optCount(j, "steps_with_object_gain", file, "planner_stats.steps_with_object_gain");
  p.object_gain_share =
      optNumber(j, "object_gain_share", file, "planner_stats.object_gain_share", 0, 1);
  if (const json* a = member(j, "actions")) {
    if (!a->is_object()) bad(file, "planner_stats.actions", "must be an object");
    for (auto it = a->begin(); it != a->end(); ++it) {
      p.actions[it.key()] = countValue(*it, file, "planner_stats.actions." + it.key());
    }
  }
  return p;
}

}  // namespace

bool TrialRecord::hasCoverage() const {
  if (coverage) return true;
  return std::any_of(checkpoints.begin(), checkpoints.end(),
                     [](const CheckpointRef& c) { return c.coverage.has_value(); });
}

TrialRecord readTrial(const std::string& path) {
  const std::string text = readFile(path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // Syntax, or a number out of range (1e999).
    throw InputError(path + ": invalid JSON: " + e.what());
  }
  if (!j.is_object()) throw InputError(path + ": not a JSON object");
  const std::string format = getString(j, "format", path, true);
  if (format != "ooe.trial/1")
    bad(path, "format", "expected \"ooe.trial/1\", got \"" + format + "\"");

  TrialRecord t;
  t.path = path;
  t.dir = fs::path(path).parent_path().string();
  t.scenario = getString(j, "scenario", path, true);
  t.variant = getString(j, "variant", path, false);
  t.planner = getString(j, "planner", path, true);
  {
    const json* s = member(j, "seed");
    if (s == nullptr || !s->is_number_integer()) bad(path, "seed", "must be an integer");
    t.seed = s->get<long long>();
  }
  t.status = getString(j, "status", path, true);
  static const char* kStatuses[] = {"completed", "collided", "exhausted", "failed"};
  if (std::find(std::begin(kStatuses), std::end(kStatuses), t.status) == std::end(kStatuses)) {
    bad(path, "status", "unknown status \"" + t.status + "\"");
  }
  t.message = getString(j, "message", path, false);
  if (const json* p = member(j, "provenance")) t.provenance = *p;
  if (t.failed()) {
    // A failed trial fills what it could; read it leniently.
    t.mission_s = getNumber(j, "mission_s", path, false);
    t.sim_time_s = getNumber(j, "sim_time_s", path, false);
  } else {
    t.mission_s = getNumber(j, "mission_s", path, true);
    t.sim_time_s = getNumber(j, "sim_time_s", path, true);
    if (!(t.mission_s > 0)) bad(path, "mission_s", "must be > 0");
  }
  t.path_length_m = getNumber(j, "path_length_m", path, false);
  if (const json* c = member(j, "config"); c != nullptr && c->is_object()) {
    t.checkpoint_period_s = getNumber(*c, "checkpoint_period_s", path, false);
    if (!(t.checkpoint_period_s >= 0) || !std::isfinite(t.checkpoint_period_s))
      bad(path, "config.checkpoint_period_s", "must be a finite number >= 0");
    if (member(*c, "bounds_min_m") != nullptr && member(*c, "bounds_max_m") != nullptr) {
      t.bounds_W = boxOf(*c, "bounds_min_m", "bounds_max_m", path, "config.");
    }
  }
  if (const json* w = member(j, "world"); w != nullptr && !w->is_null()) {
    if (!w->is_object()) bad(path, "world", "must be an object");
    t.world_extent_W = boxOf(*w, "extent_min_m", "extent_max_m", path, "world.");
  }
  t.found_min_voxels = getInt(j, "found_min_voxels", path, "found_min_voxels", !t.failed(), 20, 1,
                              std::numeric_limits<int>::max());

  if (const json* objs = member(j, "objects")) {
    if (!objs->is_array()) bad(path, "objects", "must be an array");
    for (size_t i = 0; i < objs->size(); ++i) {
      const json& o = (*objs)[i];
      const std::string where = "objects[" + std::to_string(i) + "].";
      ObjectInfo info;
      info.id = getString(o, "id", path, true);
      info.cls = getString(o, "class", path, true);
      info.class_id = getInt(o, "class_id", path, where + "class_id", true, 0, 0,
                             std::numeric_limits<int>::max());
      info.gt_box_W.min = getVec3(o, "gt_box_min", path, where);
      info.gt_box_W.max = getVec3(o, "gt_box_max", path, where);
      if ((info.gt_box_W.max.array() < info.gt_box_W.min.array()).any()) {
        bad(path, where + "gt_box_max", "must be >= gt_box_min");
      }
      t.objects.push_back(std::move(info));
    }
  } else if (!t.failed()) {
    bad(path, "objects", "missing");
  }
  t.found = getFound(j, "found", path);
  t.found_checkpoints = getFound(j, "found_checkpoints", path);
  t.records_first_detections = member(j, "first_detections") != nullptr;
  t.first_detections = getFound(j, "first_detections", path);
  if (const json* cps = member(j, "checkpoints")) {
    if (!cps->is_array()) bad(path, "checkpoints", "must be an array");
    for (size_t i = 0; i < cps->size(); ++i) {
      const json& c = (*cps)[i];
      const std::string where = "checkpoints[" + std::to_string(i) + "].";
      if (!c.is_object()) bad(path, "checkpoints[" + std::to_string(i) + "]", "must be an object");
      CheckpointRef r;
      r.time_s = getNumber(c, "time_s", path, true);
      r.file = getString(c, "file", path, true);
      r.coverage = optNumber(c, "coverage", path, where + "coverage", 0, 1);
      r.labelled_surface = optCount(c, "labelled_surface", path, where + "labelled_surface");
      r.labelled_frontier = optCount(c, "labelled_frontier", path, where + "labelled_frontier");
      r.path_length_m = optNumber(c, "path_length_m", path, where + "path_length_m", 0, kInf);
      t.checkpoints.push_back(std::move(r));
    }
    std::stable_sort(t.checkpoints.begin(), t.checkpoints.end(),
                     [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  }
  if (const json* c = member(j, "coverage")) t.coverage = getCoverage(*c, path);
  if (const json* p = member(j, "planner_stats")) t.planner_stats = getPlannerStats(*p, path);
  return t;
}

std::vector<std::string> findTrialFiles(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": not a directory");
  std::vector<std::string> out;
  for (auto it =
           fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied);
       it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_regular_file() && it->path().filename() == "trial.json") {
      out.push_back(it->path().string());
    }
    // Never descend into our own outputs or checkpoints.
    if (it->is_directory()) {
      const auto name = it->path().filename();
      if (name == "checkpoints" || name == "report") it.disable_recursion_pending();
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<TrialRecord> readResults(const std::string& dir) {
  const auto files = findTrialFiles(dir);
  if (files.empty()) throw InputError(dir + ": no trial.json found (is it a results folder?)");
  std::vector<TrialRecord> out;
  out.reserve(files.size());
  for (const auto& f : files) out.push_back(readTrial(f));
  return out;
}

json readManifest(const std::string& dir) {
  const fs::path p = fs::path(dir) / "manifest.json";
  std::error_code ec;
  if (!fs::exists(p, ec)) return nullptr;
  try {
    return json::parse(readFile(p.string()));
  } catch (const json::parse_error& e) {
    throw InputError(p.string() + ": invalid JSON: " + e.what());
  }
}

std::vector<TrajectorySample> readTrajectory(const std::string& path) {
  std::istringstream in(readFile(path));
  std::vector<TrajectorySample> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line_no == 1 && line.find("time") != std::string::npos) continue;  // Header.
    double v[5];
    std::istringstream ls(line);
    std::string cell;
    int n = 0;
    while (n < 5 && std::getline(ls, cell, ',')) {
      std::string why;
      if (!parseNumber(cell, &v[n], &why))
        throw InputError(path + ":" + std::to_string(line_no) + ": " + why);
      ++n;
    }
    if (n < 4) {
      throw InputError(path + ":" + std::to_string(line_no) + ": expected time_s,x,y,z,yaw_rad");
    }
    TrajectorySample s;
    s.time_s = v[0];
    s.p_W = {v[1], v[2], v[3]};
    s.yaw_rad = n == 5 ? v[4] : 0.0;
    out.push_back(s);
  }
  return out;
}

}  // namespace ooe::analysis
