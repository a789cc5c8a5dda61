#pragma once
// Keys that moved in the scenario format. Old files keep loading: the reader moves each old key
// into its new place and warns, naming both ("planner.object_gain_factor is now
// planner.ours.object_gain_factor"); `ooe migrate FILE` rewrites a scenario or sweep file, its
// comments and layout kept. What moved (docs/planners.md, "Where the keys are"):
//  - the keys of one planner from `planner:` into its own section: `planner.ours:` (the RRT*
//    planner of ours, volumetric and ours_tracked), `planner.aeos:`, `planner.frontier:`;
//  - the vehicle limits and the collision radius into `vehicle:`, the planner's camera model into
//    `camera:` (`planner.camera_h_fov_deg` is `camera.h_fov_deg`): each is given once. An old key
//    whose new place holds another value is an error naming both (the file described two
//    vehicles; the one ooe now flies and plans for is `vehicle:`).

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "ooe/scenarios/yaml_io.h"

namespace ooe::scenarios {

// One moved key, as dotted paths from the scenario's top level.
struct KeyMove {
  std::string from;  // "planner.object_gain_factor"
  std::string to;    // "planner.ours.object_gain_factor"
};
const std::vector<KeyMove>& keyMoves();

// The new place of a dotted scenario key that moved, else nullopt ("planner.object_gain_factor"
// -> "planner.ours.object_gain_factor"; a key below a moved one moves with it).
std::optional<std::string> movedKey(const std::string& dotted);

// Moves the old keys of a scenario tree (a scenario file, or a sweep's overrides or variant) into
// their new places, in place. Returns one warning per moved key, "FILE:LINE: OLD is now NEW";
// an old key whose new place holds another value is an error in *sink (sink->file names the file).
// Lines come from `marks` where given: the tree `root` was cloned from (a clone has none).
std::vector<std::string> migrateScenarioTree(YAML::Node root, yamlio::ErrorSink* sink,
                                             const YAML::Node& marks = YAML::Node());

// Prints each warning to stderr ("ooe: warning: ..."), each only once per process (a sweep loads
// one scenario for many trials).
void warnOnce(const std::vector<std::string>& warnings);

// `ooe migrate`: the text of a scenario or sweep file (a file with `scenarios:` is a sweep: its
// overrides, variants and grid keys) with every old key moved. Block mappings keep their comments
// and order: a moved line goes to the end of its new section (created where missing), a one-line
// flow mapping is written again in flow style. *changes gets one line per moved key. Throws
// InputError for invalid YAML or conflicting values.
std::string migrateFileText(const std::string& text, const std::string& file,
                            std::vector<std::string>* changes);

}  // namespace ooe::scenarios
