#include "io/waypoint_csv.h"

#include <cstdlib>
#include <sstream>

#include "common/input_limits.h"
#include "io/csv_format.h"
#include "io/embedded.h"

namespace amr {

RouteFile readWaypointCsv(const std::string& path) {
  const TextFile f = readText(path);
  std::istringstream in(f.text);
  std::string line;
  if (!std::getline(in, line))
    throw InputError({f.name, 1, "header"}, "a header line 'x,y' or 'x,y,v_max'", "an empty file");
  const std::vector<std::string> header = splitCsvLine(line);
  const bool has_speed = header == std::vector<std::string>{"x", "y", "v_max"};
  if (!has_speed && header != std::vector<std::string>{"x", "y"})
    throw InputError({f.name, 1, "header"}, "the columns x,y or x,y,v_max ([m], [m], [m/s])",
                     "'" + line + "'");
  RouteFile out;
  out.route.source_file = f.name;
  std::vector<std::optional<double>> v_max;  // per waypoint: the leg it starts
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = splitCsvLine(line);
    if (cells.size() != header.size())
      throw InputError(
          {f.name, line_no, ""},
          std::to_string(header.size()) + " values (" + (has_speed ? "x, y, v_max" : "x, y") + ")",
          std::to_string(cells.size()) + " values");
    double x[3] = {0, 0, 0};
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const InputLocation where{f.name, line_no, header[c]};
      if (c == 2 && cells[c].empty()) break;
      char* end = nullptr;
      x[c] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0')
        throw InputError(where, "a number", "'" + cells[c] + "'");
      requireInRange(x[c], where, c == 2 ? limits::kSpeed_m_s : limits::kCoordinate_m);
    }
    if (static_cast<double>(out.route.waypoints_m.size()) >= limits::kMaxRouteWaypoints)
      throw InputError({f.name, line_no, ""},
                       "at most " + std::to_string(limits::kMaxRouteWaypoints) + " waypoints");
    out.route.waypoints_m.emplace_back(x[0], x[1]);
    out.waypoint_at.push_back({f.name, line_no, ""});
    v_max.push_back(has_speed && !cells[2].empty() ? std::optional<double>(x[2]) : std::nullopt);
  }
  if (out.route.waypoints_m.size() < 2)
    throw InputError({f.name, line_no, ""}, "at least 2 waypoints");
  if (v_max.back())
    throw InputError({f.name, out.waypoint_at.back().line, "v_max"},
                     "an empty v_max on the last waypoint (it starts no leg)", "a speed");
  if (has_speed) {
    v_max.pop_back();
    for (const auto& v : v_max) {
      LegLimits leg;
      if (v) leg.v_max_m_s = *v;
      out.route.legs.push_back(leg);
    }
  }
  return out;
}

}  // namespace amr
