#pragma once
// The readers under test take file paths (they report errors by file name): each input is written
// to one file of this process in a RAM-backed folder where there is one, then read back.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace ooe::fuzz {

inline std::string inputPath(const char* extension) {
  const std::filesystem::path shm("/dev/shm");
  std::error_code ec;
  const std::filesystem::path dir =
      std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path();
  return (dir / ("ooe_fuzz_" + std::to_string(::getpid()) + extension)).string();
}

// Writes the input to `path` (truncating); false if the file cannot be written.
inline bool writeInput(const std::string& path, const uint8_t* data, size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

}  // namespace ooe::fuzz
