#include "ooe/analysis/object_search.h"

#include <cmath>
#include <sstream>

#include "ooe/analysis/io.h"
#include "ooe/common/numbers.h"
#include "ooe/common/status.h"

namespace ooe::analysis {

namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

std::vector<PlannerStepRow> readPlannerSteps(const std::string& path) {
  std::istringstream in(readFile(path));
  std::vector<PlannerStepRow> out;
  std::string line;
  int line_no = 0;
  // Column index of each field read, from the header.
  static const char* kColumns[] = {"time_s", "gain_obj", "goal_x", "goal_y", "goal_z"};
  int col[5] = {-1, -1, -1, -1, -1};
  size_t width = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = splitCsvLine(line);
    if (width == 0) {
      width = cells.size();
      for (size_t i = 0; i < cells.size(); ++i) {
        for (int k = 0; k < 5; ++k) {
          if (cells[i] == kColumns[k]) col[k] = static_cast<int>(i);
        }
      }
      for (int k = 0; k < 5; ++k) {
        if (col[k] < 0) {
          throw InputError(path + ":" + std::to_string(line_no) + ": header has no column " +
                           kColumns[k]);
        }
      }
      continue;
    }
    if (cells.size() != width) {
      throw InputError(path + ":" + std::to_string(line_no) + ": expected " +
                       std::to_string(width) + " columns, got " + std::to_string(cells.size()));
    }
    double v[5];
    for (int k = 0; k < 5; ++k) {
      std::string why;
      if (!parseNumber(cells[static_cast<size_t>(col[k])], &v[k], &why)) {
        throw InputError(path + ":" + std::to_string(line_no) + ": column " + kColumns[k] + ": " +
                         why);
      }
    }
    PlannerStepRow r;
    r.time_s = v[0];
    r.gain_obj = v[1];
    r.goal_W = {v[2], v[3], v[4]};
    out.push_back(r);
  }
  return out;
}

double distanceToBox(const AlignedBox& box_W, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d d =
      (box_W.min - p_W).cwiseMax(Eigen::Vector3d::Zero()).cwiseMax(p_W - box_W.max);
  return d.norm();
}

ObjectPrecision objectPrecision(const std::vector<PlannerStepRow>& steps,
                                const std::vector<ObjectInfo>& objects,
                                const std::vector<std::optional<double>>& found_times_s,
                                double radius_m) {
  ObjectPrecision p;
  const auto unfoundAt = [&](size_t o, double t) {
    return o >= found_times_s.size() || !found_times_s[o] || *found_times_s[o] > t;
  };
  for (const PlannerStepRow& s : steps) {
    if (!(s.gain_obj > 0)) continue;
    bool any_unfound = false, toward = false;
    for (size_t o = 0; o < objects.size(); ++o) {
      if (!unfoundAt(o, s.time_s)) continue;
      any_unfound = true;
      toward = toward || distanceToBox(objects[o].gt_box_W, s.goal_W) <= radius_m;
    }
    if (!any_unfound) continue;
    ++p.steps;
    if (toward) ++p.toward_unfound;
  }
  return p;
}

std::vector<std::optional<double>> firstDetectionTimes(const TrialRecord& trial) {
  std::vector<std::optional<double>> out(trial.objects.size());
  for (size_t o = 0; o < trial.objects.size(); ++o) {
    for (const auto& f : trial.first_detections) {
      if (f.id == trial.objects[o].id) out[o] = f.time_s;
    }
  }
  return out;
}

std::optional<double> pathLengthAtCheckpoint(const TrialRecord& trial, double time_s) {
  for (const auto& c : trial.checkpoints) {
    if (std::abs(c.time_s - time_s) < 1e-6) return c.path_length_m;
  }
  return std::nullopt;
}

bool recordsCheckpointPathLength(const TrialRecord& trial) {
  for (const auto& c : trial.checkpoints) {
    if (c.path_length_m) return true;
  }
  return false;
}

}  // namespace ooe::analysis
