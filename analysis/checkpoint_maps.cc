// Checkpoint maps read with mapping's SemanticMap::load / loadLabelledVoxels (built when
// mapping provides them).
#include <filesystem>
#include <optional>

#include "ooe/analysis/found_times.h"
#include "ooe/common/status.h"

namespace ooe::analysis {

namespace fs = std::filesystem;

bool canLoadCheckpointMaps() { return true; }

struct MapCheckpoints::Loaded {
  size_t index = 0;
  std::optional<std::vector<mapping::LabelledVoxel>> labelled;  // Of checkpoint `index`.
};

MapCheckpoints::MapCheckpoints(const TrialRecord& trial) : loaded_(std::make_unique<Loaded>()) {
  for (const auto& c : trial.checkpoints) {
    times_.push_back(c.time_s);
    const fs::path p(c.file);
    files_.push_back(p.is_absolute() ? p.string() : (fs::path(trial.dir) / p).string());
  }
}

MapCheckpoints::~MapCheckpoints() = default;

int MapCheckpoints::count(size_t i, const AlignedBox& box_W, int class_id) {
  if (!loaded_->labelled || loaded_->index != i) {
    loaded_->labelled.reset();  // Keep one checkpoint in memory at a time.
    if (!fs::exists(files_[i])) throw InputError(files_[i] + ": checkpoint file missing");
    // Only the labels count (the map's own countLabelled() over the same voxels): no TSDF built.
    loaded_->labelled.emplace(mapping::SemanticMap::loadLabelledVoxels(files_[i]));
    loaded_->index = i;
  }
  return countLabelledInBox(*loaded_->labelled, box_W, class_id);
}

MapSnapshot loadMapSnapshot(const std::string& path) {
  if (!fs::exists(path)) throw InputError(path + ": checkpoint file missing");
  const auto map = mapping::SemanticMap::load(path);
  MapSnapshot s;
  s.voxel_size_m = map.voxelSize();
  s.occupied_W = map.occupiedVoxelCenters();
  s.labelled = map.labelledVoxels();
  return s;
}

}  // namespace ooe::analysis
