#include "ooe/common/params.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ooe/common/config.h"

namespace ooe {

namespace {

bool validKey(const std::string& name) {
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

constexpr const char* kTypeNames[] = {"double", "int", "bool", "string", "list of numbers"};

}  // namespace

Params& Params::add(Param p) {
  if (!validKey(p.name)) {
    throw std::invalid_argument("parameter name '" + p.name +
                                "': use lower case letters, digits and _, starting with a letter");
  }
  if (has(p.name)) throw std::invalid_argument("parameter '" + p.name + "' is declared twice");
  if (!(p.min <= p.max)) throw std::invalid_argument("parameter '" + p.name + "': min > max");
  params_.push_back(std::move(p));
  return *this;
}

Params& Params::addDouble(const std::string& name, double value, const std::string& comment,
                          double min, double max) {
  return add(Param{name, comment, value, min, max, 0});
}

Params& Params::addInt(const std::string& name, int value, const std::string& comment, int min,
                       int max) {
  return add(Param{name, comment, value, static_cast<double>(min), static_cast<double>(max), 0});
}

Params& Params::addBool(const std::string& name, bool value, const std::string& comment) {
  return add(Param{name, comment, value});
}

Params& Params::addString(const std::string& name, const std::string& value,
                          const std::string& comment) {
  return add(Param{name, comment, value});
}

Params& Params::addDoubles(const std::string& name, const std::vector<double>& value,
                           const std::string& comment, size_t size) {
  Param p{name, comment, value};
  p.size = size;
  return add(std::move(p));
}

Params& Params::addCheck(Check check) {
  checks_.push_back(std::move(check));
  return *this;
}

const Params::Param& Params::find(const std::string& name, size_t type_index) const {
  for (const Param& p : params_) {
    if (p.name != name) continue;
    if (p.value.index() != type_index) {
      throw std::logic_error("parameter '" + name + "' is a " + kTypeNames[p.value.index()] +
                             ", not a " + kTypeNames[type_index]);
    }
    return p;
  }
  throw std::logic_error("parameter '" + name + "' is not declared");
}

double Params::getDouble(const std::string& name) const {
  return std::get<double>(find(name, 0).value);
}
int Params::getInt(const std::string& name) const { return std::get<int>(find(name, 1).value); }
bool Params::getBool(const std::string& name) const { return std::get<bool>(find(name, 2).value); }
const std::string& Params::getString(const std::string& name) const {
  return std::get<std::string>(find(name, 3).value);
}
const std::vector<double>& Params::getDoubles(const std::string& name) const {
  return std::get<std::vector<double>>(find(name, 4).value);
}

void Params::set(const std::string& name, Value value) {
  Param& p = const_cast<Param&>(find(name, value.index()));
  p.value = std::move(value);
}

bool Params::has(const std::string& name) const {
  return std::any_of(params_.begin(), params_.end(),
                     [&](const Param& p) { return p.name == name; });
}

std::vector<std::string> Params::names() const {
  std::vector<std::string> out;
  for (const Param& p : params_) out.push_back(p.name);
  return out;
}

bool Params::isValid(std::string* why) const {
  for (const Param& p : params_) {
    const std::string range = "[" + number(p.min) + ", " + number(p.max) + "]";
    if (const double* d = std::get_if<double>(&p.value)) {
      if (!std::isfinite(*d)) return invalid(why, p.name, "must be finite");
      if (!(*d >= p.min && *d <= p.max)) return invalid(why, p.name, "must be in " + range);
    } else if (const int* i = std::get_if<int>(&p.value)) {
      if (!(*i >= p.min && *i <= p.max)) return invalid(why, p.name, "must be in " + range);
    } else if (const auto* v = std::get_if<std::vector<double>>(&p.value)) {
      if (p.size > 0 && v->size() != p.size)
        return invalid(why, p.name, "must be " + std::to_string(p.size) + " numbers");
      for (double x : *v)
        if (!std::isfinite(x)) return invalid(why, p.name, "numbers must be finite");
    }
  }
  for (const Check& check : checks_) {
    std::string inner;
    if (!check(*this, &inner)) {
      if (why != nullptr) *why = inner;
      return false;
    }
  }
  return true;
}

bool sectionsValid(const ParamSections& sections, std::string* why) {
  for (const auto& [name, params] : sections) {
    std::string inner;
    if (!params.isValid(&inner)) return invalidNested(why, name, inner);
  }
  return true;
}

void checkComponentName(const std::string& kind, const std::string& name,
                        const std::vector<std::string>& taken) {
  if (!validKey(name)) {
    throw std::invalid_argument(kind + " name '" + name +
                                "': use lower case letters, digits and _, starting with a letter");
  }
  if (std::find(taken.begin(), taken.end(), name) != taken.end()) {
    throw std::invalid_argument(kind + " name '" + name +
                                "' is a key of its config section already");
  }
}

}  // namespace ooe
