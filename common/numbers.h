#pragma once
// Checked numbers: every number ooe reads (YAML, JSON, CSV, command-line flags, binary files) goes
// through these before it is used, so a value that is not finite, not whole where an integer is
// expected, or beyond its type's range is an error with a message, never undefined behaviour or a
// silent wrap. The documented range of each key is then its Config's isValid() (or the reader's
// own bound, e.g. a count against the bytes present).

#include <cstdint>
#include <string>
#include <string_view>

namespace ooe {

// The whole of `text` as a number: an optional sign and decimal digits (integers), or a decimal
// or exponent form (doubles); no spaces, no trailing characters, no hex. A double must be finite
// and representable (1e400 and 1e-400 are out of range; inf and nan are not finite). On failure,
// *why (when given) says which ("'abc' is not a number", "'1e400' is out of range for a double",
// "'inf' is not finite", "'3000000000' is out of range for a 32-bit integer").
bool parseNumber(std::string_view text, double* out, std::string* why);
bool parseNumber(std::string_view text, int* out, std::string* why);
bool parseNumber(std::string_view text, int64_t* out, std::string* why);
bool parseNumber(std::string_view text, uint64_t* out, std::string* why);

// A number already decoded (a JSON number, a binary field) as the type it is used as: finite, and
// for an integer whole and within range (a double is range-checked before it is converted).
bool checkedNumber(double x, double* out, std::string* why);
bool checkedNumber(double x, int* out, std::string* why);
bool checkedNumber(double x, int64_t* out, std::string* why);

// Finite and within [lo, hi]; *why: "must be in [lo, hi], got x".
bool numberInRange(double x, double lo, double hi, std::string* why);

}  // namespace ooe
