// A route as a plain CSV of waypoints: a header `x,y` or `x,y,v_max`, then one waypoint a line,
// x and y in metres; v_max [m/s], optional on any line, caps the leg that starts at that waypoint
// under limits.v_max_m_s (empty: no cap of its own; the last waypoint starts no leg, so its cell
// stays empty). Blank lines are skipped.
#pragma once

#include <string>

#include "trajectory/route_file.h"

namespace amr {

// Throws InputError naming the line and the column.
RouteFile readWaypointCsv(const std::string& path);

}  // namespace amr
