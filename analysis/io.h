#pragma once
// Small file helpers for analysis outputs: atomic writes and reads (common/files.h), CSV and
// number formatting.

#include <string>
#include <vector>

#include "ooe/common/files.h"

namespace ooe::analysis {

// writeFileAtomic (temp file, fsync, rename) and readFile (common/files.h).
using ::ooe::readFile;
using ::ooe::writeFileAtomic;

// Shortest decimal text that reads back to exactly the same double ("0.1", "900", "123.4").
std::string formatDouble(double v);

// CSV field: quoted (RFC 4180) when it holds a comma, quote or newline.
std::string csvField(const std::string& s);

// Prints the first `max_shown` warnings to stderr as "<who>: warning: ...", then how many more.
void printWarnings(const std::string& who, const std::vector<std::string>& warnings,
                   size_t max_shown = 5);

}  // namespace ooe::analysis
