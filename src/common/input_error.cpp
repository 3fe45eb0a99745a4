#include "common/input_error.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace amr {
namespace {
std::string format(const InputLocation& w, const std::string& expected, const std::string& got) {
  std::ostringstream s;
  s << (w.file.empty() ? "<input>" : w.file);
  if (w.line > 0) s << ":" << w.line;
  s << ": ";
  if (!w.field.empty()) s << "'" << w.field << "': ";
  s << "expected " << expected;
  if (!got.empty()) s << ", got " << got;
  return s.str();
}
}  // namespace

bool isDecimalNumber(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return *end == '\0';
}

std::string showNumber(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

InputError::InputError(InputLocation where, const std::string& expected, const std::string& got)
    : std::runtime_error(format(where, expected, got)),
      where_(std::move(where)),
      expected_(expected),
      got_(got) {}

double requireFinite(double x, const InputLocation& where, const std::string& what) {
  if (!std::isfinite(x)) throw InputError(where, "a finite number (" + what + ")", showNumber(x));
  return x;
}
double requirePositive(double x, const InputLocation& where, const std::string& what) {
  requireFinite(x, where, what);
  if (!(x > 0)) throw InputError(where, "a positive number (" + what + ")", showNumber(x));
  return x;
}
double requireNonNegative(double x, const InputLocation& where, const std::string& what) {
  requireFinite(x, where, what);
  if (x < 0) throw InputError(where, "a number >= 0 (" + what + ")", showNumber(x));
  return x;
}

std::string describe(const Range& r) {
  std::ostringstream s;
  s << (r.min_excluded ? "(" : "[") << r.min << ", " << r.max << "]";
  if (*r.unit) s << " " << r.unit;
  s << " (" << r.reason << ")";
  return s.str();
}

double requireInRange(double x, const InputLocation& where, const Range& r) {
  const bool above_min = r.min_excluded ? x > r.min : x >= r.min;
  if (!std::isfinite(x) || !above_min || !(x <= r.max))
    throw InputError(where, "a value in " + describe(r), showNumber(x));
  return x;
}

int requireIntegerInRange(double x, const InputLocation& where, const Range& r) {
  const bool above_min = r.min_excluded ? x > r.min : x >= r.min;
  if (!std::isfinite(x) || x != std::floor(x) || !above_min || !(x <= r.max))
    throw InputError(where, "an integer in " + describe(r), showNumber(x));
  return static_cast<int>(x);
}

}  // namespace amr
