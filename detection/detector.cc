#include "ooe/detection/detector.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

#include "ooe/common/config.h"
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

struct Entry {
  Entry(DetectorFactory f = {}, Params p = {}) : factory(std::move(f)), params(std::move(p)) {}
  DetectorFactory factory;
  Params params;  // The type's own section (empty for the built-ins: they have Config structs).
};
std::map<std::string, Entry>& registry() {
  static std::map<std::string, Entry> r;
  return r;
}
std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}

// Built-ins are registered on first use (static registrars in a static library can be dropped
// by the linker).
void registerBuiltinDetectors() {
  static std::once_flag once;
  std::call_once(once, [] {
    registry()["ground_truth"] = {[](const DetectorConfig& c, const DetectorContext& x) {
      return std::unique_ptr<Detector>(new GroundTruthDetector(c.ground_truth, x));
    }};
    registry()["color"] = {[](const DetectorConfig& c, const DetectorContext& x) {
      return std::unique_ptr<Detector>(new ColorDetector(c.color, x));
    }};
    registry()["dnn"] = {[](const DetectorConfig& c, const DetectorContext& x) {
      return std::unique_ptr<Detector>(new DnnDetector(c.dnn, x));
    }};
    registry()["hog"] = {[](const DetectorConfig& c, const DetectorContext& x) {
      return std::unique_ptr<Detector>(new HogDetector(c.hog, x));
    }};
  });
}

}  // namespace

void registerDetector(const std::string& type, DetectorFactory factory, Params params) {
  DetectorConfig built_in;
  built_in.params.clear();
  checkComponentName("detector", type, configKeys(built_in));
  std::lock_guard<std::mutex> lock(registryMutex());
  registerBuiltinDetectors();
  registry()[type] = {std::move(factory), std::move(params)};
}

ParamSections registeredDetectorParams() {
  std::lock_guard<std::mutex> lock(registryMutex());
  registerBuiltinDetectors();
  ParamSections sections;
  for (const auto& [type, e] : registry())
    if (!e.params.empty()) sections.emplace(type, e.params);
  return sections;
}

std::vector<std::string> detectorTypes() {
  std::lock_guard<std::mutex> lock(registryMutex());
  registerBuiltinDetectors();
  std::vector<std::string> types;
  for (const auto& [type, e] : registry()) types.push_back(type);
  return types;
}

std::unique_ptr<Detector> makeDetector(const DetectorConfig& config,
                                       const DetectorContext& context) {
  std::string why;
  if (!config.isValid(&why)) throw InputError("detector." + why);
  DetectorFactory factory;
  {
    std::lock_guard<std::mutex> lock(registryMutex());
    registerBuiltinDetectors();
    const auto it = registry().find(config.type);
    if (it == registry().end())
      throw InputError("detector.type: unknown detector '" + config.type + "'");
    factory = it->second.factory;
  }
  std::unique_ptr<Detector> detector = factory(config, context);
  if (detector == nullptr)
    throw std::runtime_error("detector '" + config.type + "': its factory returned nothing");
  return detector;
}

}  // namespace ooe::detection
