// A scenario that validates runs: every number of the resolved scenario (each Config's visit()
// list, so a new key is covered without editing this file) is set in turn to extreme values
// (1e300, -1e300, 1e-300, 0; for integers INT_MAX, INT_MIN, 0) on the small maze. The validator
// either refuses the value (InputError) or the trial runs its 2 simulated seconds without failing
// and without ending early on a value that made the loop meaningless (a completed trial simulates
// its whole mission). One test per top-level section, so ctest runs them in parallel.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "ooe/common/status.h"
#include "ooe/runner/trial.h"
#include "ooe/scenarios/scenario.h"
#include "ooe/scenarios/sweep.h"

namespace ooe::runner {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(OOE_SOURCE_DIR) + "/scenarios/small_maze.yaml";

// Dotted paths of every scalar number, with whether it is an integer; lists are skipped.
struct NumericKeys {
  std::string prefix;
  std::vector<std::pair<std::string, bool>>* out;
  void operator()(const char* name, double&, const char*) { out->push_back({path(name), false}); }
  void operator()(const char* name, int&, const char*) { out->push_back({path(name), true}); }
  void operator()(const char* name, uint64_t&, const char*) { out->push_back({path(name), true}); }
  template <class T>
  void operator()(const char*, T&, const char*) {}
  template <class C>
  void section(const char* name, C& sub) {
    NumericKeys child{path(name), out};
    sub.visit(child);
  }
  template <class C>
  void list(const char*, std::vector<C>&) {}
  std::string path(const char* name) const { return prefix.empty() ? name : prefix + "." + name; }
};

std::vector<std::pair<std::string, bool>> numericKeys() {
  scenarios::Scenario s = scenarios::loadScenario(kScenario);
  std::vector<std::pair<std::string, bool>> keys;
  NumericKeys v{"", &keys};
  s.visit(v);
  return keys;
}

// The planner that reads a key (the shared keys are read by ours).
std::string plannerFor(const std::string& key) {
  if (key.find("planner.aeos_") == 0) return "aeos";
  if (key.find("planner.frontier_min_cluster") == 0) return "frontier";
  return "ours";
}

class ConfigExtremes : public testing::TestWithParam<std::string> {};

TEST_P(ConfigExtremes, ValidatedMeansTheTrialRuns) {
  const std::string section = GetParam();
  const fs::path dir =
      fs::temp_directory_path() / ("ooe_extremes_" + section + "_" + std::to_string(::getpid()));
  int tried = 0, accepted = 0;
  for (const auto& [key, integer] : numericKeys()) {
    const bool top_level = key.find('.') == std::string::npos;
    if (section == "top" ? !top_level : key.rfind(section + ".", 0) != 0) continue;
    if (key == "mission_s") continue;  // Set to 2 s for every run below.
    const std::vector<std::string> values =
        integer ? std::vector<std::string>{"2147483647", "-2147483648", "0"}
                : std::vector<std::string>{"1e300", "-1e300", "1e-300", "0"};
    for (const std::string& value : values) {
      ++tried;
      scenarios::SweepSpec spec;
      spec.source_path = "extremes";
      spec.mission_minutes = 2.0 / 60.0;
      scenarios::Scenario sc;
      try {
        scenarios::addSetOverrides({key + "=" + value}, "--set", &spec);
        sc = scenarios::loadScenarioForSweep(kScenario, spec);
      } catch (const InputError&) {
        continue;  // Refused: what the validator is for.
      }
      ++accepted;
      // Named before it runs: a sanitizer that stops the process shows which value it was.
      std::fprintf(stderr, "extremes: %s = %s\n", key.c_str(), value.c_str());
      const std::string trial_dir = (dir / std::to_string(tried)).string();
      TrialResult r;
      try {
        r = Trial(sc, plannerFor(key), 1).run(trial_dir);
      } catch (const std::exception& e) {
        ADD_FAILURE() << key << " = " << value << " validated, then the set-up threw: " << e.what();
        continue;
      }
      EXPECT_NE(r.status, TrialStatus::kFailed)
          << key << " = " << value << " validated, then the trial failed: " << r.message;
      if (r.status == TrialStatus::kCompleted) {
        EXPECT_NEAR(r.sim_time_s, sc.mission_s, 0.011)
            << key << " = " << value << ": completed after " << r.sim_time_s << " of "
            << sc.mission_s << " s";
      }
      fs::remove_all(trial_dir);
    }
  }
  fs::remove_all(dir);
  EXPECT_GT(tried, 0) << "no numeric key in section " << section;
  RecordProperty("tried", tried);
  RecordProperty("accepted", accepted);
}

INSTANTIATE_TEST_SUITE_P(Sections, ConfigExtremes,
                         testing::Values("top", "world", "camera", "depth_noise", "renderer",
                                         "vehicle", "detector", "mapper", "planner"),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace ooe::runner
