#include "io/json_document.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <map>

#include "common/input_limits.h"

namespace amr {
namespace {

using json = nlohmann::json;

std::string escapePointer(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

// A character iterator that tells how far the parser has read, for the line of each event.
struct CountingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* p;
  const char* base;
  std::size_t* read;  // characters the parser has taken
  reference operator*() const { return *p; }
  CountingIterator& operator++() {
    *read = static_cast<std::size_t>(++p - base);
    return *this;
  }
  bool operator==(const CountingIterator& o) const { return p == o.p; }
  bool operator!=(const CountingIterator& o) const { return p != o.p; }
};

// Lines of a text at increasing (or nearly so) offsets, counted once.
class LineCounter {
 public:
  explicit LineCounter(const std::string& text) : text_(text) {}
  // The line of the character at `index` (1-based lines).
  int line(std::size_t index) {
    index = std::min(index, text_.size());
    for (; at_ < index; ++at_) line_ += text_[at_] == '\n';
    for (; at_ > index; --at_) line_ -= text_[at_ - 1] == '\n';
    return line_;
  }
  // The line of a value the parser has just read up to `read` characters: a number or a literal
  // is seen one character late (the lexer reads past it), so step back over that one.
  int eventLine(std::size_t read) {
    const bool late = read > 0 && read <= text_.size() &&
                      std::isspace(static_cast<unsigned char>(text_[read - 1]));
    return line(read - (late ? 1 : 0) - (read > 0 ? 1 : 0));
  }
  // 1-based column of the character at `index`.
  int column(std::size_t index) const {
    const std::size_t nl = index == 0 ? std::string::npos : text_.rfind('\n', index - 1);
    return static_cast<int>(index - (nl == std::string::npos ? 0 : nl + 1)) + 1;
  }

 private:
  const std::string& text_;
  std::size_t at_ = 0;
  int line_ = 1;
};

// The SAX pass: lines of values, nesting depth, duplicate keys. It builds no values.
class LineRecorder : public json::json_sax_t {
 public:
  LineRecorder(const std::string& text, const std::size_t* read, int kept_depth,
               std::unordered_map<std::string, int>& lines)
      : lines_(text), read_(read), kept_depth_(kept_depth), out_(lines) {}

  std::optional<InputError> error;
  std::string file;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Frame& f = stack_.back();
    const int line = lines_.eventLine(*read_);
    const auto [it, fresh] = f.keys.emplace(k, line);
    if (!fresh) {
      error = InputError(
          {file, line, f.field + (f.field.empty() ? "" : ".") + k},
          "each key once in an object (first given on line " + std::to_string(it->second) + ")",
          "it again");
      return false;
    }
    f.member = k;
    if (static_cast<int>(stack_.size()) <= kept_depth_)
      out_[f.pointer + "/" + escapePointer(k)] = line;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    // nlohmann's text after its "[json.exception...] parse error at line L, column C: ".
    std::string what = ex.what();
    what = what.substr(what.find("] ") == std::string::npos ? 0 : what.find("] ") + 2);
    if (what.rfind("parse error", 0) == 0 && what.find(": ") != std::string::npos)
      what = what.substr(what.find(": ") + 2);
    const std::size_t i = position > 0 ? position - 1 : 0;  // the character it stopped at
    // A number too large for a double (1e999, out_of_range.406) is a bad value: name its field.
    const bool overflow = ex.id == 406;
    error = InputError({file, lines_.line(i), overflow ? valueField() : ""},
                       overflow ? "a finite number" : "valid JSON",
                       "column " + std::to_string(lines_.column(i)) + ": " + what);
    return false;
  }

 private:
  struct Frame {
    bool object;
    std::string pointer, field, member;
    std::size_t next_index = 0;
    std::map<std::string, int> keys;
  };
  LineCounter lines_;
  const std::size_t* read_;
  int kept_depth_;
  std::unordered_map<std::string, int>& out_;
  std::vector<Frame> stack_;

  // The pointer and field of the value now starting; records the line of an array element.
  std::pair<std::string, std::string> where() {
    if (stack_.empty()) return {"", ""};
    Frame& f = stack_.back();
    if (f.object)
      return {f.pointer + "/" + escapePointer(f.member),
              f.field + (f.field.empty() ? "" : ".") + f.member};
    const std::size_t i = f.next_index++;
    std::string ptr = f.pointer + "/" + std::to_string(i);
    if (static_cast<int>(stack_.size()) <= kept_depth_) out_[ptr] = lines_.eventLine(*read_);
    return {ptr, f.field + "[" + std::to_string(i) + "]"};
  }
  // The field of the value being read, without taking its place.
  std::string valueField() const {
    if (stack_.empty()) return "";
    const Frame& f = stack_.back();
    return f.object ? f.field + (f.field.empty() ? "" : ".") + f.member
                    : f.field + "[" + std::to_string(f.next_index) + "]";
  }
  bool value() {
    where();
    return true;
  }
  bool open(bool object) {
    auto [ptr, field] = where();
    if (static_cast<int>(stack_.size()) >= limits::kMaxJsonDepth) {
      error = InputError(
          {file, lines_.eventLine(*read_), field},
          "objects and arrays nested at most " + std::to_string(limits::kMaxJsonDepth) + " deep");
      return false;
    }
    if (stack_.empty()) out_[""] = lines_.eventLine(*read_);
    stack_.push_back({object, ptr, field, "", 0, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
};

const char* typeName(const json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  return "null";
}

}  // namespace

JsonPath JsonPath::key(const std::string& k) const {
  return {pointer + "/" + escapePointer(k), field + (field.empty() ? "" : ".") + k};
}
JsonPath JsonPath::index(std::size_t i) const {
  return {pointer + "/" + std::to_string(i), field + "[" + std::to_string(i) + "]"};
}

JsonDocument::JsonDocument(const TextFile& f, int kept_depth) : file_(f.name) {
  std::size_t read = 0;
  const char* b = f.text.data();
  LineRecorder rec(f.text, &read, kept_depth, line_);
  rec.file = f.name;
  const bool ok = json::sax_parse(CountingIterator{b, b, &read},
                                  CountingIterator{b + f.text.size(), b, &read}, &rec);
  if (rec.error) throw *rec.error;
  if (!ok) throw InputError({f.name, 0, ""}, "valid JSON");
  root_ = json::parse(f.text);
}

InputLocation JsonDocument::at(const JsonPath& p) const {
  for (std::string ptr = p.pointer;; ptr.erase(ptr.rfind('/'))) {
    const auto it = line_.find(ptr);
    if (it != line_.end()) return {file_, it->second, p.field};
    if (ptr.empty()) return {file_, 0, p.field};
  }
}

JsonObject::JsonObject(const JsonDocument& doc, const json& value, JsonPath path)
    : doc_(&doc), v_(&value), path_(std::move(path)) {
  if (!value.is_object()) throw InputError(here(), "an object {...}", typeName(value));
}

const json& JsonObject::value(const std::string& key) const {
  if (!has(key)) throw InputError(here(), "the field '" + key + "' (it is required)");
  return (*v_)[key];
}

std::optional<double> JsonObject::number(const std::string& key, const Range& range) const {
  if (!has(key)) return std::nullopt;
  return requiredNumber(key, range);
}
double JsonObject::requiredNumber(const std::string& key, const Range& range) const {
  const json& v = value(key);
  if (!v.is_number()) throw InputError(at(key), "a number", typeName(v));
  return requireInRange(v.get<double>(), at(key), range);
}

std::optional<std::string> JsonObject::text(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return requiredText(key);
}
std::string JsonObject::requiredText(const std::string& key) const {
  const json& v = value(key);
  if (!v.is_string()) throw InputError(at(key), "a string \"...\"", typeName(v));
  return v.get<std::string>();
}

std::optional<bool> JsonObject::flag(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  const json& v = value(key);
  if (!v.is_boolean()) throw InputError(at(key), "true or false", typeName(v));
  return v.get<bool>();
}

long long JsonObject::wholeNumber(const std::string& key, long long min) const {
  const json& v = value(key);
  if (!(v.is_number_integer() || v.is_number_unsigned()) ||
      (v.is_number_unsigned() && v.get<unsigned long long>() > 9007199254740992ull))
    throw InputError(at(key), "a whole number >= " + std::to_string(min),
                     v.is_number() ? v.dump() : typeName(v));
  const long long x = v.get<long long>();
  if (x < min) throw InputError(at(key), "a whole number >= " + std::to_string(min), v.dump());
  return x;
}

void JsonObject::onlyKeys(const std::set<std::string>& known, const std::string& what) const {
  for (const auto& kv : v_->items())
    if (!known.count(kv.key())) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(at(kv.key()), "a field of " + what + " (" + list + ")",
                       "unknown field '" + kv.key() + "'");
    }
}

}  // namespace amr
