// _ooe: the library from Python (pybind11). The package python/ooe/ wraps it: results come back
// as JSON text here and as dicts there; maps answer many points at once, numpy in, numpy out.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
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
#include "ooe/runner/provenance.h"
#include "ooe/runner/sweep.h"
#include "ooe/runner/sweep_plan.h"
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

class Map {
 public:
  explicit Map(const std::string& path) : map_(ooe::mapping::SemanticMap::load(path)) {
    map_.updateEsdf();
  }

  double voxelSize() const { return map_.voxelSize(); }

  py::array_t<double> distance(py::handle p) const {
    const auto a = points(p);
    py::array_t<double> out(a.shape(0));
    auto r = a.unchecked<2>();
    auto o = out.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
      double d = 0;
      o(i) = map_.distance(Eigen::Vector3d(r(i, 0), r(i, 1), r(i, 2)), &d) ? d : std::nan("");
    }
    return out;
  }

  py::array_t<uint8_t> occupancy(py::handle p) const {
    const auto a = points(p);
    py::array_t<uint8_t> out(a.shape(0));
    auto r = a.unchecked<2>();
    auto o = out.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
      o(i) = static_cast<uint8_t>(map_.voxelClass(Eigen::Vector3d(r(i, 0), r(i, 1), r(i, 2))));
    return out;
  }

  py::array_t<int32_t> labels(py::handle p) const {
    const auto a = points(p);
    py::array_t<int32_t> out(a.shape(0));
    auto r = a.unchecked<2>();
    auto o = out.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
      o(i) = map_.label(map_.indexOf(Eigen::Vector3d(r(i, 0), r(i, 1), r(i, 2))));
    return out;
  }

  py::dict labelledVoxels() const {
    const std::vector<ooe::mapping::LabelledVoxel> v = map_.labelledVoxels();
    const auto n = static_cast<py::ssize_t>(v.size());
    py::array_t<double> center({n, py::ssize_t{3}}), direction({n, py::ssize_t{3}});
    py::array_t<int32_t> class_id(n), detections(n);
    py::array_t<float> confidence(n);
    py::array_t<bool> frontier(n);
    py::array_t<double> first_s(n), last_s(n);
    auto c = center.mutable_unchecked<2>();
    auto d = direction.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i) {
      const auto& x = v[static_cast<size_t>(i)];
      for (int k = 0; k < 3; ++k) {
        c(i, k) = x.center_W[k];
        d(i, k) = x.direction_W[k];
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
    out["detections"] = detections;
    out["first_s"] = first_s;
    out["last_s"] = last_s;
    return out;
  }

  // Map-frontier voxels: unknown, with an observed free 6-neighbour (the map's own test decides).
  py::array_t<double> frontierVoxels() const {
    std::set<std::array<int, 3>> seen;
    std::vector<Eigen::Vector3d> centres;
    for (const ooe::mapping::VoxelIndex& v : map_.observedVoxels()) {
      if (map_.voxelClass(v) != ooe::mapping::VoxelClass::kFree) continue;
      for (int axis = 0; axis < 3; ++axis)
        for (int s : {-1, 1}) {
          ooe::mapping::VoxelIndex n = v;
          n[axis] += s;
          if (!seen.insert({n.x(), n.y(), n.z()}).second) continue;
          if (map_.isMapFrontier(n)) centres.push_back(map_.centerOf(n));
        }
    }
    return rows(centres);
  }

  py::array_t<double> occupiedVoxels() const { return rows(map_.occupiedVoxelCenters()); }

 private:
  static py::array_t<double> rows(const std::vector<Eigen::Vector3d>& p) {
    py::array_t<double> out({static_cast<py::ssize_t>(p.size()), py::ssize_t{3}});
    auto o = out.mutable_unchecked<2>();
    for (size_t i = 0; i < p.size(); ++i)
      for (int k = 0; k < 3; ++k) o(static_cast<py::ssize_t>(i), k) = p[i][k];
    return out;
  }

  ooe::mapping::SemanticMap map_;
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
         bool progress, const std::map<std::string, std::string>& set) {
        ooe::runner::SweepOptions opt;
        opt.out_dir = out;
        opt.jobs = jobs > 0 ? jobs : ooe::runner::defaultJobs();
        opt.resume = resume;
        opt.retry_failed = retry_failed;
        if (retry_failed && !resume) throw ooe::InputError("retry_failed: needs resume");
        opt.progress = progress ? 1 : 0;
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
      py::arg("progress"), py::arg("set"));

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

  py::class_<Map>(m, "Map", "A checkpoint map (a trial's checkpoints/*.map), queried at points.")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("voxel_size", &Map::voxelSize, "Voxel edge [m].")
      .def("distance", &Map::distance, py::arg("points"),
           "ESDF distance [m] at each of (N, 3) points; NaN where unobserved.")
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
