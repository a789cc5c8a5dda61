#include "ooe/detection/detector.h"

#include <algorithm>
#include <stdexcept>

#include "ooe/common/config.h"
#include "ooe/common/registry.h"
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

namespace {

ComponentRegistry<DetectorFactory>& registry() {
  static ComponentRegistry<DetectorFactory> r([](ComponentRegistry<DetectorFactory>* b) {
    b->add("ground_truth", [](const DetectorConfig& c, const DetectorContext& x) {
      return std::unique_ptr<Detector>(new GroundTruthDetector(c.ground_truth, x));
    });
    b->add("color", [](const DetectorConfig& c, const DetectorContext& x) {
      return std::unique_ptr<Detector>(new ColorDetector(c.color, x));
    });
    b->add("dnn", [](const DetectorConfig& c, const DetectorContext& x) {
      return std::unique_ptr<Detector>(new DnnDetector(c.dnn, x));
    });
    b->add("hog", [](const DetectorConfig& c, const DetectorContext& x) {
      return std::unique_ptr<Detector>(new HogDetector(c.hog, x));
    });
  });
  return r;
}

}  // namespace

void registerDetector(const std::string& type, DetectorFactory factory, Params params) {
  DetectorConfig built_in;
  built_in.params.clear();
  checkComponentName("detector", type, configKeys(built_in));
  registry().add(type, std::move(factory), std::move(params));
}

ParamSections registeredDetectorParams() { return registry().paramSections(); }

std::vector<std::string> detectorTypes() { return registry().names(); }

std::unique_ptr<Detector> makeDetector(const DetectorConfig& config,
                                       const DetectorContext& context) {
  std::string why;
  if (!config.isValid(&why)) throw InputError("detector." + why);
  const auto entry = registry().find(config.type);
  if (!entry) throw InputError("detector.type: unknown detector '" + config.type + "'");
  std::unique_ptr<Detector> detector = entry->value(config, context);
  if (detector == nullptr)
    throw std::runtime_error("detector '" + config.type + "': its factory returned nothing");
  return detector;
}

}  // namespace ooe::detection
