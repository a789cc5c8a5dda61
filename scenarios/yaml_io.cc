#include "ooe/scenarios/yaml_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "ooe/common/numbers.h"

namespace ooe::scenarios::yamlio {

void ErrorSink::add(int line0, const std::string& key, const std::string& message) {
  std::string e = file;
  if (line0 >= 0) e += ":" + std::to_string(line0 + 1);
  e += ": ";
  if (!key.empty()) e += key + ": ";
  e += message;
  errors.push_back(e);
}

std::string ErrorSink::joined() const {
  std::string out;
  for (size_t i = 0; i < errors.size(); ++i) {
    if (i > 0) out += "\n";
    out += errors[i];
  }
  return out;
}

int lineOfKey(const YAML::Node& node, const std::string& key) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) return it->first.Mark().line;
    }
  }
  return node.IsDefined() ? node.Mark().line : -1;
}

std::string joinKey(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

namespace {

std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

// Numbers go through common/numbers.h (whole text, finite, within the type's range); YAML's own
// spellings of infinity and NaN (.inf, .nan) are named as not finite.
bool parseScalar(const YAML::Node& n, double* out, std::string* err) {
  if (!n.IsScalar()) {
    *err = "expected a number, got " + shown(n);
    return false;
  }
  std::string text = n.Scalar();
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool yaml_special = text == ".inf" || text == "-.inf" || text == "+.inf" || text == ".nan";
  std::string why;
  if (yaml_special ||
      (!parseNumber(n.Scalar(), out, &why) && why.find("not finite") != std::string::npos)) {
    *err = "must be a finite number, got " + shown(n);
    return false;
  }
  if (!why.empty()) {
    *err =
        why.find("out of range") != std::string::npos ? why : "expected a number, got " + shown(n);
    return false;
  }
  return true;
}

bool parseScalar(const YAML::Node& n, int* out, std::string* err) {
  std::string why;
  if (!n.IsScalar() || !parseNumber(n.Scalar(), out, &why)) {
    *err = why.find("out of range") != std::string::npos ? why
                                                         : "expected an integer, got " + shown(n);
    return false;
  }
  return true;
}

bool parseScalar(const YAML::Node& n, uint64_t* out, std::string* err) {
  std::string why;
  if (!n.IsScalar() || !parseNumber(n.Scalar(), out, &why)) {
    *err = why.find("out of range") != std::string::npos
               ? why
               : "expected a non-negative integer, got " + shown(n);
    return false;
  }
  return true;
}

bool parseScalar(const YAML::Node& n, bool* out, std::string* err) {
  bool x = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, x)) {
    *err = "expected true or false, got " + shown(n);
    return false;
  }
  *out = x;
  return true;
}

bool parseScalar(const YAML::Node& n, std::string* out, std::string* err) {
  if (n.IsNull()) {
    out->clear();
    return true;
  }
  if (!n.IsScalar()) {
    *err = "expected a string, got " + shown(n);
    return false;
  }
  *out = n.Scalar();
  return true;
}

bool parseScalar(const YAML::Node& n, std::vector<double>* out, std::string* err) {
  if (!n.IsSequence()) {
    *err = "expected a list of numbers, got " + shown(n);
    return false;
  }
  std::vector<double> v;
  for (size_t i = 0; i < n.size(); ++i) {
    double x = 0;
    if (!parseScalar(n[i], &x, err)) {
      *err = "element " + std::to_string(i) + ": " + *err;
      return false;
    }
    v.push_back(x);
  }
  *out = std::move(v);
  return true;
}

bool parseScalar(const YAML::Node& n, std::vector<std::vector<double>>* out, std::string* err) {
  if (!n.IsSequence()) {
    *err = "expected a list of lists of numbers, got " + shown(n);
    return false;
  }
  std::vector<std::vector<double>> v(n.size());
  for (size_t i = 0; i < n.size(); ++i) {
    if (!parseScalar(n[i], &v[i], err)) {
      *err = "element " + std::to_string(i) + ": " + *err;
      return false;
    }
  }
  *out = std::move(v);
  return true;
}

bool parseScalar(const YAML::Node& n, std::vector<std::string>* out, std::string* err) {
  if (!n.IsSequence()) {
    *err = "expected a list of strings, got " + shown(n);
    return false;
  }
  std::vector<std::string> v;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) {
      *err = "element " + std::to_string(i) + ": expected a string, got " + shown(n[i]);
      return false;
    }
    v.push_back(n[i].Scalar());
  }
  *out = std::move(v);
  return true;
}

void Reader::rejectUnknownKeys() const {
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
    if (std::find(seen_.begin(), seen_.end(), key) != seen_.end()) continue;
    std::string known;
    for (const auto& s : seen_) known += (known.empty() ? "" : ", ") + s;
    sink_->add(it->first.Mark().line, joinKey(prefix_, key), "unknown key (known: " + known + ")");
  }
}

std::string Writer::format(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);  // Shortest round-trip form.
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string Writer::format(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Writer::format(const std::vector<double>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format(v[i]);
  return out + "]";
}

std::string Writer::format(const std::vector<std::vector<double>>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format(v[i]);
  return out + "]";
}

std::string Writer::format(const std::vector<std::string>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format(v[i]);
  return out + "]";
}

void Writer::line(const std::string& text, const std::string& comment) {
  std::string l;
  if (dash_) {
    l = std::string(indent_ - 2, ' ') + "- ";
    dash_ = false;
  } else {
    l = std::string(indent_, ' ');
  }
  l += text;
  if (!comment.empty()) l += "  # " + comment;
  *out_ += l + "\n";
}

}  // namespace ooe::scenarios::yamlio
