#include "detection/detector.h"

#include <algorithm>

#include "common/status.h"
#include "detection/ground_truth_detector.h"

namespace ooe::detection {

Detector::~Detector() = default;

int classIdOf(const DetectorContext& context, const std::string& name, const std::string& key) {
  const auto it = std::find(context.classes.begin(), context.classes.end(), name);
  if (it == context.classes.end())
    throw InputError(key + ": class '" + name + "' is not one of the scenario's classes");
  return static_cast<int>(it - context.classes.begin());
}

std::unique_ptr<Detector> makeDetector(const DetectorConfig& config,
                                       const DetectorContext& context) {
  std::string why;
  if (!config.isValid(&why)) throw InputError("detector." + why);
  if (config.type == "ground_truth")
    return std::make_unique<GroundTruthDetector>(config.ground_truth, context);
  throw InputError("detector.type: '" + config.type + "' is not available yet in this build");
}

}  // namespace ooe::detection
