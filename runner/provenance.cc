#include "ooe/runner/provenance.h"

#include <unistd.h>

#include <ctime>
#include <fstream>

#include "ooe/runner/plugin.h"
#include "ooe_version.h"

namespace ooe::runner {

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
