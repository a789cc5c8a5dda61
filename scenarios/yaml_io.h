#pragma once
// YAML reader and writer over the Config visit() protocol (common/config.h). scenarios/ is the only
// YAML reader in ooe. The reader rejects unknown keys, wrong types and non-finite numbers with
// "FILE:LINE: key.path: message", then calls each Config's isValid() (when it has one).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace ooe::scenarios::yamlio {

// Collects every error of one file, so a user sees them all at once.
struct ErrorSink {
  std::string file;
  std::vector<std::string> errors;
  // Mark lines are 0-based in yaml-cpp; messages use 1-based lines (line < 0: unknown).
  void add(int line0, const std::string& key, const std::string& message);
  std::string joined() const;
};

// 0-based line of `key` in map `node`, else of the node itself, else -1.
int lineOfKey(const YAML::Node& node, const std::string& key);
std::string joinKey(const std::string& prefix, const std::string& name);

bool parseScalar(const YAML::Node& n, double* out, std::string* err);
bool parseScalar(const YAML::Node& n, int* out, std::string* err);
bool parseScalar(const YAML::Node& n, uint64_t* out, std::string* err);
bool parseScalar(const YAML::Node& n, bool* out, std::string* err);
bool parseScalar(const YAML::Node& n, std::string* out, std::string* err);
bool parseScalar(const YAML::Node& n, std::vector<double>* out, std::string* err);
bool parseScalar(const YAML::Node& n, std::vector<std::vector<double>>* out, std::string* err);
bool parseScalar(const YAML::Node& n, std::vector<std::string>* out, std::string* err);

template <class C>
void readConfig(const YAML::Node& node, const std::string& prefix, C* config, ErrorSink* sink);

class Reader {
 public:
  Reader(const YAML::Node& node, std::string prefix, ErrorSink* sink)
      : node_(node), prefix_(std::move(prefix)), sink_(sink) {}

  template <class T>
  void operator()(const char* name, T& field, const char* /*comment*/) {
    seen_.push_back(name);
    const YAML::Node child = get(name);
    if (!child.IsDefined()) return;
    std::string err;
    if (!parseScalar(child, &field, &err))
      sink_->add(line(child, name), joinKey(prefix_, name), err);
  }

  template <class C>
  void section(const char* name, C& sub) {
    seen_.push_back(name);
    const YAML::Node child = get(name);
    if (!child.IsDefined()) {
      readConfig(YAML::Node(), joinKey(prefix_, name), &sub, sink_);  // Validates the defaults.
      return;
    }
    readConfig(child, joinKey(prefix_, name), &sub, sink_);
  }

  template <class C>
  void list(const char* name, std::vector<C>& items) {
    seen_.push_back(name);
    const YAML::Node child = get(name);
    if (!child.IsDefined()) {
      for (size_t i = 0; i < items.size(); ++i) {
        readConfig(YAML::Node(), joinKey(prefix_, name) + "[" + std::to_string(i) + "]", &items[i],
                   sink_);
      }
      return;
    }
    if (child.IsNull()) {
      items.clear();
      return;
    }
    if (!child.IsSequence()) {
      sink_->add(line(child, name), joinKey(prefix_, name), "expected a list");
      return;
    }
    items.clear();
    for (size_t i = 0; i < child.size(); ++i) {
      C item{};
      readConfig(child[i], joinKey(prefix_, name) + "[" + std::to_string(i) + "]", &item, sink_);
      items.push_back(std::move(item));
    }
  }

  // Reports every key of the mapping that visit() did not list.
  void rejectUnknownKeys() const;

 private:
  YAML::Node get(const char* name) const {
    if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& n = node_;
    const YAML::Node child = static_cast<const YAML::Node&>(n)[name];
    return child;
  }
  int line(const YAML::Node& child, const char* name) const {
    if (child.Mark().line >= 0) return child.Mark().line;
    return lineOfKey(node_, name);
  }

  YAML::Node node_;
  std::string prefix_;
  ErrorSink* sink_;
  std::vector<std::string> seen_;
};

template <class C>
void readConfig(const YAML::Node& node, const std::string& prefix, C* config, ErrorSink* sink) {
  if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
    sink->add(node.Mark().line, prefix, "expected a mapping of keys");
    return;
  }
  const size_t before = sink->errors.size();
  Reader reader(node, prefix, sink);
  config->visit(reader);
  reader.rejectUnknownKeys();
  if constexpr (requires(const C& c, std::string* w) { c.isValid(w); }) {
    // Only when the fields parsed and no nested config failed (its parent would repeat it).
    if (sink->errors.size() == before) {
      std::string why;
      if (!config->isValid(&why)) {
        const std::string field = why.substr(0, why.find_first_of(".:["));
        const int line0 = node.IsMap() ? lineOfKey(node, field) : -1;
        const std::string where = prefix.empty() ? why : prefix + "." + why;
        sink->add(line0, "", where);
      }
    }
  }
}

// Writes every field with its value and the visit() comment, two-space indent.
class Writer {
 public:
  Writer(std::string* out, int indent) : out_(out), indent_(indent) {}

  template <class T>
  void operator()(const char* name, const T& field, const char* comment) {
    line(std::string(name) + ": " + format(field), comment);
  }
  template <class C>
  void section(const char* name, C& sub) {
    line(std::string(name) + ":", "");
    Writer child(out_, indent_ + 2);
    sub.visit(child);
  }
  template <class C>
  void list(const char* name, std::vector<C>& items) {
    if (items.empty()) {
      line(std::string(name) + ": []", "");
      return;
    }
    line(std::string(name) + ":", "");
    for (auto& item : items) {
      Writer child(out_, indent_ + 4);
      child.dash_ = true;
      item.visit(child);
    }
  }

  static std::string format(double x);
  static std::string format(int x) { return std::to_string(x); }
  static std::string format(uint64_t x) { return std::to_string(x); }
  static std::string format(bool x) { return x ? "true" : "false"; }
  static std::string format(const std::string& s);
  static std::string format(const std::vector<double>& v);
  static std::string format(const std::vector<std::vector<double>>& v);
  static std::string format(const std::vector<std::string>& v);

 private:
  void line(const std::string& text, const std::string& comment);

  std::string* out_;
  int indent_;
  bool dash_ = false;  // Next line starts a list item ("- ").
};

template <class C>
std::string writeConfig(C& config) {
  std::string out;
  Writer w(&out, 0);
  config.visit(w);
  return out;
}

}  // namespace ooe::scenarios::yamlio
