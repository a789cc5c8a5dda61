#include "ooe/analysis/found_times.h"

#include <cmath>
#include <filesystem>

#include "ooe/analysis/io.h"

namespace ooe::analysis {

int countLabelledInBox(const std::vector<mapping::LabelledVoxel>& voxels, const AlignedBox& box_W,
                       int class_id) {
  int n = 0;
  for (const auto& v : voxels) {
    if (v.class_id == class_id && box_W.contains(v.center_W)) ++n;
  }
  return n;
}

std::vector<std::optional<double>> foundTimes(CheckpointCounts& checkpoints,
                                              const std::vector<ObjectInfo>& objects,
                                              int min_voxels) {
  std::vector<std::optional<double>> out(objects.size());
  size_t remaining = objects.size();
  for (size_t i = 0; i < checkpoints.size() && remaining > 0; ++i) {
    for (size_t o = 0; o < objects.size(); ++o) {
      if (out[o]) continue;
      // Paper §IV-A: localised when >= n_vox labelled voxels of the class are in the GT box.
      if (checkpoints.count(i, objects[o].gt_box_W, objects[o].class_id) >= min_voxels) {
        out[o] = checkpoints.timeS(i);
        --remaining;
      }
    }
  }
  return out;
}

void VoxelListCheckpoints::add(double time_s, std::vector<mapping::LabelledVoxel> voxels) {
  times_.push_back(time_s);
  voxels_.push_back(std::move(voxels));
}

int VoxelListCheckpoints::count(size_t i, const AlignedBox& box_W, int class_id) {
  return countLabelledInBox(voxels_[i], box_W, class_id);
}

const char* foundSourceName(FoundSource s) {
  return s == FoundSource::kCheckpoints ? "checkpoints" : "trial.json";
}

TrialFoundTimes trialFoundTimes(const TrialRecord& trial, bool prefer_checkpoints) {
  TrialFoundTimes out;
  out.times_s.assign(trial.objects.size(), std::nullopt);
  // trial.json's own checkpoint found times, by object id.
  std::vector<std::optional<double>> from_json(trial.objects.size());
  for (size_t o = 0; o < trial.objects.size(); ++o) {
    for (const auto& f : trial.found_checkpoints) {
      if (f.id == trial.objects[o].id) from_json[o] = f.time_s;
    }
  }
  const bool use_maps = prefer_checkpoints && canLoadCheckpointMaps() && !trial.checkpoints.empty();
  if (!use_maps) {
    out.source = FoundSource::kTrialJson;
    out.times_s = from_json;
    if (prefer_checkpoints) {
      out.warnings.push_back(trial.path + ": " +
                             (trial.checkpoints.empty()
                                  ? std::string("no checkpoints listed")
                                  : std::string("this build cannot read checkpoint maps")) +
                             "; found times taken from found_checkpoints");
    }
    return out;
  }
  MapCheckpoints maps(trial);
  out.times_s = foundTimes(maps, trial.objects, trial.found_min_voxels);
  out.source = FoundSource::kCheckpoints;
  if (!trial.found_checkpoints.empty()) {
    for (size_t o = 0; o < trial.objects.size(); ++o) {
      const auto& a = out.times_s[o];
      const auto& b = from_json[o];
      const bool same = (!a && !b) || (a && b && std::abs(*a - *b) < 1e-6);
      if (!same) {
        out.warnings.push_back(trial.path + ": object " + trial.objects[o].id +
                               ": recomputed found time " + (a ? formatDouble(*a) : "never") +
                               " differs from found_checkpoints " +
                               (b ? formatDouble(*b) : "never"));
      }
    }
  }
  return out;
}

}  // namespace ooe::analysis
