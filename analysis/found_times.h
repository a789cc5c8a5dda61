#pragma once
// Found times, recomputed offline from the checkpoints exactly as the paper did (§IV-A): an object
// is localised at the first checkpoint where at least n_vox (found_min_voxels, 20 in the paper)
// voxels labelled with its class lie inside its ground-truth box.
//
// The core (foundTimes) only needs "how many labelled voxels of class c are in box B at checkpoint
// i", so tests drive it with hand-made lists of labelled voxels and the command drives it with the
// real checkpoint maps (MapCheckpoints).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ooe/analysis/results.h"
#include "ooe/common/geometry.h"
#include "ooe/mapping/semantic_map.h"

namespace ooe::analysis {

// Labelled voxels (surface or frontier) of class class_id whose centre lies in box_W (box bounds
// inclusive, as AlignedBox::contains), the same definition as SemanticMap::countLabelled.
int countLabelledInBox(const std::vector<mapping::LabelledVoxel>& voxels, const AlignedBox& box_W,
                       int class_id);

// A sequence of checkpoints, in increasing time.
class CheckpointCounts {
 public:
  virtual ~CheckpointCounts() = default;
  virtual size_t size() const = 0;
  virtual double timeS(size_t i) const = 0;
  // Labelled voxels of class_id inside box_W at checkpoint i.
  virtual int count(size_t i, const AlignedBox& box_W, int class_id) = 0;
};

// Per object (same order as `objects`): the first checkpoint time with count >= min_voxels, or
// empty when no checkpoint reaches it. Visits checkpoints in order and stops once all are found.
std::vector<std::optional<double>> foundTimes(CheckpointCounts& checkpoints,
                                              const std::vector<ObjectInfo>& objects,
                                              int min_voxels);

// Checkpoints held in memory as lists of labelled voxels.
class VoxelListCheckpoints : public CheckpointCounts {
 public:
  void add(double time_s, std::vector<mapping::LabelledVoxel> voxels);
  size_t size() const override { return times_.size(); }
  double timeS(size_t i) const override { return times_[i]; }
  int count(size_t i, const AlignedBox& box_W, int class_id) override;

 private:
  std::vector<double> times_;
  std::vector<std::vector<mapping::LabelledVoxel>> voxels_;
};

// True when this build can read checkpoint maps (mapping's SemanticMap::load is linked in).
bool canLoadCheckpointMaps();

// A trial's checkpoint files, loaded one at a time with SemanticMap::load and counted with
// SemanticMap::countLabelled. Throws InputError (naming the file) for a missing or corrupt file.
class MapCheckpoints : public CheckpointCounts {
 public:
  explicit MapCheckpoints(const TrialRecord& trial);
  ~MapCheckpoints() override;
  size_t size() const override { return files_.size(); }
  double timeS(size_t i) const override { return times_[i]; }
  int count(size_t i, const AlignedBox& box_W, int class_id) override;

 private:
  struct Loaded;
  std::vector<double> times_;
  std::vector<std::string> files_;
  std::unique_ptr<Loaded> loaded_;
};

// What a top-view figure draws from one checkpoint.
struct MapSnapshot {
  double voxel_size_m = 0.2;
  std::vector<Eigen::Vector3d> occupied_W;       // Occupied voxel centres.
  std::vector<mapping::LabelledVoxel> labelled;  // Labelled voxels.
};
// Loads a checkpoint map for a figure; throws InputError naming the file.
MapSnapshot loadMapSnapshot(const std::string& path);

// Where a trial's found times came from.
enum class FoundSource {
  kCheckpoints,  // Recomputed from the checkpoint maps (the paper's method).
  kTrialJson,    // trial.json found_checkpoints (no checkpoint maps available).
};
const char* foundSourceName(FoundSource s);

struct TrialFoundTimes {
  std::vector<std::optional<double>> times_s;  // Per trial.objects entry.
  FoundSource source = FoundSource::kCheckpoints;
  std::vector<std::string> warnings;  // E.g. disagreement with trial.json found_checkpoints.
};

// Found times of a (non-failed) trial. With prefer_checkpoints and maps loadable and listed, they
// are recomputed from the maps; otherwise taken from trial.json found_checkpoints (with a warning).
TrialFoundTimes trialFoundTimes(const TrialRecord& trial, bool prefer_checkpoints);

}  // namespace ooe::analysis
