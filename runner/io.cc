#include "ooe/runner/io.h"

#include <string>

#include "ooe/common/status.h"

namespace ooe::runner {

void writeJsonAtomic(const std::string& path, const Json& json) {
  writeFileAtomic(path, json.dump(2) + "\n");
}

Json readJson(const std::string& path) {
  const std::string text = readFile(path);
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": malformed JSON: " + e.what());
  }
}

}  // namespace ooe::runner
