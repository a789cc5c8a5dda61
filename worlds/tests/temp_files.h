#pragma once
// Files the scenario tests write: one folder per test process (ctest runs tests in parallel
// processes, which must not share files), removed with everything in it when the process ends.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ooe::worlds::testutil {

inline const std::filesystem::path& processTempDir() {
  struct Dir {
    std::filesystem::path path = std::filesystem::path(::testing::TempDir()) /
                                 ("ooe_scenarios_test_" + std::to_string(::getpid()));
    Dir() { std::filesystem::create_directories(path); }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

// Writes `text` to `name` in the process's folder; returns its path.
inline std::string writeTempFile(const std::string& name, const std::string& text) {
  const std::filesystem::path path = processTempDir() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

}  // namespace ooe::worlds::testutil
