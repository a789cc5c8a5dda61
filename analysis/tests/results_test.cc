// trial.json integers: checked for range before they are converted (a double beyond int's range
// converts with undefined behaviour), the error naming the file and the key.
#include "ooe/analysis/results.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "ooe/analysis/tests/fixtures.h"
#include "ooe/common/status.h"

namespace ooe::analysis {
namespace {

using nlohmann::json;

TEST(Results, IntegerKeysAreRangeCheckedBeforeConversion) {
  testing::TempDir dir("results_int");
  const json good = testing::trialJson("ours", 1, "completed", {30.0, 60.0});
  struct Case {
    std::string field, got;
    std::function<void(json&)> edit;
  };
  const std::vector<Case> cases = {
      {"found_min_voxels", "1e+300", [](json& j) { j["found_min_voxels"] = 1e300; }},
      {"found_min_voxels", "-1e+300", [](json& j) { j["found_min_voxels"] = -1e300; }},
      {"found_min_voxels", "3e+09", [](json& j) { j["found_min_voxels"] = 3e9; }},
      {"found_min_voxels", "2147483648", [](json& j) { j["found_min_voxels"] = 2147483648LL; }},
      {"found_min_voxels", "18446744073709551615",
       [](json& j) { j["found_min_voxels"] = std::numeric_limits<uint64_t>::max(); }},
      {"found_min_voxels", "20.5", [](json& j) { j["found_min_voxels"] = 20.5; }},
      {"found_min_voxels", "got 0", [](json& j) { j["found_min_voxels"] = 0; }},
      {"found_min_voxels", "got -3", [](json& j) { j["found_min_voxels"] = -3; }},
      {"found_min_voxels", "must be an integer", [](json& j) { j["found_min_voxels"] = "20"; }},
      {"objects[1].class_id", "1e+300", [](json& j) { j["objects"][1]["class_id"] = 1e300; }},
      {"objects[0].class_id", "4294967296",
       [](json& j) { j["objects"][0]["class_id"] = 4294967296LL; }},
      {"objects[0].class_id", "got -1", [](json& j) { j["objects"][0]["class_id"] = -1; }},
  };
  for (const auto& c : cases) {
    json j = good;
    c.edit(j);
    const auto path = testing::writeTrial(dir.path(), j) / "trial.json";
    try {
      readTrial(path.string());
      ADD_FAILURE() << c.field << " = " << c.got << ": accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path.string()), std::string::npos) << what;
      EXPECT_NE(what.find("'" + c.field + "'"), std::string::npos) << what;
      EXPECT_NE(what.find(c.got), std::string::npos) << what;
    }
  }
  // In range: an integer, or a whole number written as a double.
  for (const json& v : {json(1), json(20), json(20.0), json(std::numeric_limits<int>::max())}) {
    json j = good;
    j["found_min_voxels"] = v;
    j["objects"][1]["class_id"] = v;
    const TrialRecord t = readTrial((testing::writeTrial(dir.path(), j) / "trial.json").string());
    EXPECT_EQ(t.found_min_voxels, v.get<double>());
    EXPECT_EQ(t.objects[1].class_id, v.get<double>());
  }
  // A failed trial without the key reads the default.
  const json failed = testing::trialJson("ours", 2, "failed", {});
  EXPECT_EQ(
      readTrial((testing::writeTrial(dir.path(), failed) / "trial.json").string()).found_min_voxels,
      20);
}

}  // namespace
}  // namespace ooe::analysis
