#pragma once
// The one registry of named components, used for planners, detectors and world sources: the
// built-ins are entered when the registry is first used (a function-local static; registrars in
// a static library can be dropped by the linker), components of one's own by name at run time
// (a plugin, a program of one's own), each with its own parameter section (common/params.h).
// Thread-safe.

#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ooe/common/params.h"

namespace ooe {

template <class Value>
class ComponentRegistry {
 public:
  struct Entry {
    Value value;    // What builds the component (a factory; with a preset for planners).
    Params params;  // Its own section (a built-in planner's: paramsOf() of its Config struct;
                    // built-in detectors and world sources have theirs in DetectorConfig and
                    // WorldSpec, and none here: their registrations check those).
  };

  explicit ComponentRegistry(const std::function<void(ComponentRegistry*)>& builtins) {
    builtins(this);
  }

  // Enters (or replaces) `name`.
  void add(const std::string& name, Value value, Params params = {}) {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_[name] = Entry{std::move(value), std::move(params)};
  }
  std::optional<Entry> find(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(name);
    if (it == entries_.end()) return std::nullopt;
    return it->second;
  }
  // In name order.
  std::vector<std::string> names() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const auto& [name, e] : entries_) out.push_back(name);
    return out;
  }
  // "a, b, c": for messages naming what is known.
  std::string joinedNames() const {
    std::string out;
    for (const std::string& n : names()) out += (out.empty() ? "" : ", ") + n;
    return out;
  }
  // The sections of the entries with parameters of their own, with their defaults.
  ParamSections paramSections() const {
    std::lock_guard<std::mutex> lock(mutex_);
    ParamSections out;
    for (const auto& [name, e] : entries_)
      if (!e.params.empty()) out.emplace(name, e.params);
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace ooe
