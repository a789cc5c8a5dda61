#pragma once
// The key of a trial in a sweep: its folder under trials/ and its name in manifest.json.
// "<scenario>/<planner>/<seed>", or "<scenario>/<variant>/<planner>/<seed>" for a trial of a
// sweep variant (a grid point or a named override set). Shared by the runner, which makes the
// folders, and the analysis, which matches trial.json files against the manifest's grid.

#include <cstdint>
#include <string>

namespace ooe {

inline std::string trialKey(const std::string& scenario, const std::string& variant,
                            const std::string& planner, uint64_t seed) {
  return scenario + "/" + (variant.empty() ? "" : variant + "/") + planner + "/" +
         std::to_string(seed);
}

}  // namespace ooe
