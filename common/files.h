#pragma once
// Whole-file reads and atomic writes, the one way every module writes its results; the
// process's peak memory, as results and benchmarks report it.

#include <string>

namespace ooe {

// Writes `content` to `path` atomically: a temp file beside it (".tmp.<pid>"), fsync, rename, so
// a reader or a resumed sweep never sees half a file. Creates the parent folder. Throws
// OutputError naming the path and the reason.
void writeFileAtomic(const std::string& path, const std::string& content);
// A whole file; throws InputError naming the file when it cannot be read.
std::string readFile(const std::string& path);
// This process's peak resident set size (VmHWM of /proc/self/status) [MiB]; 0 where unknown.
double peakRssMiB();

}  // namespace ooe
