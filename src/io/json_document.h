// A JSON file parsed with nlohmann_json, with the line of every field for the errors: syntax
// errors with line and column, nesting deeper than limits::kMaxJsonDepth and a key given twice in
// one object refused, and typed field access that refuses, at the field's line, what it cannot use.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/input_error.h"
#include "io/embedded.h"

namespace amr {

// Where a value sits: its JSON pointer (for the line) and its name as messages show it.
struct JsonPath {
  std::string pointer;  // "/nodes/3/nodePosition"
  std::string field;    // "nodes[3].nodePosition"
  JsonPath key(const std::string& k) const;
  JsonPath index(std::size_t i) const;
};

class JsonDocument {
 public:
  // Throws InputError for a syntax error (line, column), nesting over limits::kMaxJsonDepth, a
  // key given twice in an object. Lines are kept for values at most `kept_depth` deep.
  JsonDocument(const TextFile& file, int kept_depth);
  const nlohmann::json& root() const { return root_; }
  const std::string& file() const { return file_; }
  // The line of the value at `p` (or of its nearest ancestor whose line is kept).
  InputLocation at(const JsonPath& p) const;

 private:
  std::string file_;
  nlohmann::json root_;
  std::unordered_map<std::string, int> line_;  // JSON pointer -> 1-based line
};

// An object in a JsonDocument, read field by field.
class JsonObject {
 public:
  // Refuses a value that is not an object.
  JsonObject(const JsonDocument& doc, const nlohmann::json& value, JsonPath path);
  const JsonPath& path() const { return path_; }
  InputLocation here() const { return doc_->at(path_); }
  InputLocation at(const std::string& key) const { return doc_->at(path_.key(key)); }
  bool has(const std::string& key) const { return v_->contains(key); }
  const nlohmann::json& value(const std::string& key) const;  // required

  std::optional<double> number(const std::string& key, const Range& range) const;  // absent: none
  double requiredNumber(const std::string& key, const Range& range) const;
  std::optional<std::string> text(const std::string& key) const;
  std::string requiredText(const std::string& key) const;
  std::optional<bool> flag(const std::string& key) const;
  long long wholeNumber(const std::string& key, long long min) const;  // required
  // Refuses a key outside `known` (a misspelt field must not be silently ignored).
  void onlyKeys(const std::set<std::string>& known, const std::string& what) const;

 private:
  const JsonDocument* doc_;
  const nlohmann::json* v_;
  JsonPath path_;
};

}  // namespace amr
