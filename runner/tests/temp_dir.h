#pragma once
// A temporary folder for a test, removed with everything in it when the test ends.

#include <stdlib.h>

#include <filesystem>
#include <string>

namespace ooe::runner::testutil {

class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "ooe_test") {
    std::string tmpl = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& sub) const { return path_ + "/" + sub; }
  const std::string& str() const { return path_; }

 private:
  std::string path_;
};

}  // namespace ooe::runner::testutil
