#pragma once
// Any Config struct (common/config.h visit() protocol) as JSON with the same keys as its YAML, for
// the `config` section of trial.json. Serialisation only: parsing stays in scenarios/.

#include <string>
#include <vector>

#include "ooe/runner/io.h"

namespace ooe::runner {

class JsonConfigWriter {
 public:
  explicit JsonConfigWriter(Json* out) : out_(out) {}

  template <class T>
  void operator()(const char* name, T& field, const char* /*comment*/) {
    (*out_)[name] = field;
  }
  template <class C>
  void section(const char* name, C& sub) {
    (*out_)[name] = toJson(sub);
  }
  template <class C>
  void list(const char* name, std::vector<C>& items) {
    Json arr = Json::array();
    for (auto& item : items) arr.push_back(toJson(item));
    (*out_)[name] = arr;
  }

  template <class C>
  static Json toJson(const C& config) {
    C copy = config;  // visit() is non-const by protocol.
    Json j = Json::object();
    JsonConfigWriter w(&j);
    copy.visit(w);
    return j;
  }

 private:
  Json* out_;
};

template <class C>
Json configToJson(const C& config) {
  return JsonConfigWriter::toJson(config);
}

}  // namespace ooe::runner
