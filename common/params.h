#pragma once
// Parameters a component declares at run time: the configuration section of a planner, detector
// or world source that is registered by name (a built-in planner's, made from its Config struct
// by paramsOf(); a plugin's; one in a user's own program). A Params follows the Config protocol of
// common/config.h (visit() and isValid()), so the scenario reader, `ooe validate`'s printout and
// trial.json treat it like any other section: every key with its default and comment, unknown keys
// are errors naming file, line and key, a value out of its declared range is an error naming the
// field.
//
//   ooe::Params p;
//   p.addDouble("hop_radius_m", 1.5, "largest hop [m]", 0.1, 10.0)
//       .addInt("samples", 200, "random points tried per step", 1, 100000);
//   ...
//   const double r = p.getDouble("hop_radius_m");

#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace ooe {

class Params {
 public:
  // The value types of the Config protocol that a parameter may have.
  using Value = std::variant<double, int, bool, std::string, std::vector<double>>;
  // A check over several values: returns false and sets *why to "<field>: <message>".
  using Check = std::function<bool(const Params&, std::string*)>;

  // Declarations. `name` is a YAML key (lower case letters, digits and _, with the unit in it:
  // `radius_m`); a bad or repeated name throws std::invalid_argument. Values outside [min, max]
  // (finite numbers only) make isValid() false.
  Params& addDouble(const std::string& name, double value, const std::string& comment,
                    double min = -std::numeric_limits<double>::max(),
                    double max = std::numeric_limits<double>::max());
  Params& addInt(const std::string& name, int value, const std::string& comment,
                 int min = std::numeric_limits<int>::min(),
                 int max = std::numeric_limits<int>::max());
  Params& addBool(const std::string& name, bool value, const std::string& comment);
  Params& addString(const std::string& name, const std::string& value, const std::string& comment);
  // `size` > 0: the list must have exactly that many numbers.
  Params& addDoubles(const std::string& name, const std::vector<double>& value,
                     const std::string& comment, size_t size = 0);
  Params& addCheck(Check check);

  // Values. Asking for an undeclared name or another type is a bug of the caller:
  // std::logic_error naming the parameter.
  double getDouble(const std::string& name) const;
  int getInt(const std::string& name) const;
  bool getBool(const std::string& name) const;
  const std::string& getString(const std::string& name) const;
  const std::vector<double>& getDoubles(const std::string& name) const;
  // For presets and tests; the same type as declared.
  void set(const std::string& name, Value value);

  bool has(const std::string& name) const;
  bool empty() const { return params_.empty(); }
  std::vector<std::string> names() const;

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    for (Param& p : params_) {
      std::visit([&](auto& x) { v(p.name.c_str(), x, p.comment.c_str()); }, p.value);
    }
  }

 private:
  struct Param {
    std::string name;
    std::string comment;
    Value value;
    double min = -std::numeric_limits<double>::max();
    double max = std::numeric_limits<double>::max();
    size_t size = 0;
  };
  Params& add(Param p);
  const Param& find(const std::string& name, size_t type_index) const;

  std::vector<Param> params_;
  std::vector<Check> checks_;
};

// A Config struct (common/config.h) as a Params and back: its fields with their names, defaults
// and comments from its visit(), its isValid() as the check. A component with a Config struct
// registers paramsOf(Config{}) as its section and reads configFrom<Config>(section): one
// declaration, the struct's, typed in the code and a section like any other in the registry.
template <class C>
Params paramsOf(C defaults);
template <class C>
C configFrom(const Params& params);

namespace params_detail {
struct Declare {
  Params* p;
  void operator()(const char* n, double& f, const char* c) { p->addDouble(n, f, c); }
  void operator()(const char* n, int& f, const char* c) { p->addInt(n, f, c); }
  void operator()(const char* n, bool& f, const char* c) { p->addBool(n, f, c); }
  void operator()(const char* n, std::string& f, const char* c) { p->addString(n, f, c); }
  void operator()(const char* n, std::vector<double>& f, const char* c) { p->addDoubles(n, f, c); }
};
struct Read {
  const Params* p;
  void operator()(const char* n, double& f, const char*) { f = p->getDouble(n); }
  void operator()(const char* n, int& f, const char*) { f = p->getInt(n); }
  void operator()(const char* n, bool& f, const char*) { f = p->getBool(n); }
  void operator()(const char* n, std::string& f, const char*) { f = p->getString(n); }
  void operator()(const char* n, std::vector<double>& f, const char*) { f = p->getDoubles(n); }
};
}  // namespace params_detail

template <class C>
Params paramsOf(C defaults) {
  Params p;
  params_detail::Declare d{&p};
  defaults.visit(d);
  p.addCheck([](const Params& q, std::string* why) { return configFrom<C>(q).isValid(why); });
  return p;
}

template <class C>
C configFrom(const Params& params) {
  C c;
  params_detail::Read r{&params};
  c.visit(r);
  return c;
}

// The parameter sections of registered components of one kind, by component name.
using ParamSections = std::map<std::string, Params>;

// Visits each section as v.section(name, params), in name order (for a Config's visit()).
template <class V>
void visitSections(V& v, ParamSections& sections) {
  for (auto& [name, params] : sections) v.section(name.c_str(), params);
}

// The first invalid section's message, prefixed with its name ("random_hop.samples: ...").
bool sectionsValid(const ParamSections& sections, std::string* why);

// Throws std::invalid_argument unless `name` is a registrable component name: non-empty, lower
// case letters, digits and _ only, and not one of `taken` (keys of the config it extends).
void checkComponentName(const std::string& kind, const std::string& name,
                        const std::vector<std::string>& taken);

}  // namespace ooe
