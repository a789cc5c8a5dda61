#include "ooe/scenarios/migrate.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "ooe/common/config.h"
#include "ooe/common/status.h"
#include "ooe/planners/config.h"
#include "ooe/scenarios/scenario.h"

namespace ooe::scenarios {

namespace {

std::vector<std::string> split(const std::string& dotted) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(dotted);
  while (std::getline(in, part, '.')) out.push_back(part);
  return out;
}

// Two scalars are the same value when their text is, or both read as the same number.
bool sameValue(const YAML::Node& a, const YAML::Node& b) {
  if (!a.IsDefined() || !b.IsDefined() || !a.IsScalar() || !b.IsScalar()) return false;
  if (a.Scalar() == b.Scalar()) return true;
  double x = 0, y = 0;
  std::string e;
  return yamlio::parseScalar(a, &x, &e) && yamlio::parseScalar(b, &y, &e) && x == y;
}

YAML::Node constChild(const YAML::Node& n, const std::string& key) {
  if (!n.IsDefined() || !n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& c = n;
  return c[key];
}

std::string at(const yamlio::ErrorSink& sink, int line0) {
  return sink.file + (line0 >= 0 ? ":" + std::to_string(line0 + 1) : std::string()) + ": ";
}

}  // namespace

const std::vector<KeyMove>& keyMoves() {
  static const std::vector<KeyMove> moves = [] {
    std::vector<KeyMove> m;
    for (const std::string& k : configKeys(planners::RrtStarConfig{}))
      m.push_back({"planner." + k, "planner.ours." + k});
    for (const std::string& k : configKeys(planners::AeosConfig{}))
      m.push_back({"planner." + k, "planner.aeos." + k});
    for (const std::string& k : configKeys(planners::FrontierExplorerConfig{}))
      m.push_back({"planner." + k, "planner.frontier." + k});
    for (const char* k : {"v_max_m_s", "a_max_m_s2", "yaw_rate_max_rad_s", "collision_radius_m"})
      m.push_back({std::string("planner.") + k, std::string("vehicle.") + k});
    for (const char* k : {"h_fov_deg", "v_fov_deg", "width_px", "height_px"})
      m.push_back({std::string("planner.camera_") + k, std::string("camera.") + k});
    return m;
  }();
  return moves;
}

std::optional<std::string> movedKey(const std::string& dotted) {
  for (const KeyMove& m : keyMoves()) {
    if (dotted == m.from) return m.to;
    if (dotted.size() > m.from.size() && dotted.compare(0, m.from.size(), m.from) == 0 &&
        dotted[m.from.size()] == '.')
      return m.to + dotted.substr(m.from.size());
  }
  return std::nullopt;
}

std::vector<std::string> migrateScenarioTree(YAML::Node root, yamlio::ErrorSink* sink,
                                             const YAML::Node& marks) {
  std::vector<std::string> notes;
  if (!root.IsMap()) return notes;
  for (const KeyMove& m : keyMoves()) {
    const std::vector<std::string> from = split(m.from), to = split(m.to);
    YAML::Node parent = constChild(root, from[0]);
    const YAML::Node value = constChild(parent, from[1]);
    if (!value.IsDefined()) continue;
    const int line0 =
        yamlio::lineOfKey(marks.IsMap() ? constChild(marks, from[0]) : parent, from[1]);
    // The new place's parent map, created where missing (a scalar in the way is an error).
    YAML::Node dest = root;
    bool ok = true;
    for (size_t i = 0; i + 1 < to.size() && ok; ++i) {
      const YAML::Node next = constChild(dest, to[i]);
      if (!next.IsDefined() || next.IsNull()) {
        dest[to[i]] = YAML::Node(YAML::NodeType::Map);
      } else if (!next.IsMap()) {
        sink->add(next.Mark().line, m.to, "expected a mapping of keys (" + m.from + " moves here)");
        ok = false;
        break;
      }
      const YAML::Node& cdest = dest;
      dest.reset(cdest[to[i]]);
    }
    if (!ok) continue;
    const YAML::Node existing = constChild(dest, to.back());
    if (existing.IsDefined()) {
      if (!sameValue(existing, value)) {
        sink->add(line0, m.from,
                  "is now " + m.to + ", which the file gives another value (" +
                      (value.IsScalar() ? value.Scalar() : std::string("...")) + " against " +
                      (existing.IsScalar() ? existing.Scalar() : std::string("...")) +
                      "): keep one (`ooe migrate` cannot choose)");
        continue;
      }
      notes.push_back(at(*sink, line0) + m.from + " is now " + m.to +
                      " (the same value is given there; ooe migrate FILE rewrites the file)");
    } else {
      dest[to.back()] = value;  // The same node: its line stays.
      notes.push_back(at(*sink, line0) + m.from + " is now " + m.to +
                      " (ooe migrate FILE rewrites the file)");
    }
    parent.remove(from[1]);
    if (parent.size() == 0) root.remove(from[0]);
  }
  return notes;
}

void warnOnce(const std::vector<std::string>& warnings) {
  static std::mutex mutex;
  static std::set<std::string> printed;
  std::lock_guard<std::mutex> lock(mutex);
  for (const std::string& w : warnings) {
    if (printed.insert(w).second) std::fprintf(stderr, "ooe: warning: %s\n", w.c_str());
  }
}

namespace {

// Line edits on a file's text, applied at the end (line numbers of the original).
struct Edits {
  std::set<int> deleted;
  std::map<int, std::vector<std::string>> after;  // Lines inserted after a line.
  struct Replace {
    size_t begin, end;
    std::string text;
  };
  std::map<int, Replace> replace;  // One span of a line replaced.
  bool whole_file = false;         // A layout this editor does not handle: emit the tree.
};

int indentOf(const std::string& line) {
  int n = 0;
  while (n < static_cast<int>(line.size()) && line[n] == ' ') ++n;
  return n;
}

bool blankOrComment(const std::string& line) {
  const size_t i = line.find_first_not_of(' ');
  return i == std::string::npos || line[i] == '#';
}

// The last line with content of the block under the key at `key_line` (indented `key_indent`).
int blockEnd(const std::vector<std::string>& lines, int key_line, int key_indent) {
  int last = key_line;
  for (int i = key_line + 1; i < static_cast<int>(lines.size()); ++i) {
    if (blankOrComment(lines[i])) continue;
    if (indentOf(lines[i]) <= key_indent) break;
    last = i;
  }
  return last;
}

// The end (one past) of the flow collection opening at `begin` on `line`, or npos when it does
// not close on this line.
size_t flowEnd(const std::string& line, size_t begin) {
  int depth = 0;
  char quote = 0;
  for (size_t i = begin; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    if (c == '{' || c == '[') ++depth;
    if (c == '}' || c == ']') {
      if (--depth == 0) return i + 1;
    }
  }
  return std::string::npos;
}

void setFlow(YAML::Node n) {
  if (n.IsMap() || n.IsSequence()) n.SetStyle(YAML::EmitterStyle::Flow);
  if (n.IsMap())
    for (auto it = n.begin(); it != n.end(); ++it) setFlow(it->second);
  if (n.IsSequence())
    for (auto it = n.begin(); it != n.end(); ++it) setFlow(*it);
}

std::string flowText(const YAML::Node& n) {
  YAML::Node c = YAML::Clone(n);
  setFlow(c);
  YAML::Emitter e;
  e << c;
  return e.c_str();
}

// A flow mapping whose text lies on its own first line: replaced by `now` in flow style.
bool replaceFlow(const std::vector<std::string>& lines, const YAML::Node& before,
                 const YAML::Node& now, Edits* edits) {
  const int line = before.Mark().line;
  const size_t begin = before.Mark().column;
  if (line < 0 || line >= static_cast<int>(lines.size()) || edits->replace.count(line))
    return false;
  const size_t end = flowEnd(lines[line], begin);
  if (end == std::string::npos) return false;
  edits->replace[line] = {begin, end, flowText(now)};
  return true;
}

// The key line and key indent of child `key` of block map `map`.
bool keyPlace(const YAML::Node& map, const std::string& key, int* line, int* indent) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.Scalar() == key) {
      *line = it->first.Mark().line;
      *indent = it->first.Mark().column;
      return true;
    }
  }
  return false;
}

// The indent of the children of block map `map` (its first key's column), else `fallback`.
int childIndent(const YAML::Node& map, int fallback) {
  for (auto it = map.begin(); it != map.end(); ++it) return it->first.Mark().column;
  return fallback;
}

// Moves the old keys of scenario map `scen` (block or one-line flow) by line edits. `scen_indent`
// is the indent of its keys; `scen_end` its last line with content.
void migrateScenarioText(const std::vector<std::string>& lines, const YAML::Node& scen,
                         int scen_indent, int scen_end, yamlio::ErrorSink* sink, Edits* edits,
                         std::vector<std::string>* changes) {
  if (!scen.IsMap()) return;
  YAML::Node now = YAML::Clone(scen);
  const size_t errors = sink->errors.size();
  const std::vector<std::string> notes = migrateScenarioTree(now, sink, scen);
  if (sink->errors.size() != errors || notes.empty()) return;
  changes->insert(changes->end(), notes.begin(), notes.end());
  if (scen.Style() == YAML::EmitterStyle::Flow) {
    if (!replaceFlow(lines, scen, now, edits)) edits->whole_file = true;
    return;
  }
  const YAML::Node planner = constChild(scen, "planner");
  if (planner.Style() == YAML::EmitterStyle::Flow) {
    // One-line flow sections are written again; the vehicle and camera sections follow below.
    const YAML::Node planner_now = constChild(now, "planner");
    int line = 0, indent = 0;
    keyPlace(scen, "planner", &line, &indent);
    if (!planner_now.IsDefined()) {
      edits->deleted.insert(line);
    } else if (!replaceFlow(lines, planner, planner_now, edits)) {
      edits->whole_file = true;
      return;
    }
  }
  // Block planner section: each moved key's line goes to its new place.
  const int planner_indent = childIndent(planner, scen_indent + 2);
  int planner_line = -1, planner_key_indent = 0;
  keyPlace(scen, "planner", &planner_line, &planner_key_indent);
  const int planner_end = blockEnd(lines, planner_line, planner_key_indent);
  std::vector<std::pair<std::string, std::vector<std::string>>> into_sections;  // planner.<s>.
  std::map<std::string, std::vector<std::string>> into_top;                     // vehicle / camera.
  bool planner_keeps_keys = false;
  if (planner.Style() != YAML::EmitterStyle::Flow) {
    for (auto it = planner.begin(); it != planner.end(); ++it) {
      const std::string key = it->first.Scalar();
      const auto to = movedKey("planner." + key);
      if (!to) {
        planner_keeps_keys = true;
        continue;
      }
      const int line = it->first.Mark().line;
      const size_t col = it->first.Mark().column;
      if (it->second.Mark().line != line || !it->second.IsScalar()) {
        edits->whole_file = true;  // A value over several lines.
        return;
      }
      edits->deleted.insert(line);
      const std::vector<std::string> parts = split(*to);
      const std::string rest = lines[line].substr(col + key.size());  // ": value  # comment"
      if (parts[0] == "planner") {
        auto s = std::find_if(into_sections.begin(), into_sections.end(),
                              [&](const auto& e) { return e.first == parts[1]; });
        if (s == into_sections.end()) s = into_sections.insert(into_sections.end(), {parts[1], {}});
        s->second.push_back(parts[2] + rest);
        planner_keeps_keys = true;
      } else {
        // Given there with the same value already: only deleted.
        if (constChild(constChild(scen, parts[0]), parts[1]).IsDefined()) continue;
        into_top[parts[0]].push_back(parts[1] + rest);
      }
    }
    if (!planner_keeps_keys) {
      // Nothing left under planner: its line and comments inside go.
      for (int i = planner_line; i <= planner_end; ++i) edits->deleted.insert(i);
    }
  }
  for (const auto& [section, moved] : into_sections) {
    const YAML::Node existing = constChild(planner, section);
    if (existing.IsDefined()) {
      if (existing.Style() == YAML::EmitterStyle::Flow || !existing.IsMap()) {
        if (!replaceFlow(lines, existing, constChild(constChild(now, "planner"), section), edits))
          edits->whole_file = true;
        continue;
      }
      int line = 0, indent = 0;
      keyPlace(planner, section, &line, &indent);
      const int child = childIndent(existing, indent + 2);
      for (const std::string& m : moved)
        edits->after[blockEnd(lines, line, indent)].push_back(std::string(child, ' ') + m);
    } else {
      auto& out = edits->after[planner_end];
      out.push_back(std::string(planner_indent, ' ') + section + ":");
      for (const std::string& m : moved) out.push_back(std::string(planner_indent + 2, ' ') + m);
    }
  }
  for (const char* top : {"vehicle", "camera"}) {
    const YAML::Node before = constChild(scen, top);
    const YAML::Node after = constChild(now, top);
    if (!after.IsDefined() || (before.IsDefined() && flowText(before) == flowText(after))) continue;
    if (before.IsDefined() && before.Style() == YAML::EmitterStyle::Flow) {
      if (!replaceFlow(lines, before, after, edits)) edits->whole_file = true;
      continue;
    }
    const auto moved = into_top.find(top);
    if (moved == into_top.end()) {
      if (planner.Style() == YAML::EmitterStyle::Flow && !before.IsDefined()) {
        edits->after[scen_end].push_back(std::string(scen_indent, ' ') + top + ": " +
                                         flowText(after));
      } else if (planner.Style() == YAML::EmitterStyle::Flow) {
        edits->whole_file = true;  // A block section gaining keys from a flow one.
      }
      continue;
    }
    if (before.IsDefined()) {
      int line = 0, indent = 0;
      keyPlace(scen, top, &line, &indent);
      const int child = childIndent(before, indent + 2);
      for (const std::string& m : moved->second)
        edits->after[blockEnd(lines, line, indent)].push_back(std::string(child, ' ') + m);
    } else {
      auto& out = edits->after[scen_end];
      out.push_back(std::string(scen_indent, ' ') + top + ":");
      for (const std::string& m : moved->second)
        out.push_back(std::string(scen_indent + 2, ' ') + m);
    }
  }
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

int lastContentLine(const std::vector<std::string>& lines) {
  for (int i = static_cast<int>(lines.size()) - 1; i >= 0; --i)
    if (!blankOrComment(lines[i])) return i;
  return -1;
}

}  // namespace

std::string migrateFileText(const std::string& text, const std::string& file,
                            std::vector<std::string>* changes) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(file + ":1: expected a mapping of keys");
  const std::vector<std::string> lines = splitLines(text);
  yamlio::ErrorSink sink{file, {}};
  Edits edits;
  const bool sweep = constChild(root, "scenarios").IsDefined();
  YAML::Node tree = YAML::Clone(root);  // The whole file migrated, for a file emitted anew.
  yamlio::ErrorSink scratch{file, {}};  // Its errors are the ones `sink` gets.
  if (!sweep) {
    migrateScenarioText(lines, root, 0, lastContentLine(lines), &sink, &edits, changes);
    migrateScenarioTree(tree, &scratch);
  } else {
    // Overrides and each variant are scenario trees; grid keys are dotted scenario keys.
    auto scenarioAt = [&](const YAML::Node& n, const YAML::Node& key, YAML::Node tree_node) {
      const int indent = key.Mark().column;
      const int end = blockEnd(lines, key.Mark().line, indent);
      migrateScenarioText(lines, n, childIndent(n, indent + 2), end, &sink, &edits, changes);
      migrateScenarioTree(tree_node, &scratch);
    };
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (k == "overrides") scenarioAt(it->second, it->first, tree["overrides"]);
      if (k == "variants" && it->second.IsMap()) {
        for (auto v = it->second.begin(); v != it->second.end(); ++v)
          scenarioAt(v->second, v->first, tree["variants"][v->first.Scalar()]);
      }
      if (k == "grid" && it->second.IsMap()) {
        YAML::Node grid_now(YAML::NodeType::Map);
        for (auto g = it->second.begin(); g != it->second.end(); ++g) {
          const std::string key = g->first.Scalar();
          const auto to = movedKey(key);
          grid_now[to ? *to : key] = g->second;
          if (!to) continue;
          const int line = g->first.Mark().line;
          changes->push_back(file + ":" + std::to_string(line + 1) + ": grid key " + key +
                             " is now " + *to);
          if (edits.replace.count(line) ||
              lines[line].compare(g->first.Mark().column, key.size(), key) != 0) {
            edits.whole_file = true;
            continue;
          }
          edits.replace[line] = {static_cast<size_t>(g->first.Mark().column),
                                 g->first.Mark().column + key.size(), *to};
        }
        tree["grid"] = grid_now;
      }
    }
  }
  if (!sink.errors.empty()) throw InputError(sink.joined());
  if (changes->empty()) return text;
  if (edits.whole_file) {
    changes->push_back(file + ": written anew (a layout kept only in block style or one-line " +
                       "flow mappings): its comments are not kept");
    YAML::Emitter e;
    e << tree;
    return std::string(e.c_str()) + "\n";
  }
  std::string out;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    if (!edits.deleted.count(i)) {
      std::string line = lines[i];
      const auto r = edits.replace.find(i);
      if (r != edits.replace.end())
        line = line.substr(0, r->second.begin) + r->second.text + line.substr(r->second.end);
      out += line + "\n";
    }
    const auto a = edits.after.find(i);
    if (a != edits.after.end())
      for (const std::string& l : a->second) out += l + "\n";
  }
  // A last line with content of -1 (a file of comments): inserts at its end.
  const auto a = edits.after.find(-1);
  if (a != edits.after.end())
    for (const std::string& l : a->second) out += l + "\n";
  return out;
}

}  // namespace ooe::scenarios
