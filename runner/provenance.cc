#include "ooe/runner/provenance.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>

#include "ooe/runner/plugin.h"
#include "ooe_version.h"

namespace ooe::runner {

namespace {

// FNV-1a (64 bit) of a file's bytes, as 16 hex digits ("" when it cannot be read): which version of
// a Python file ran, without a cryptographic hash's dependency.
std::string fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  uint64_t h = 1469598103934665603ULL;
  char buf[4096];
  while (in.read(buf, sizeof(buf)) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ULL;
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace

nlohmann::ordered_json provenanceJson(const Provenance& p) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["version"] = p.version;
  j["git_hash"] = p.git_hash;
  j["host"] = p.host;
  j["cpu"] = p.cpu;
  j["date_utc"] = p.date_utc;
  // The plugins that may have run (the components they add are named in the config).
  const std::vector<LoadedPlugin> loaded = loadedPlugins();
  if (!loaded.empty()) {
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    for (const LoadedPlugin& l : loaded)
      arr.push_back({{"path", l.path}, {"version", l.version}, {"git_hash", l.git_hash}});
    j["plugins"] = arr;
  }
  // Python files that registered planners (a sweep's `python:`), with their contents' hash.
  const std::vector<std::string> python = loadedPythonFiles();
  if (!python.empty()) {
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    for (const std::string& f : python) arr.push_back({{"path", f}, {"fnv1a64", fileHash(f)}});
    j["python"] = arr;
  }
  return j;
}

Provenance currentProvenance() {
  Provenance p;
  p.version = OOE_VERSION;
  p.git_hash = OOE_GIT_HASH;
  char host[256] = {0};
  if (gethostname(host, sizeof(host) - 1) == 0) p.host = host;
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) p.cpu = line.substr(colon + 2);
      break;
    }
  }
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  p.date_utc = buf;
  return p;
}

}  // namespace ooe::runner
