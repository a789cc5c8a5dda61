#include "ooe/analysis/io.h"

#include <charconv>
#include <cstdio>

namespace ooe::analysis {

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
