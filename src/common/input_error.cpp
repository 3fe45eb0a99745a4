#include "common/input_error.h"

#include <cmath>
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
std::string show(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

InputError::InputError(InputLocation where, const std::string& expected, const std::string& got)
    : std::runtime_error(format(where, expected, got)), where_(std::move(where)) {}

double requireFinite(double x, const InputLocation& where, const std::string& what) {
  if (!std::isfinite(x)) throw InputError(where, "a finite number (" + what + ")", show(x));
  return x;
}
double requirePositive(double x, const InputLocation& where, const std::string& what) {
  requireFinite(x, where, what);
  if (!(x > 0)) throw InputError(where, "a positive number (" + what + ")", show(x));
  return x;
}
double requireNonNegative(double x, const InputLocation& where, const std::string& what) {
  requireFinite(x, where, what);
  if (x < 0) throw InputError(where, "a number >= 0 (" + what + ")", show(x));
  return x;
}

}  // namespace amr
