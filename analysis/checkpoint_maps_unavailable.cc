// Built instead of checkpoint_maps.cc while mapping/ does not yet define SemanticMap::load (see
// analysis/CMakeLists.txt): found times then come from trial.json found_checkpoints, and top views
// draw no voxels. Every entry point says so instead of pretending.
#include "ooe/analysis/found_times.h"
#include "ooe/common/status.h"

namespace ooe::analysis {

bool canLoadCheckpointMaps() { return false; }

struct MapCheckpoints::Loaded {};

MapCheckpoints::MapCheckpoints(const TrialRecord& trial) {
  throw InputError(trial.path +
                   ": this build cannot read checkpoint maps (mapping's "
                   "SemanticMap::load was not built)");
}

MapCheckpoints::~MapCheckpoints() = default;

int MapCheckpoints::count(size_t, const AlignedBox&, int) { return 0; }

MapSnapshot loadMapSnapshot(const std::string& path) {
  throw InputError(path +
                   ": this build cannot read checkpoint maps (mapping's SemanticMap::load "
                   "was not built)");
}

}  // namespace ooe::analysis
