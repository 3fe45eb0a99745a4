// Errors in what a user gave us: a file, a line, a field, and what was expected.
// Thrown at the boundary (loaders, CLI); the core asserts its own invariants instead.
#pragma once

#include <stdexcept>
#include <string>

namespace amr {

struct InputLocation {
  std::string file;   // path as the user gave it, or "<embedded>/..." for built-in files
  int line = 0;       // 1-based; 0 when the format has no lines (or the whole file is meant)
  std::string field;  // dotted key path, XML element/attribute, or CSV column
};

class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& expected, const std::string& got = "");
  const InputLocation& where() const { return where_; }
  const std::string& expected() const { return expected_; }
  const std::string& got() const { return got_; }

 private:
  InputLocation where_;
  std::string expected_, got_;
};

// x as messages show it (10 significant digits).
std::string showNumber(double x);
// `text` is a decimal number in its whole (digits, sign, point, exponent): strtod alone would also
// take "0x1", "inf" and "nan", which no amrtwin input writes.
bool isDecimalNumber(const std::string& text);

// Throws InputError unless x is finite; `what` names the quantity and its unit.
double requireFinite(double x, const InputLocation& where, const std::string& what);
double requirePositive(double x, const InputLocation& where, const std::string& what);
double requireNonNegative(double x, const InputLocation& where, const std::string& what);

// The values an input may take: [min, max] in `unit`, and why (see common/input_limits.h).
struct Range {
  double min, max;
  const char* unit;           // SI, as the value is held inside ("" for a pure number)
  const char* reason;         // what makes a value outside physically absurd or out of reach
  bool min_excluded = false;  // (min, max]: e.g. a mass must be > 0
};

// "[min, max] unit (reason)", as the range checks' messages give it.
std::string describe(const Range& r);
// The one range check every loader uses: x finite and inside r, else InputError naming r.
double requireInRange(double x, const InputLocation& where, const Range& r);
// ... and an integer: 0.5 or 1e10 for an iteration count is refused, never truncated.
int requireIntegerInRange(double x, const InputLocation& where, const Range& r);

}  // namespace amr
