// Checkpoint maps read with mapping's SemanticMap::load (built when mapping provides it).
#include <filesystem>
#include <optional>

#include "analysis/found_times.h"
#include "common/status.h"

namespace ooe::analysis {

namespace fs = std::filesystem;

bool canLoadCheckpointMaps() { return true; }

struct MapCheckpoints::Loaded {
  size_t index = 0;
  std::optional<mapping::SemanticMap> map;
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
  if (!loaded_->map || loaded_->index != i) {
    loaded_->map.reset();  // Keep one map in memory at a time.
    if (!fs::exists(files_[i])) throw InputError(files_[i] + ": checkpoint file missing");
    loaded_->map.emplace(mapping::SemanticMap::load(files_[i]));
    loaded_->index = i;
  }
  return loaded_->map->countLabelled(box_W, class_id);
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
