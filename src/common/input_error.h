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

 private:
  InputLocation where_;
};

// Throws InputError unless x is finite; `what` names the quantity and its unit.
double requireFinite(double x, const InputLocation& where, const std::string& what);
double requirePositive(double x, const InputLocation& where, const std::string& what);
double requireNonNegative(double x, const InputLocation& where, const std::string& what);

}  // namespace amr
