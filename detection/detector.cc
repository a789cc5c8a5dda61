#include "ooe/detection/detector.h"

#include <algorithm>

#include "ooe/common/status.h"
#include "ooe/detection/color_detector.h"
#include "ooe/detection/dnn_detector.h"
#include "ooe/detection/ground_truth_detector.h"
#include "ooe/detection/hog_detector.h"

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
  if (config.type == "color") return std::make_unique<ColorDetector>(config.color, context);
  if (config.type == "dnn") return std::make_unique<DnnDetector>(config.dnn, context);
  if (config.type == "hog") return std::make_unique<HogDetector>(config.hog, context);
  throw InputError("detector.type: unknown detector '" + config.type + "'");
}

}  // namespace ooe::detection
