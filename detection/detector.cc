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

// What the registry keeps of a registration (its params are the registry's own).
struct Entry {
  DetectorFactory factory;
  std::function<bool(const DetectorConfig&, std::string*)> check;
  std::function<bool(const DetectorConfig&)> section_set;
  std::function<void(DetectorConfig*, const std::function<void(std::string*)>&)> paths;
};

void add(ComponentRegistry<Entry>* r, DetectorRegistration d) {
  r->add(d.type,
         {std::move(d.factory), std::move(d.check), std::move(d.section_set), std::move(d.paths)},
         std::move(d.params));
}

ComponentRegistry<Entry>& registry() {
  // The built-ins, one line each; their registrations live in their own files.
  static ComponentRegistry<Entry> r([](ComponentRegistry<Entry>* b) {
    add(b, groundTruthDetector());
    add(b, colorDetector());
    add(b, dnnDetector());
    add(b, hogDetector());
  });
  return r;
}

}  // namespace

void registerDetector(DetectorRegistration d) {
  DetectorConfig built_in;
  built_in.params.clear();
  checkComponentName("detector", d.type, configKeys(built_in));
  add(&registry(), std::move(d));
}

void registerDetector(const std::string& type, DetectorFactory factory, Params params) {
  registerDetector(DetectorRegistration{type, std::move(factory), std::move(params), {}, {}, {}});
}

std::vector<DetectorRegistration> detectorRegistrations() {
  std::vector<DetectorRegistration> out;
  for (const std::string& type : registry().names()) {
    const auto e = registry().find(type);
    if (!e) continue;  // Replaced meanwhile by another thread: not listed.
    out.push_back(
        {type, e->value.factory, e->params, e->value.check, e->value.section_set, e->value.paths});
  }
  return out;
}

ParamSections registeredDetectorParams() { return registry().paramSections(); }

std::vector<std::string> detectorTypes() { return registry().names(); }

std::unique_ptr<Detector> makeDetector(const DetectorConfig& config,
                                       const DetectorContext& context) {
  std::string why;
  if (!config.isValid(&why)) throw InputError("detector." + why);
  const auto entry = registry().find(config.type);
  if (!entry) throw InputError("detector.type: unknown detector '" + config.type + "'");
  std::unique_ptr<Detector> detector = entry->value.factory(config, context);
  if (detector == nullptr)
    throw std::runtime_error("detector '" + config.type + "': its factory returned nothing");
  return detector;
}

}  // namespace ooe::detection
