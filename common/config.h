#pragma once
// Conventions every Config struct in ooe follows (see DEVELOPERS.md "Style"):
//  - defaults in the declaration, units in field names, one comment per field;
//  - `bool isValid(std::string* why) const` whose message names the broken field;
//  - `template <class V> void visit(V& v)` listing every field as v("name", field, "comment"), and
//    nested configs as v.section("name", sub). Core modules never parse files: scenarios/ walks
//    this list to read YAML, and to print the resolved scenario.
// Helpers for isValid():

#include <iomanip>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace ooe {

// Sets *why (when given) to "<field>: <message>" and returns false, for one-line isValid checks:
//   if (range_m <= 0) return invalid(why, "range_m", "must be > 0");
inline bool invalid(std::string* why, const std::string& field, const std::string& message) {
  if (why != nullptr) *why = field + ": " + message;
  return false;
}

// Prefixes a nested config's message with its section name ("camera.range_m: must be > 0").
inline bool invalidNested(std::string* why, const std::string& section, const std::string& inner) {
  if (why != nullptr) *why = section + "." + inner;
  return false;
}

// The top-level keys of a Config (its visit() names, sections and lists included).
struct ConfigKeyCollector {
  std::vector<std::string> keys;
  template <class T>
  void operator()(const char* name, T& /*field*/, const char* /*comment*/) {
    keys.push_back(name);
  }
  template <class C>
  void section(const char* name, C& /*sub*/) {
    keys.push_back(name);
  }
  template <class C>
  void list(const char* name, std::vector<C>& /*items*/) {
    keys.push_back(name);
  }
};
template <class C>
std::vector<std::string> configKeys(C config) {
  ConfigKeyCollector k;
  config.visit(k);
  return k.keys;
}

// The values of a Config as text, every field at full precision (name=value, sections and lists
// nested): two configs are the same when their texts are (sameConfig), e.g. a section left at its
// defaults.
class ConfigText {
 public:
  template <class T>
  void operator()(const char* name, T& field, const char* /*comment*/) {
    out_ << name << '=';
    put(field);
    out_ << ';';
  }
  template <class C>
  void section(const char* name, C& sub) {
    out_ << name << '{';
    sub.visit(*this);
    out_ << '}';
  }
  template <class C>
  void list(const char* name, std::vector<C>& items) {
    out_ << name << '[';
    for (C& item : items) section("", item);
    out_ << ']';
  }
  std::string str() const { return out_.str(); }

 private:
  template <class T>
  void put(const T& x) {
    if constexpr (std::is_floating_point_v<T>) {
      out_ << std::setprecision(17) << x;
    } else if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
      out_ << x;
    } else {
      out_ << '[';
      for (const auto& e : x) put(e), out_ << ',';
      out_ << ']';
    }
  }
  std::ostringstream out_;
};
template <class C>
bool sameConfig(C a, C b) {
  ConfigText ta, tb;
  a.visit(ta);
  b.visit(tb);
  return ta.str() == tb.str();
}

}  // namespace ooe

// The visitor protocol, implemented by scenarios/ (YAML read + resolved-YAML write):
//   v("name", field, "comment")   field: double, int, bool, uint64_t, std::string,
//                                  std::vector<double>, std::vector<std::string>
//   v.section("name", sub)         sub: a nested Config with its own visit()
//   v.list("name", vec)            vec: std::vector<Config>, each element with visit()
