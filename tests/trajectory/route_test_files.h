// What the route tests share: the shipped worlds and order, a file's text, and the tolerances of a
// profile integrated or built in closed form.
#pragma once

#include <fstream>
#include <sstream>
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

}  // namespace amr::test
