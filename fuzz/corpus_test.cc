// The fuzz harnesses over their seed corpus and every past finding (fuzz/corpus/<harness>/), in
// the normal build: a reader that breaks its contract on one of them aborts this test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ooe/fuzz/harnesses.h"

namespace ooe::fuzz {
namespace {

namespace fs = std::filesystem;

int replay(const std::string& harness, int (*fn)(const uint8_t*, size_t)) {
  const fs::path dir = fs::path(OOE_SOURCE_DIR) / "fuzz" / "corpus" / harness;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    SCOPED_TRACE(e.path().string());
    EXPECT_EQ(fn(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
    ++n;
  }
  return n;
}

TEST(FuzzCorpus, Scenario) { EXPECT_GE(replay("scenario", fuzzScenario), 3); }
TEST(FuzzCorpus, Sweep) { EXPECT_GE(replay("sweep", fuzzSweep), 2); }
TEST(FuzzCorpus, TrialJson) { EXPECT_GE(replay("trial_json", fuzzTrialJson), 2); }
TEST(FuzzCorpus, Checkpoint) { EXPECT_GE(replay("checkpoint", fuzzCheckpoint), 2); }
TEST(FuzzCorpus, CheckpointPayload) {
  EXPECT_GE(replay("checkpoint_payload", fuzzCheckpointPayload), 2);
}

}  // namespace
}  // namespace ooe::fuzz
