#pragma once
// Results-file helpers: atomic writes (temp file in the same folder + fsync + rename, so a reader
// or a resumed sweep never sees half a file), whole-file reads, and the JSON style of docs/
// results-format.md (nlohmann::ordered_json, 2-space indent, keys in insertion order).

#include <nlohmann/json.hpp>
#include <string>

#include "ooe/common/files.h"

namespace ooe::runner {

using Json = nlohmann::ordered_json;

// writeFileAtomic and readFile (common/files.h).
using ::ooe::readFile;
using ::ooe::writeFileAtomic;
// Json::dump(2) plus a trailing newline, written atomically.
void writeJsonAtomic(const std::string& path, const Json& json);
// Parses a JSON file; throws InputError naming the file for a missing or malformed file.
Json readJson(const std::string& path);

}  // namespace ooe::runner
