#include "io/yaml_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <vector>

#include "common/input_limits.h"

namespace amr {
namespace {
// An integer key's digits at most: every range an integer key has fits, and int cannot overflow.
constexpr size_t kMaxIntegerDigits = 9;

int lineOf(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

// What a scenario's tree may hold, checked in one walk: collections nested at most
// kMaxYamlDepth deep, at most kMaxYamlNodes nodes (an alias counts each time it is used, so
// "billion laughs" stops here instead of being walked), no tags (`!!binary`, `!custom`).
void checkTree(const YAML::Node& n, int depth, long& budget, const std::string& file) {
  if (--budget < 0)
    throw InputError({file, lineOf(n), ""},
                     "at most " + std::to_string(limits::kMaxYamlNodes) +
                         " YAML nodes, an alias counted each time it is used");
  if (depth > limits::kMaxYamlDepth)
    throw InputError({file, lineOf(n), ""}, "collections nested at most " +
                                                std::to_string(limits::kMaxYamlDepth) + " deep");
  const std::string& tag = n.Tag();
  if (!tag.empty() && tag != "?" && tag != "!")  // "?": plain, "!": quoted, both untagged
    throw InputError({file, lineOf(n), ""}, "plain values without YAML tags", "'" + tag + "'");
  if (!(n.IsMap() || n.IsSequence())) return;
  for (const auto& child : n)
    checkTree(n.IsMap() ? child.second : static_cast<const YAML::Node&>(child), depth + 1, budget,
              file);
}

// The line of a document marker (--- or ...) after the first document's content, 0 if none.
// Scanned in the text: yaml-cpp 0.7's LoadAll loops on some malformed input (found by fuzzing).
int secondDocumentLine(const std::string& text) {
  bool content = false;
  int line = 0;
  for (size_t at = 0; at < text.size();) {
    const size_t end = std::min(text.find('\n', at), text.size());
    const std::string l = text.substr(at, end - at);
    ++line;
    const bool marker = (l.rfind("---", 0) == 0 || l.rfind("...", 0) == 0) &&
                        (l.size() == 3 || std::isspace(static_cast<unsigned char>(l[3])));
    if (marker && content) return line;
    const size_t first = l.find_first_not_of(" \t\r");
    if (!marker && first != std::string::npos && l[first] != '#' && l[first] != '%') content = true;
    at = end + 1;
  }
  return 0;
}

double toNumber(const YAML::Node& n, const InputLocation& where) {
  if (!n.IsScalar()) throw InputError(where, "a number");
  double x = 0;
  try {
    x = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(where, "a number", "'" + n.Scalar() + "'");
  }
  return requireFinite(x, where, "not .inf or .nan");
}
}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  try {
    if (const int line = secondDocumentLine(text))
      throw InputError({file, line, ""}, "one YAML document (a second one would be ignored)");
    const YAML::Node n = YAML::Load(text);
    if (!n.IsMap()) throw InputError({file, lineOf(n), ""}, "a YAML mapping of keys to values");
    long budget = limits::kMaxYamlNodes;
    checkTree(n, 0, budget, file);
    return n;
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line + 1, ""}, "valid YAML", e.msg);
  }
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw InputError(here(), "a mapping of keys to values");
  if (!node_ || !node_.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : node_) {
    if (kv.second.IsNull())  // `dt_s: ~` or `dt_s:` would read as the default
      throw InputError({file_, lineOf(kv.first), dotted(kv.first.Scalar())},
                       "a value (leave the key out for its default)", "nothing");
    const auto [it, fresh] = first_line.emplace(kv.first.Scalar(), lineOf(kv.first));
    if (!fresh)
      throw InputError({file_, lineOf(kv.first), dotted(kv.first.Scalar())},
                       "each key once (first given on line " + std::to_string(it->second) + ")",
                       "it again");
  }
}

InputLocation YamlMap::here() const { return {file_, node_ ? lineOf(node_) : 0, path_}; }

InputLocation YamlMap::at(const std::string& key) const {
  if (node_ && node_.IsMap())
    for (const auto& kv : node_)
      if (kv.first.Scalar() == key) return {file_, lineOf(kv.second), dotted(key)};
  return {file_, here().line, dotted(key)};
}

bool YamlMap::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

bool YamlMap::isText(const std::string& key) const { return has(key) && node_[key].IsScalar(); }

YAML::Node YamlMap::get(const std::string& key) const {
  used_.insert(key);
  if (!has(key)) throw InputError(at(key), "this key (it is required)");
  return node_[key];
}

double YamlMap::number(const std::string& key) const { return toNumber(get(key), at(key)); }
double YamlMap::number(const std::string& key, double fallback) const {
  used_.insert(key);
  return has(key) ? number(key) : fallback;
}
double YamlMap::number(const std::string& key, const Range& range) const {
  return requireInRange(number(key), at(key), range);
}
// The fallback is the program's own (e.g. no current limit: 1e300) and not checked.
double YamlMap::number(const std::string& key, double fallback, const Range& range) const {
  used_.insert(key);
  return has(key) ? requireInRange(number(key), at(key), range) : fallback;
}
// An integer key's value is written as one: digits with an optional sign. 2.5 is refused, never
// truncated; 1e1 and 20.0 too (a count written as a real number is a misreading).
int YamlMap::integer(const std::string& key, int fallback, const Range& range) const {
  used_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  const std::string t = n.IsScalar() ? n.Scalar() : "";
  const size_t digits_from = !t.empty() && (t[0] == '+' || t[0] == '-') ? 1 : 0;
  const bool integer = t.size() > digits_from && t.size() - digits_from <= kMaxIntegerDigits &&
                       std::all_of(t.begin() + static_cast<long>(digits_from), t.end(),
                                   [](unsigned char c) { return std::isdigit(c); });
  if (!integer)
    throw InputError(at(key), "an integer in " + describe(range),
                     n.IsScalar() ? "'" + t + "'" : "a list or a mapping");
  return requireIntegerInRange(std::stod(t), at(key), range);
}

std::string YamlMap::text(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsScalar()) throw InputError(at(key), "a text value");
  return n.Scalar();
}
std::string YamlMap::text(const std::string& key, const std::string& fallback) const {
  used_.insert(key);
  return has(key) ? text(key) : fallback;
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& options,
                            const std::string& fallback) const {
  const std::string v = text(key, fallback);
  if (std::find(options.begin(), options.end(), v) == options.end()) {
    std::string list;
    for (const auto& o : options) list += (list.empty() ? "" : " | ") + o;
    throw InputError(at(key), "one of " + list, "'" + v + "'");
  }
  return v;
}

bool YamlMap::flag(const std::string& key, bool fallback) const {
  used_.insert(key);
  if (!has(key)) return fallback;
  try {
    return node_[key].as<bool>();
  } catch (const YAML::Exception&) {
    throw InputError(at(key), "true or false", "'" + node_[key].Scalar() + "'");
  }
}

std::vector<Eigen::Vector2d> YamlMap::points(const std::string& key, const Range& range) const {
  const YAML::Node list = get(key);
  if (!list.IsSequence()) throw InputError(at(key), "a list of [x, y] points");
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node p = list[i];
    const InputLocation where{file_, lineOf(p), dotted(key) + "[" + std::to_string(i) + "]"};
    if (!p.IsSequence() || p.size() != 2) throw InputError(where, "a point [x, y] in metres");
    out.emplace_back(requireInRange(toNumber(p[0], where), where, range),
                     requireInRange(toNumber(p[1], where), where, range));
  }
  return out;
}

std::vector<double> YamlMap::numbers(const std::string& key, const Range& range) const {
  used_.insert(key);
  if (!has(key)) return {};
  const YAML::Node list = node_[key];
  if (!list.IsSequence()) throw InputError(at(key), "a list of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const InputLocation where{file_, lineOf(list[i]), dotted(key) + "[" + std::to_string(i) + "]"};
    out.push_back(requireInRange(toNumber(list[i], where), where, range));
  }
  return out;
}

std::vector<std::string> YamlMap::texts(const std::string& key) const {
  used_.insert(key);
  if (!has(key)) return {};
  const YAML::Node list = node_[key];
  if (!list.IsSequence()) throw InputError(at(key), "a list of names");
  std::vector<std::string> out;
  for (size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsScalar())
      throw InputError({file_, lineOf(list[i]), dotted(key) + "[" + std::to_string(i) + "]"},
                       "a name");
    out.push_back(list[i].Scalar());
  }
  return out;
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  if (node_ && node_.IsMap())
    for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

YamlMap YamlMap::map(const std::string& key) const {
  used_.insert(key);
  return YamlMap(has(key) ? node_[key] : YAML::Node(), file_, dotted(key));
}

void YamlMap::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!used_.count(k)) {
      std::string known;
      for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
      throw InputError({file_, lineOf(kv.first), dotted(k)}, "a known key here (" + known + ")",
                       "unknown key '" + k + "'");
    }
  }
}

}  // namespace amr
