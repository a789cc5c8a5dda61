#include "ooe/analysis/io.h"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ooe/common/status.h"

namespace ooe::analysis {

namespace fs = std::filesystem;

void writeFileAtomic(const std::string& path, const std::string& content) {
  const fs::path target(path);
  if (target.has_parent_path()) createDirectories(target.parent_path().string());
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError("cannot write " + tmp);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw OutputError("cannot write " + tmp + " (disk full?)");
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp);
    throw OutputError("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string formatDouble(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void printWarnings(const std::string& who, const std::vector<std::string>& warnings,
                   size_t max_shown) {
  for (size_t i = 0; i < warnings.size() && i < max_shown; ++i) {
    std::fprintf(stderr, "%s: warning: %s\n", who.c_str(), warnings[i].c_str());
  }
  if (warnings.size() > max_shown) {
    std::fprintf(stderr, "%s: warning: ... and %zu more like these\n", who.c_str(),
                 warnings.size() - max_shown);
  }
}

}  // namespace ooe::analysis
