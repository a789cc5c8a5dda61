#include "ooe/fuzz/harnesses.h"

#include <zlib.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "ooe/analysis/results.h"
#include "ooe/common/status.h"
#include "ooe/fuzz/fuzz_input.h"
#include "ooe/mapping/semantic_map.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/scenarios/scenario_io.h"
#include "ooe/scenarios/sweep.h"

namespace ooe::fuzz {

int fuzzScenario(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const scenarios::Scenario s = scenarios::parseScenario(text, "fuzz.yaml", "/nowhere");
    const std::string resolved = scenarios::toYaml(s);
    // Same file name: toYaml cites it.
    const scenarios::Scenario again = scenarios::parseScenario(resolved, "fuzz.yaml", "/nowhere");
    if (scenarios::toYaml(again) != resolved) std::abort();  // toYaml must round-trip.
  } catch (const InputError&) {
  }
  return 0;
}

namespace {
// The sweep input sits in a folder that also holds the small maze scenario, so a sweep naming
// small_maze.yaml reaches the scenario checks and the grid expansion.
std::string sweepPath() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(inputPath("_sweep"));
  fs::create_directories(dir);
  fs::copy_file(fs::path(OOE_SOURCE_DIR) / "scenarios" / "small_maze.yaml", dir / "small_maze.yaml",
                fs::copy_options::overwrite_existing);
  return (dir / "sweep.yaml").string();
}
}  // namespace

int fuzzSweep(const uint8_t* data, size_t size) {
  static const std::string path = sweepPath();
  if (!writeInput(path, data, size)) return 0;
  try {
    const scenarios::SweepSpec sweep = scenarios::loadSweep(path);
    (void)scenarios::expandTrials(sweep);
  } catch (const InputError&) {
  }
  return 0;
}

int fuzzTrialJson(const uint8_t* data, size_t size) {
  static const std::string path = inputPath(".json");
  if (!writeInput(path, data, size)) return 0;
  try {
    const analysis::TrialRecord t = analysis::readTrial(path);
    (void)t.hasCoverage();
  } catch (const InputError&) {
  }
  return 0;
}

int fuzzCheckpoint(const uint8_t* data, size_t size) {
  static const std::string path = inputPath(".map");
  if (!writeInput(path, data, size)) return 0;
  bool full_ok = false, labels_ok = false;
  size_t full_labels = 0, labels_only = 0;
  try {
    const mapping::SemanticMap map = mapping::SemanticMap::load(path);
    full_labels = map.labelledVoxels().size();
    full_ok = true;
  } catch (const InputError&) {
  }
  try {
    labels_only = mapping::SemanticMap::loadLabelledVoxels(path).size();
    labels_ok = true;
  } catch (const InputError&) {
  }
  // Both readers accept the same files, with the same labels.
  if (full_ok != labels_ok || full_labels != labels_only) std::abort();
  return 0;
}

int fuzzCheckpointPayload(const uint8_t* data, size_t size) {
  // Header: magic, version 2, voxel size 0.5 m, 4 voxels per block side (fuzz/corpus/
  // checkpoint_payload holds payloads of such maps), sizes, CRC; then the deflated payload.
  std::vector<uint8_t> comp(compressBound(static_cast<uLong>(size)));
  uLongf comp_size = comp.size();
  if (compress2(comp.data(), &comp_size, data, static_cast<uLong>(size), 1) != Z_OK) return 0;
  const uint32_t crc = static_cast<uint32_t>(crc32(0L, data, static_cast<uInt>(size)));
  std::vector<uint8_t> file;
  const auto put = [&](const void* p, size_t n) {
    file.insert(file.end(), static_cast<const uint8_t*>(p), static_cast<const uint8_t*>(p) + n);
  };
  const char magic[8] = {'O', 'O', 'E', 'M', 'A', 'P', '\r', '\n'};
  const uint32_t version = 2, side = 4;
  const double voxel = 0.5;
  const uint64_t raw64 = size, comp64 = comp_size;
  put(magic, 8);
  put(&version, 4);
  put(&voxel, 8);
  put(&side, 4);
  put(&raw64, 8);
  put(&comp64, 8);
  put(&crc, 4);
  put(comp.data(), comp_size);
  return fuzzCheckpoint(file.data(), file.size());
}

}  // namespace ooe::fuzz
