#pragma once
// The detector interface (paper §III-B): one RGB(-D) frame in, bounding boxes
// {x, y, w, h (pixels), class, confidence} out, the input of the Wavefront Raycast.
// Built-in implementations, chosen by name from the scenario's `detector:` section:
//   ground_truth  boxes from the instance-id image plus a seeded noise model
//                 (ground_truth_detector.h)
//   color         HSV thresholding + morphology + connected components (color_detector.h)
//   dnn           OpenCV dnn running a Darknet YOLO or an ONNX model (dnn_detector.h)
//   hog           OpenCV's HOG + linear SVM people detector (hog_detector.h)
// and any registered with registerDetector() below.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ooe/common/config.h"
#include "ooe/common/detection_types.h"
#include "ooe/common/frame.h"
#include "ooe/common/geometry.h"
#include "ooe/detection/config.h"

namespace ooe::detection {

// What a detector knows about the scenario (never the simulator itself).
struct DetectorContext {
  std::vector<std::string> classes = {"person"};  // Scenario class list; class ids are indices.
  std::vector<int> object_class_ids;  // Class id of object k (instance id k + 2, common/frame.h).
  uint64_t seed = 0;  // Derived from the trial seed (e.g. deriveSeed(s, "detector")).
  // Optional, ground_truth only: world-frame bounds of object k, used to estimate how much of an
  // object is hidden (occluded or outside the image). Empty: only in-box occlusion is estimated.
  std::vector<AlignedBox> object_bounds_W;
};

class Detector {
 public:
  virtual ~Detector();
  virtual std::string name() const = 0;
  // Not const: the noisy detectors advance their seeded generator.
  virtual Detections detect(const Frame& frame) = 0;
  // Whether detect() reads frame.rgb (a simulator may skip rendering colour when not).
  virtual bool usesRgb() const { return true; }
  // Objects farther than this along the optical axis are never reported [m]; 0: no such limit.
  // The trial skips drawing distant objects beyond it (sim/renderer.h RenderChannels).
  virtual double maxDistanceM() const { return 0.0; }
};

// The detector named by config.type. Throws ooe::InputError for an invalid config, a class that is
// not in context.classes, or missing / unreadable DNN files (naming the path and the key, e.g.
// `detector.dnn.model_path`).
std::unique_ptr<Detector> makeDetector(const DetectorConfig& config,
                                       const DetectorContext& context);

// Builds a detector of a registered type from the whole (validated) detector config; a
// registered type reads its own section, config.params.at(type).
using DetectorFactory =
    std::function<std::unique_ptr<Detector>(const DetectorConfig&, const DetectorContext&)>;
// Registers detector `type` (in a user's program, or in a plugin: runner/plugin.h), chosen by
// `detector.type: <type>`. `params` (may be empty) declares its own `detector.<type>:` section.
// The type must be a YAML key (lower case, digits, _) and not a built-in's; registering a type
// again replaces it. Throws std::invalid_argument for a bad type.
void registerDetector(const std::string& type, DetectorFactory factory, Params params = {});

// A detector type as the registry holds it. The built-ins register so too, each in its own file
// (groundTruthDetector() in ground_truth_detector.h, ...; detector.cc lists them, one line each);
// their sections are Config structs of DetectorConfig, which the three functions below are about
// (a user's type, with `params`, leaves them empty: its section is checked like any Params).
struct DetectorRegistration {
  std::string type;
  DetectorFactory factory;
  Params params;  // Its `detector.<type>:` section, for a type without a Config struct.
  // Checks its section when it is the chosen type: false with *why "<section>.<field>: ...".
  std::function<bool(const DetectorConfig&, std::string* why)> check;
  // Whether its section differs from the defaults (a section of a type not chosen is an error).
  std::function<bool(const DetectorConfig&)> section_set;
  // Calls `f` on each file path of its section, which the scenario reader resolves against the
  // scenario's folder.
  std::function<void(DetectorConfig*, const std::function<void(std::string*)>& f)> paths;
};
void registerDetector(DetectorRegistration registration);

// The registration of a built-in detector class D (constructed from its section and the context)
// whose section is `section` of DetectorConfig: checked by the section's isValid(), set when it
// differs from its defaults; no files.
template <class D, class C>
DetectorRegistration builtInDetector(const std::string& type, C DetectorConfig::*section) {
  DetectorRegistration r;
  r.type = type;
  r.factory = [section](const DetectorConfig& c, const DetectorContext& x) {
    return std::unique_ptr<Detector>(new D(c.*section, x));
  };
  r.check = [type, section](const DetectorConfig& c, std::string* why) {
    std::string inner;
    return (c.*section).isValid(&inner) || invalidNested(why, type, inner);
  };
  r.section_set = [section](const DetectorConfig& c) { return !sameConfig(c.*section, C{}); };
  return r;
}
// Every registered type's registration, in type order.
std::vector<DetectorRegistration> detectorRegistrations();

// Index of `name` in context.classes; throws InputError "<key>: class '<name>' is not one of the
// scenario's classes" when absent.
int classIdOf(const DetectorContext& context, const std::string& name, const std::string& key);

}  // namespace ooe::detection
