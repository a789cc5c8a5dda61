#include "ooe/common/numbers.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace ooe {

namespace {

bool fail(std::string* why, const std::string& message) {
  if (why != nullptr) *why = message;
  return false;
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

// The shortest text that reads back as x (2147483648, 20.5, 1e+300).
std::string shortest(double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, res.ptr);
}

// from_chars over the whole text, after an optional '+' (which from_chars does not take).
template <class T>
bool parseWhole(std::string_view text, T* out, const char* type, std::string* why) {
  std::string_view body = text;
  if (body.size() > 1 && body[0] == '+' && body[1] != '+' && body[1] != '-') body.remove_prefix(1);
  T value{};
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
  if (ec == std::errc::result_out_of_range)
    return fail(why, quoted(text) + " is out of range for " + type);
  if (ec != std::errc() || ptr != body.data() + body.size())
    return fail(why, quoted(text) + " is not " +
                         (std::numeric_limits<T>::is_integer ? "an integer" : "a number"));
  *out = value;
  return true;
}

template <class T>
bool checkedInteger(double x, T* out, const char* type, std::string* why) {
  if (!std::isfinite(x)) return fail(why, shortest(x) + " is not finite");
  if (x != std::floor(x)) return fail(why, shortest(x) + " is not a whole number");
  // Both bounds are exact doubles (a power of two and its negation, or 0).
  constexpr double lo = static_cast<double>(std::numeric_limits<T>::min());
  constexpr double hi_exclusive =
      2.0 * (static_cast<double>(std::numeric_limits<T>::max() / 2) + 1);
  if (!(x >= lo && x < hi_exclusive))
    return fail(why, shortest(x) + " is out of range for " + type);
  *out = static_cast<T>(x);
  return true;
}

}  // namespace

bool parseNumber(std::string_view text, double* out, std::string* why) {
  double x = 0;
  if (!parseWhole(text, &x, "a double", why)) return false;
  if (!std::isfinite(x)) return fail(why, quoted(text) + " is not finite");
  *out = x;
  return true;
}

bool parseNumber(std::string_view text, int* out, std::string* why) {
  return parseWhole(text, out, "a 32-bit integer", why);
}

bool parseNumber(std::string_view text, int64_t* out, std::string* why) {
  return parseWhole(text, out, "a 64-bit integer", why);
}

bool parseNumber(std::string_view text, uint64_t* out, std::string* why) {
  if (!text.empty() && text.front() == '-') return fail(why, quoted(text) + " is negative");
  return parseWhole(text, out, "an unsigned 64-bit integer", why);
}

bool checkedNumber(double x, double* out, std::string* why) {
  if (!std::isfinite(x)) return fail(why, shortest(x) + " is not finite");
  *out = x;
  return true;
}

bool checkedNumber(double x, int* out, std::string* why) {
  return checkedInteger(x, out, "a 32-bit integer", why);
}

bool checkedNumber(double x, int64_t* out, std::string* why) {
  return checkedInteger(x, out, "a 64-bit integer", why);
}

bool numberInRange(double x, double lo, double hi, std::string* why) {
  if (std::isfinite(x) && x >= lo && x <= hi) return true;
  return fail(why, "must be in [" + shortest(lo) + ", " + shortest(hi) + "], got " + shortest(x));
}

}  // namespace ooe
