// What the route tests share: the shipped worlds and order, a file's text, and the tolerances of a
// profile integrated or built in closed form.
#pragma once

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace amr::test {

inline const std::string kWorlds = AMRTWIN_SOURCE_DIR "/worlds/";
inline const std::string kOrder = kWorlds + "orders/route_serpentine.json";
// Midpoint integration of (1)-(3) at 0.1 ms along an exact piecewise profile (as test_route.cpp).
constexpr double kClosure_m = 1e-6;
// The same integration's heading: the midpoint rule errs by up to α·dt²/8 (5e-9 rad at 4 rad/s²,
// 0.1 ms) at each piece boundary inside a step; about 20 boundaries.
constexpr double kHeadingClosure_rad = 1e-7;
// Speeds and times of a profile built from closed forms (d/v + v/a, √(a·d)): rounding only.
constexpr double kClosedForm = 1e-12;

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The 1-based line of `text` that holds the character at `at`; of the first `needle`; of the
// object {...} that holds the first `needle` (its opening brace). A test names the line of what
// it edited, not a line number of a shipped file, which an edit of that file would move.
inline int lineAt(const std::string& text, std::size_t at) {
  if (at == std::string::npos) throw std::logic_error("test fixture: position not in the text");
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}
inline int lineOf(const std::string& text, const std::string& needle) {
  return lineAt(text, text.find(needle));
}
inline int objectLineOf(const std::string& text, const std::string& needle) {
  return lineAt(text, text.rfind('{', text.find(needle)));
}

}  // namespace amr::test
