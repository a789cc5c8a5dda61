// _ooe: the library from Python (pybind11). The package python/ooe/ wraps it: results come back
// as JSON text here and as dicts there; maps answer many points at once, numpy in, numpy out.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "ooe/analysis/analyze.h"
#include "ooe/common/status.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/planners/planner.h"
#include "ooe/runner/io.h"
#include "ooe/runner/plugin.h"
#include "ooe/runner/provenance.h"
#include "ooe/runner/sweep.h"
#include "ooe/runner/sweep_plan.h"
#include "ooe/runner/trial.h"
#include "ooe/scenarios/scenario.h"
#include "ooe_version.h"

namespace py = pybind11;

namespace {

// The Python exception types, made once by the module (never freed: they outlive the module's
// objects at interpreter exit).
PyObject* g_input_error = nullptr;
PyObject* g_output_error = nullptr;

// An InputError as ooe.InputError (a ValueError) with what its message names: "FILE:LINE: KEY:
// message" gives file, line and key (None where the message does not say).
void raiseInputError(const std::string& what) {
  py::object type = py::reinterpret_borrow<py::object>(g_input_error);
  py::object e = type(what);
  static const std::regex kWhere(R"(^(.+?):(\d+): ([A-Za-z_][A-Za-z0-9_.\[\]]*): )");
  std::smatch m;
  if (std::regex_search(what, m, kWhere)) {
    e.attr("file") = m[1].str();
    e.attr("line") = std::stoi(m[2].str());
    e.attr("key") = m[3].str();
  } else {
    e.attr("file") = py::none();
    e.attr("line") = py::none();
    e.attr("key") = py::none();
  }
  PyErr_SetObject(g_input_error, e.ptr());
}

// {"planner.ours.object_gain_factor": 0} as the command line's "key=value" overrides.
std::vector<std::string> overrides(const std::map<std::string, std::string>& set) {
  std::vector<std::string> out;
  for (const auto& [k, v] : set) out.push_back(k + "=" + v);
  return out;
}

// (N, 3) float64 points, or a ValueError.
py::array_t<double, py::array::c_style | py::array::forcecast> points(py::handle p) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(p);
  if (!a || a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error("points: expected an array of shape (N, 3)");
  return a;
}

// A map for queries: a checkpoint's (owned) or an episode's live map (kept alive by `owner`).
// Viewpoints (x, y, z, yaw) from a (4,) or (N, 4) array-like, N >= 1, each finite; otherwise
// py::value_error "<what>: ...".
std::vector<ooe::planners::Viewpoint> viewpoints(py::handle v, const std::string& what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  if (!a || !((a.ndim() == 1 && a.shape(0) == 4) || (a.ndim() == 2 && a.shape(1) == 4)) ||
      a.size() == 0)
    throw py::value_error(what + ": expected a viewpoint (x, y, z, yaw) or an array (N, 4)");
  std::vector<ooe::planners::Viewpoint> out;
  const double* d = a.data();
  for (py::ssize_t i = 0; i < a.size() / 4; ++i) {
    const Eigen::Vector3d p(d[4 * i], d[4 * i + 1], d[4 * i + 2]);
    if (!p.allFinite() || !std::isfinite(d[4 * i + 3]))
      throw py::value_error(what + ": viewpoint " + std::to_string(i) + " is not finite");
    out.push_back({p, d[4 * i + 3]});
  }
  return out;
}

class Map {
 public:
  explicit Map(const std::string& path) {
    auto loaded =
        std::make_shared<ooe::mapping::SemanticMap>(ooe::mapping::SemanticMap::load(path));
    loaded->updateEsdf();
    map_ = loaded.get();
    owner_ = std::move(loaded);
  }
  // `sync` brings the ESDF up to date before a distance query (a live map's is updated lazily).
  Map(const ooe::mapping::SemanticMap* map, std::shared_ptr<const void> owner,
      std::function<void()> sync)
      : owner_(std::move(owner)), map_(map), sync_(std::move(sync)) {}

  double voxelSize() const { return map_->voxelSize(); }

  py::array_t<double> distance(py::handle p) const {
    if (sync_) sync_();
    return atPoints<double>(p, [this](const Eigen::Vector3d& x) {
      double d = 0;
      return map_->distance(x, &d) ? d : std::nan("");
    });
  }

  // TSDF distance [m] and weight at each point's voxel; NaN and 0 where unobserved.
  py::tuple tsdf(py::handle p) const {
    // One lookup per point fills both arrays.
    const auto a = points(p);
    py::array_t<double> d(a.shape(0)), w(a.shape(0));
    auto r = a.unchecked<2>();
    auto od = d.mutable_unchecked<1>();
    auto ow = w.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
      double dist = 0, weight = 0;
      const bool seen =
          map_->tsdf(map_->indexOf(Eigen::Vector3d(r(i, 0), r(i, 1), r(i, 2))), &dist, &weight);
      od(i) = seen ? dist : std::nan("");
      ow(i) = seen ? weight : 0.0;
    }
    return py::make_tuple(d, w);
  }

  py::array_t<uint8_t> occupancy(py::handle p) const {
    return atPoints<uint8_t>(
        p, [this](const Eigen::Vector3d& x) { return static_cast<uint8_t>(map_->voxelClass(x)); });
  }

  py::array_t<int32_t> labels(py::handle p) const {
    return atPoints<int32_t>(
        p, [this](const Eigen::Vector3d& x) { return map_->label(map_->indexOf(x)); });
  }

  py::dict labelledVoxels() const {
    const std::vector<ooe::mapping::LabelledVoxel> v = map_->labelledVoxels();
    const auto n = static_cast<py::ssize_t>(v.size());
    py::array_t<double> center({n, py::ssize_t{3}}), direction({n, py::ssize_t{3}}),
        origin({n, py::ssize_t{3}});
    py::array_t<int32_t> class_id(n), detections(n);
    py::array_t<float> confidence(n);
    py::array_t<bool> frontier(n);
    py::array_t<double> first_s(n), last_s(n);
    auto c = center.mutable_unchecked<2>();
    auto d = direction.mutable_unchecked<2>();
    auto o = origin.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i) {
      const auto& x = v[static_cast<size_t>(i)];
      for (int k = 0; k < 3; ++k) {
        c(i, k) = x.center_W[k];
        d(i, k) = x.direction_W[k];
        o(i, k) = x.origin_W.value()[k];  // The map sets it (old files: c_m - direction).
      }
      class_id.mutable_at(i) = x.class_id;
      detections.mutable_at(i) = x.detections;
      confidence.mutable_at(i) = x.confidence;
      frontier.mutable_at(i) = x.frontier;
      first_s.mutable_at(i) = x.first_s;
      last_s.mutable_at(i) = x.last_s;
    }
    py::dict out;
    out["center"] = center;
    out["class_id"] = class_id;
    out["confidence"] = confidence;
    out["frontier"] = frontier;
    out["direction"] = direction;
    out["origin"] = origin;
    out["detections"] = detections;
    out["first_s"] = first_s;
    out["last_s"] = last_s;
    return out;
  }

  // Map-frontier voxels: unknown, with an observed free 6-neighbour (the map's own test decides).
  py::array_t<double> frontierVoxels() const {
    std::set<std::array<int, 3>> seen;
    std::vector<Eigen::Vector3d> centres;
    for (const ooe::mapping::VoxelIndex& v : map_->observedVoxels()) {
      if (map_->voxelClass(v) != ooe::mapping::VoxelClass::kFree) continue;
      for (int axis = 0; axis < 3; ++axis)
        for (int s : {-1, 1}) {
          ooe::mapping::VoxelIndex n = v;
          n[axis] += s;
          if (!seen.insert({n.x(), n.y(), n.z()}).second) continue;
          if (map_->isMapFrontier(n)) centres.push_back(map_->centerOf(n));
        }
    }
    return rows(centres);
  }

  py::array_t<double> occupiedVoxels() const { return rows(map_->occupiedVoxelCenters()); }

 private:
  // f at each of (N, 3) points, as an (N,) array.
  template <class T, class F>
  static py::array_t<T> atPoints(py::handle p, F f) {
    const auto a = points(p);
    py::array_t<T> out(a.shape(0));
    auto r = a.template unchecked<2>();
    auto o = out.template mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
      o(i) = f(Eigen::Vector3d(r(i, 0), r(i, 1), r(i, 2)));
    return out;
  }

  static py::array_t<double> rows(const std::vector<Eigen::Vector3d>& p) {
    py::array_t<double> out({static_cast<py::ssize_t>(p.size()), py::ssize_t{3}});
    auto o = out.mutable_unchecked<2>();
    for (size_t i = 0; i < p.size(); ++i)
      for (int k = 0; k < 3; ++k) o(static_cast<py::ssize_t>(i), k) = p[i][k];
    return out;
  }

  std::shared_ptr<const void> owner_;
  const ooe::mapping::SemanticMap* map_ = nullptr;
  std::function<void()> sync_;
};

// A Params section's values into a dict (its visit()).
struct ParamsToDict {
  py::dict* out;
  template <class T>
  void operator()(const char* name, T& value, const char*) {
    (*out)[name] = value;
  }
};

// The text of the Python exception being handled, traceback included.
std::string pythonTraceback(py::error_already_set& e) {
  try {
    py::object tb = py::module_::import("traceback");
    py::list lines = tb.attr("format_exception")(e.type(), e.value(), e.trace());
    std::string out;
    for (py::handle l : lines) out += py::str(l).cast<std::string>();
    return out;
  } catch (...) {
    return e.what();
  }
}

// A planner written in Python (ooe.register_planner): plan() calls the object's plan(step) with
// the GIL held; a Python exception fails the trial with its traceback.
class PythonPlanner : public ooe::planners::Planner {
 public:
  PythonPlanner(std::string name, py::object impl)
      : name_(std::move(name)), impl_(impl.release().ptr()) {}
  ~PythonPlanner() override {
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      Py_XDECREF(impl_);
    }
  }
  std::string name() const override { return name_; }

  ooe::planners::PlanResult plan(const ooe::planners::PlannerInput& in) override {
    ooe::planners::PlanResult r;
    if (in.map == nullptr) {
      r.status = ooe::planners::PlanStatus::kFailed;
      r.message = "python planner '" + name_ + "': needs the trial's map (PlannerInput::map)";
      return r;
    }
    py::gil_scoped_acquire gil;
    try {
      py::dict step;
      step["pose"] = py::array_t<double>(
          4, std::array<double, 4>{in.current.position.x(), in.current.position.y(),
                                   in.current.position.z(), in.current.yaw_rad}
                 .data());
      step["time_s"] = in.time_s;
      step["map"] = Map(in.map, nullptr,
                        [m = in.map] { const_cast<ooe::mapping::SemanticMap*>(m)->updateEsdf(); });
      py::object out = py::reinterpret_borrow<py::object>(impl_).attr("plan")(step);
      std::string action = "python";
      if (py::isinstance<py::dict>(out)) {
        py::dict d = out.cast<py::dict>();
        if (d.contains("action")) action = py::str(d["action"]).cast<std::string>();
        out = d.contains("waypoints") ? py::object(d["waypoints"]) : py::object(py::none());
      }
      r.stats.action = action;
      if (out.is_none()) {
        r.status = ooe::planners::PlanStatus::kExhausted;
        r.message = "python planner '" + name_ + "': nothing left to explore";
        return r;
      }
      std::vector<ooe::planners::Viewpoint> v;
      try {
        v = viewpoints(out, "python planner '" + name_ + "': plan()");
      } catch (const py::value_error& e) {
        throw std::runtime_error(std::string(e.what()) + " (or a dict with 'waypoints', or None)");
      }
      r.segment.waypoints.push_back(in.current);
      r.segment.waypoints.insert(r.segment.waypoints.end(), v.begin(), v.end());
      r.status = ooe::planners::PlanStatus::kOk;
      return r;
    } catch (py::error_already_set& e) {
      throw std::runtime_error("python planner '" + name_ + "' raised:\n" + pythonTraceback(e));
    }
  }

 private:
  std::string name_;
  PyObject* impl_;  // Owned (a reference), released with the GIL held.
};

// {"name": (default, comment[, min, max])} as a planner's parameter section.
ooe::Params pythonParams(const py::dict& params) {
  ooe::Params p;
  for (auto [k, v] : params) {
    const std::string name = py::str(k);
    py::tuple t = py::tuple(py::reinterpret_borrow<py::object>(v));
    if (t.size() < 2 || t.size() > 4)
      throw ooe::InputError("params." + name + ": expected (default, comment[, min, max])");
    const std::string comment = py::str(t[1]);
    py::handle def = t[0];
    try {
      if (py::isinstance<py::bool_>(def)) {
        p.addBool(name, def.cast<bool>(), comment);
      } else if (py::isinstance<py::int_>(def)) {
        p.addInt(name, def.cast<int>(), comment,
                 t.size() > 2 ? t[2].cast<int>() : std::numeric_limits<int>::min(),
                 t.size() > 3 ? t[3].cast<int>() : std::numeric_limits<int>::max());
      } else if (py::isinstance<py::float_>(def)) {
        p.addDouble(name, def.cast<double>(), comment,
                    t.size() > 2 ? t[2].cast<double>() : -std::numeric_limits<double>::max(),
                    t.size() > 3 ? t[3].cast<double>() : std::numeric_limits<double>::max());
      } else if (py::isinstance<py::str>(def)) {
        p.addString(name, def.cast<std::string>(), comment);
      } else {
        throw ooe::InputError("params." + name + ": the default must be a bool, int, float or str");
      }
    } catch (const std::invalid_argument& e) {
      throw ooe::InputError("params." + name + ": " + e.what());
    }
  }
  return p;
}

// What a Python planner's factory gets.
py::dict plannerContext(const ooe::planners::PlannerContext& c, const std::string& name) {
  py::dict d;
  d["name"] = name;
  d["seed"] = c.seed;
  d["bounds_min"] = std::vector<double>{c.bounds_W.min.x(), c.bounds_W.min.y(), c.bounds_W.min.z()};
  d["bounds_max"] = std::vector<double>{c.bounds_W.max.x(), c.bounds_W.max.y(), c.bounds_W.max.z()};
  std::vector<std::vector<double>> polygon;
  for (const auto& v : c.bounds_polygon_W) polygon.push_back({v.x(), v.y()});
  d["bounds_polygon"] = polygon;
  d["start"] = std::vector<double>{c.start_W.x(), c.start_W.y(), c.start_W.z()};
  d["ceiling_m"] = c.config.ceiling_m;
  d["floor_m"] = c.config.floor_m;
  d["camera_range_m"] = c.config.camera_range_m;
  d["collision_radius_m"] = c.config.collision_radius_m;
  d["v_max_m_s"] = c.config.v_max_m_s;
  py::dict params;
  if (c.config.params.count(name) != 0) {
    const ooe::Params& p = c.config.params.at(name);
    ParamsToDict v{&params};
    const_cast<ooe::Params&>(p).visit(v);
  }
  d["params"] = params;
  return d;
}

// The trial's own planner's step, to be given back to Env.step (the same flight as `ooe run`).
struct PlannedStep {
  ooe::planners::PlanResult plan;
};

// One episode of ooe.Env (python/ooe/env.py): a TrialEpisode that stops at each point where the
// vehicle wants a segment. Images are views of the episode's own frame buffers (kept alive by
// them, overwritten by the next frame); the map is the live map.
class EnvCore {
 public:
  EnvCore(const std::string& path, const std::string& planner, uint64_t seed,
          std::optional<double> minutes, const std::map<std::string, std::string>& set,
          std::string out, bool rgb)
      : planner_(planner), seed_(seed), out_(std::move(out)) {
    options_.render_rgb = rgb;
    const ooe::runner::LoadedSweep loaded =
        ooe::runner::singleTrialPlan(path, planner, seed, minutes, overrides(set));
    scenario_ = std::make_shared<ooe::scenarios::Scenario>(loaded.scenarios.begin()->second);
    // The map the planner asks for, as a trial of it builds (Trial's constructor).
    scenario_->mapper = ooe::planners::mapConfigFor(
        planner, ooe::planners::plannerConfigFor(planner, scenario_->plannerConfig()),
        scenario_->mapper);
  }

  void reset(std::optional<uint64_t> seed) {
    if (seed) seed_ = *seed;
    episode_.reset();
    {
      py::gil_scoped_release release;
      auto e =
          std::make_shared<ooe::runner::TrialEpisode>(*scenario_, planner_, seed_, options_, out_);
      episode_ = std::shared_ptr<Holder>(new Holder{scenario_, std::move(e)});
      episode_->e->advance();
    }
    found_ = countFound();
    coverage_ = episode_->e->coverage();
  }

  // Flies the viewpoints (N, 4: x, y, z, yaw) from the current pose; returns (reward parts).
  py::tuple stepWaypoints(py::handle action) {
    ooe::runner::TrialEpisode& e = live();
    const std::vector<ooe::planners::Viewpoint> v = viewpoints(action, "action");
    const ooe::Region region = scenario_->region();
    for (size_t i = 0; i < v.size(); ++i) {
      const Eigen::Vector3d& p = v[i].position;
      if (!region.contains(p))
        throw py::value_error("action: viewpoint " + std::to_string(i) + " (" +
                              std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                              std::to_string(p.z()) + ") is outside the scenario's bounds");
    }
    ooe::planners::PlanResult plan;
    plan.status = ooe::planners::PlanStatus::kOk;
    plan.stats.action = "env";
    plan.segment.waypoints.push_back(e.current());
    plan.segment.waypoints.insert(plan.segment.waypoints.end(), v.begin(), v.end());
    return take(plan);
  }

  py::tuple stepPlanned(const PlannedStep& step) {
    live();
    return take(step.plan);
  }

  PlannedStep plan() {
    ooe::runner::TrialEpisode& e = live();
    PlannedStep s;
    py::gil_scoped_release release;
    s.plan = e.plan();
    return s;
  }

  py::dict observation() {
    ooe::runner::TrialEpisode& e = started();
    const ooe::Frame& f = e.frame();
    const py::capsule keep(new std::shared_ptr<Holder>(episode_),
                           [](void* p) { delete static_cast<std::shared_ptr<Holder>*>(p); });
    const auto h = static_cast<py::ssize_t>(f.depth_m.height());
    const auto w = static_cast<py::ssize_t>(f.depth_m.width());
    py::dict o;
    o["depth"] = py::array_t<float>({h, w}, f.depth_m.data(), keep);
    o["rgb"] = py::array_t<uint8_t>({h, w, py::ssize_t{3}},
                                    reinterpret_cast<const uint8_t*>(f.rgb.data()), keep);
    o["instance_ids"] = py::array_t<uint16_t>({h, w}, f.instance_ids.data(), keep);
    const ooe::planners::Viewpoint v = e.current();
    o["pose"] = py::array_t<double>(
        4, std::array<double, 4>{v.position.x(), v.position.y(), v.position.z(), v.yaw_rad}.data());
    o["time_s"] = e.timeS();
    py::list dets;
    for (const ooe::Detection& d : e.lastDetections()) {
      py::dict x;
      x["x"] = d.x;
      x["y"] = d.y;
      x["w"] = d.w;
      x["h"] = d.h;
      x["class_id"] = d.class_id;
      x["class_name"] = d.class_name;
      x["confidence"] = d.confidence;
      dets.append(x);
    }
    o["detections"] = dets;
    std::shared_ptr<Holder> holder = episode_;
    o["map"] = Map(&e.map(), holder, [holder] { holder->e->updateEsdf(); });
    return o;
  }

  py::dict info() {
    ooe::runner::TrialEpisode& e = started();
    const ooe::runner::TrialResult& r = e.result();
    py::list found;
    for (size_t i = 0; i < e.world().objects.size(); ++i) {
      py::dict x;
      x["id"] = e.world().objects[i].id;
      x["class"] = e.world().objects[i].class_name;
      x["time_s"] = r.found_s[i] ? py::cast(*r.found_s[i]) : py::none();
      x["first_detection_s"] =
          r.first_detection_s[i] ? py::cast(*r.first_detection_s[i]) : py::none();
      found.append(x);
    }
    py::dict d;
    d["found"] = found;
    d["coverage"] = coverage_;
    d["collided"] = r.collided;
    d["time_s"] = e.timeS();
    d["path_length_m"] = r.path_length_m;
    d["status"] = ooe::runner::toString(r.status);
    d["message"] = r.message;
    return d;
  }

  bool ended() { return started().ended(); }
  // At the end: whether it ended before its time (collision, all found, exhausted, failed).
  bool terminated() {
    ooe::runner::TrialEpisode& e = started();
    const ooe::runner::TrialResult& r = e.result();
    if (!e.ended()) return false;
    return r.collided || r.status != ooe::runner::TrialStatus::kCompleted ||
           r.message == "all objects found";
  }
  // Writes the trial's files (with out) and returns trial.json as text.
  std::string finish() { return started().finish().json.dump(); }

  py::dict spaces() const {
    const ooe::Region region = scenario_->region();
    py::dict d;
    d["width_px"] = scenario_->camera.width_px;
    d["height_px"] = scenario_->camera.height_px;
    d["depth_range_m"] = scenario_->camera.range_m;
    d["low"] =
        std::vector<double>{region.box.min.x(), region.box.min.y(), region.box.min.z(), -M_PI};
    d["high"] =
        std::vector<double>{region.box.max.x(), region.box.max.y(), region.box.max.z(), M_PI};
    d["mission_s"] = scenario_->mission_s;
    d["objects"] = static_cast<int>(scenario_->objects.size());
    return d;
  }

  double explorableVolumeM3() {
    const double v = scenario_->mapper.voxel_size_m;
    return static_cast<double>(started().result().explorable_voxels) * v * v * v;
  }

 private:
  struct Holder {
    std::shared_ptr<ooe::scenarios::Scenario> scenario;  // The episode reads it.
    std::shared_ptr<ooe::runner::TrialEpisode> e;
  };

  ooe::runner::TrialEpisode& started() {
    if (!episode_) throw std::logic_error("Env: call reset() first");
    return *episode_->e;
  }
  ooe::runner::TrialEpisode& live() {
    ooe::runner::TrialEpisode& e = started();
    if (e.ended()) throw std::logic_error("Env: the episode has ended; call reset()");
    return e;
  }

  int countFound() {
    int n = 0;
    for (const auto& f : started().result().found_s) n += f.has_value();
    return n;
  }

  // Submits the step and runs to the next plan point: (newly found, new coverage share).
  py::tuple take(const ooe::planners::PlanResult& plan) {
    ooe::runner::TrialEpisode& e = started();
    {
      py::gil_scoped_release release;
      e.submit(plan);
      e.advance();
    }
    const int found = countFound();
    const double coverage = e.coverage();
    const py::tuple out = py::make_tuple(found - found_, coverage - coverage_);
    found_ = found;
    coverage_ = coverage;
    return out;
  }

  std::string planner_;
  uint64_t seed_;
  std::string out_;
  ooe::runner::TrialOptions options_;
  std::shared_ptr<ooe::scenarios::Scenario> scenario_;
  std::shared_ptr<Holder> episode_;
  int found_ = 0;
  double coverage_ = 0;
};

}  // namespace

PYBIND11_MODULE(_ooe, m) {
  m.doc() = "ooe: benchmarks object-oriented exploration for aerial robots (C++ core)";
  m.attr("__version__") = OOE_VERSION;
  m.attr("git_hash") = OOE_GIT_HASH;

  g_input_error = PyErr_NewExceptionWithDoc(
      "ooe.InputError",
      "Bad input (a scenario, sweep or map file, a key, an argument): .file, .line and .key say "
      "where, when the message names them.",
      PyExc_ValueError, nullptr);
  g_output_error = PyErr_NewExceptionWithDoc(
      "ooe.OutputError", "Output that cannot be written (the message names the path).",
      PyExc_OSError, nullptr);
  m.attr("InputError") = py::handle(g_input_error);
  m.attr("OutputError") = py::handle(g_output_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ooe::InputError& e) {
      raiseInputError(e.what());
    } catch (const ooe::OutputError& e) {
      PyErr_SetString(g_output_error, e.what());
    }
  });

  m.def("planner_names", &ooe::planners::plannerNames, "The registered planners.");

  m.def("_load_python", &ooe::runner::loadPythonFile, py::arg("path"));

  // A sweep's `python:` files run in this interpreter (ooe._run_python).
  ooe::runner::setPythonLoader([](const std::string& path) {
    py::gil_scoped_acquire gil;
    try {
      py::module_::import("ooe").attr("_run_python")(path);
    } catch (py::error_already_set& e) {
      throw ooe::InputError("python: " + path + " raised:\n" + pythonTraceback(e));
    }
  });

  m.def(
      "_register_planner",
      [](const std::string& name, py::object factory, const py::dict& params) {
        // Kept for the process's life: the registry outlives the interpreter's objects.
        PyObject* f = factory.release().ptr();
        ooe::planners::registerPlanner(
            name,
            [name,
             f](const ooe::planners::PlannerContext& c) -> std::unique_ptr<ooe::planners::Planner> {
              py::gil_scoped_acquire gil;
              try {
                py::object impl = py::reinterpret_borrow<py::object>(f)(plannerContext(c, name));
                return std::make_unique<PythonPlanner>(name, impl);
              } catch (py::error_already_set& e) {
                throw std::runtime_error("python planner '" + name + "': its factory raised:\n" +
                                         pythonTraceback(e));
              }
            },
            {}, pythonParams(params));
      },
      py::arg("name"), py::arg("factory"), py::arg("params"));

  m.def(
      "_scenario_yaml",
      [](const std::string& path, const std::map<std::string, std::string>& set) {
        if (set.empty()) return ooe::scenarios::toYaml(ooe::scenarios::loadScenario(path));
        const ooe::runner::LoadedSweep s =
            ooe::runner::singleTrialPlan(path, "ours", 1, std::nullopt, overrides(set));
        return ooe::scenarios::toYaml(s.scenarios.begin()->second);
      },
      py::arg("path"), py::arg("set"));

  m.def(
      "_scenario_json",
      [](const std::string& path, const std::map<std::string, std::string>& set) {
        const ooe::scenarios::Scenario sc =
            set.empty()
                ? ooe::scenarios::loadScenario(path)
                : ooe::runner::singleTrialPlan(path, "ours", 1, std::nullopt, overrides(set))
                      .scenarios.begin()
                      ->second;
        const ooe::scenarios::LoadedWorld world = ooe::scenarios::loadWorld(sc);
        ooe::runner::Json j = ooe::runner::trialSkeleton(sc, &world);
        for (const char* k : {"found", "found_checkpoints", "first_detections"}) j.erase(k);
        return j.dump();
      },
      py::arg("path"), py::arg("set"));

  m.def(
      "_run_trial",
      [](const std::string& path, const std::string& planner, uint64_t seed, const std::string& out,
         std::optional<double> minutes, const std::map<std::string, std::string>& set) {
        const ooe::runner::LoadedSweep loaded =
            ooe::runner::singleTrialPlan(path, planner, seed, minutes, overrides(set));
        ooe::runner::SweepOptions opt;
        opt.out_dir = out;
        opt.overwrite = true;
        opt.progress = 0;
        {
          py::gil_scoped_release release;
          ooe::runner::runSweep(loaded.plan, ooe::runner::scenarioTrialFunction(loaded.scenarios),
                                opt);
        }
        return ooe::runner::trialDir(out, loaded.plan.grid.front());
      },
      py::arg("path"), py::arg("planner"), py::arg("seed"), py::arg("out"), py::arg("minutes"),
      py::arg("set"));

  m.def(
      "_sweep",
      [](const std::string& path, const std::string& out, int jobs, bool resume, bool retry_failed,
         bool progress, const std::map<std::string, std::string>& set, const std::string& shard) {
        ooe::runner::SweepOptions opt;
        opt.out_dir = out;
        opt.jobs = jobs > 0 ? jobs : ooe::runner::defaultJobs();
        opt.resume = resume;
        opt.retry_failed = retry_failed;
        if (retry_failed && !resume) throw ooe::InputError("retry_failed: needs resume");
        opt.progress = progress ? 1 : 0;
        if (shard == "auto") {
          opt.shard = ooe::runner::shardFromSlurm(
              [](const char* name) { return static_cast<const char*>(std::getenv(name)); });
        } else if (!shard.empty()) {
          opt.shard = ooe::runner::parseShard(shard, "shard");
        }
        if (resume) ooe::runner::loadManifestPlugins(out);
        const ooe::runner::LoadedSweep loaded = ooe::runner::loadSweepPlan(path, overrides(set));
        ooe::runner::SweepReport rep;
        {
          py::gil_scoped_release release;
          rep = ooe::runner::runSweep(loaded.plan,
                                      ooe::runner::scenarioTrialFunction(loaded.scenarios), opt);
        }
        py::dict d;
        d["trials"] = rep.in_shard;
        d["ran"] = rep.ran;
        d["skipped"] = rep.skipped;
        d["failed"] = rep.failed();
        d["by_status"] = rep.by_status;
        d["wall_s"] = rep.wall_s;
        d["out"] = out;
        return d;
      },
      py::arg("path"), py::arg("out"), py::arg("jobs"), py::arg("resume"), py::arg("retry_failed"),
      py::arg("progress"), py::arg("set"), py::arg("shard"));

  m.def(
      "_analyze",
      [](const std::string& dir, bool from_checkpoints, std::optional<double> radius_m) {
        ooe::analysis::AnalyzeOptions opt;
        opt.from_checkpoints = from_checkpoints;
        if (radius_m) {
          if (!(*radius_m >= 0) || !std::isfinite(*radius_m))
            throw ooe::InputError("precision_radius_m: must be a finite number >= 0 [m]");
          opt.object_precision_radius_m = *radius_m;
        }
        std::unique_ptr<ooe::analysis::Analysis> a;
        {
          py::gil_scoped_release release;
          a = ooe::analysis::analyzeDir(dir, opt);
          ooe::analysis::writeAnalysis(*a, nlohmann::json(ooe::runner::provenanceJson()));
        }
        return a->warnings;
      },
      py::arg("dir"), py::arg("from_checkpoints"), py::arg("precision_radius_m"));

  py::class_<PlannedStep>(m, "PlannedStep",
                          "A step of the episode's own planner (Env.planner_step), to pass to "
                          "Env.step.")
      .def_property_readonly(
          "waypoints",
          [](const PlannedStep& s) {
            py::list w;
            for (const auto& v : s.plan.segment.waypoints)
              w.append(py::make_tuple(v.position.x(), v.position.y(), v.position.z(), v.yaw_rad));
            return w;
          })
      .def_property_readonly("action", [](const PlannedStep& s) { return s.plan.stats.action; })
      .def_property_readonly("status", [](const PlannedStep& s) {
        return std::string(s.plan.status == ooe::planners::PlanStatus::kOk          ? "ok"
                           : s.plan.status == ooe::planners::PlanStatus::kExhausted ? "exhausted"
                                                                                    : "failed");
      });

  py::class_<EnvCore>(m, "_EnvCore")
      .def(py::init<const std::string&, const std::string&, uint64_t, std::optional<double>,
                    const std::map<std::string, std::string>&, std::string, bool>(),
           py::arg("path"), py::arg("planner"), py::arg("seed"), py::arg("minutes"), py::arg("set"),
           py::arg("out"), py::arg("rgb"))
      .def("reset", &EnvCore::reset, py::arg("seed"))
      .def("step_waypoints", &EnvCore::stepWaypoints, py::arg("action"))
      .def("step_planned", &EnvCore::stepPlanned, py::arg("step"))
      .def("plan", &EnvCore::plan)
      .def("observation", &EnvCore::observation)
      .def("info", &EnvCore::info)
      .def("ended", &EnvCore::ended)
      .def("terminated", &EnvCore::terminated)
      .def("finish", &EnvCore::finish)
      .def("spaces", &EnvCore::spaces)
      .def("explorable_volume_m3", &EnvCore::explorableVolumeM3);

  py::class_<Map>(m, "Map", "A checkpoint map (a trial's checkpoints/*.map), queried at points.")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("voxel_size", &Map::voxelSize, "Voxel edge [m].")
      .def("distance", &Map::distance, py::arg("points"),
           "ESDF distance [m] at each of (N, 3) points; NaN where unobserved.")
      .def("tsdf", &Map::tsdf, py::arg("points"),
           "(distance [m], weight) of the TSDF at each point's voxel; NaN and 0 unobserved.")
      .def("occupancy", &Map::occupancy, py::arg("points"),
           "Voxel class at each point: 0 unknown, 1 free, 2 occupied (uint8).")
      .def("labels", &Map::labels, py::arg("points"),
           "Label of each point's voxel: class id + 1, 0 unlabelled (int32).")
      .def("labelled_voxels", &Map::labelledVoxels,
           "The labelled voxels as arrays: center (N, 3), class_id, confidence, frontier "
           "(bool), direction (N, 3), detections, first_s, last_s.")
      .def("frontier_voxels", &Map::frontierVoxels,
           "Centres (M, 3) of the map-frontier voxels (unknown, beside observed free space).")
      .def("occupied_voxels", &Map::occupiedVoxels, "Centres (K, 3) of the occupied voxels.");
}
