#pragma once
// Lower-level scenario reading, for sweeps (overrides) and tests: parse from text or a YAML node.

#include <yaml-cpp/yaml.h>

#include <string>

#include "ooe/scenarios/scenario.h"

namespace ooe::scenarios {

// Reads and validates a scenario from YAML text; `file` names it in errors, relative paths (world
// and object meshes, world files and model folders, the DNN detector's network files) resolve
// against base_dir. Throws InputError as loadScenario does.
Scenario parseScenario(const std::string& yaml_text, const std::string& file,
                       const std::string& base_dir);
// The same from a parsed node (its old keys moved in place: scenarios/migrate.h).
Scenario readScenarioNode(YAML::Node root, const std::string& file, const std::string& base_dir);
// Deep merge: mappings merge key by key (recursively), anything else in `top` replaces `base`.
// Returns a new node; neither input is modified.
YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& top);

}  // namespace ooe::scenarios
