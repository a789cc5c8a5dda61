#pragma once
// Small file helpers for analysis outputs: atomic writes (temp file + rename), CSV and number
// formatting.

#include <string>
#include <vector>

namespace ooe::analysis {

// Writes content to path via path + ".tmp.<pid>" and rename(); creates parent folders. Throws
// std::runtime_error on failure (an I/O failure, not bad input).
void writeFileAtomic(const std::string& path, const std::string& content);

// Reads a whole file; throws InputError naming the file if it cannot be read.
std::string readFile(const std::string& path);

// Shortest decimal text that reads back to exactly the same double ("0.1", "900", "123.4").
std::string formatDouble(double v);

// CSV field: quoted (RFC 4180) when it holds a comma, quote or newline.
std::string csvField(const std::string& s);

// Prints the first `max_shown` warnings to stderr as "<who>: warning: ...", then how many more.
void printWarnings(const std::string& who, const std::vector<std::string>& warnings,
                   size_t max_shown = 5);

}  // namespace ooe::analysis
