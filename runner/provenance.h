#pragma once
// Provenance every results file carries: version (git hash), host, CPU, date.

#include <nlohmann/json.hpp>
#include <string>

namespace ooe::runner {

struct Provenance {
  std::string version;   // ooe version.
  std::string git_hash;  // Baked in at build time.
  std::string host;      // Hostname.
  std::string cpu;       // /proc/cpuinfo model name.
  std::string date_utc;  // ISO 8601, UTC, when the provenance was taken.
};

Provenance currentProvenance();
// The object every results file carries under "provenance": version, git_hash, host, cpu,
// date_utc, in that order.
nlohmann::ordered_json provenanceJson(const Provenance& p = currentProvenance());

}  // namespace ooe::runner
