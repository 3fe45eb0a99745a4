// A route from a fleet manager: a VDA 5050 2.x order (JSON, the public schema
// json_schemas/order.schema of VDA5050/VDA5050, releases 2.0.0 and 2.1.0) read as amrtwin's
// waypoints, per-leg limits and headings.
//  - Nodes and edges in sequenceId order (one sequence across both), alternating node, edge,
//    node; each edge's startNodeId and endNodeId the nodes before and after it. Only the base
//    (released: true) is driven; the horizon is listed as ignored. One base node is an order in
//    place: a turn to its theta, its actions.
//  - nodePosition x, y [m] are the waypoints (every base node needs one, all on one mapId); theta
//    [rad] the heading at the node (route.h: a turn in place for the sharp strategy),
//    matched within allowedDeviationTheta (default kHeadingMatch_rad).
//  - An edge's maxSpeed [m/s] caps its leg under limits.v_max_m_s; maxRotationSpeed [rad/s] caps
//    the smooth corners that turn on it; rotationAllowed: false refuses the smooth strategy there.
//  - An edge's orientation 0 (TANGENTIAL, or GLOBAL along the edge) drives it forwards, pi
//    backwards (a skid-steer robot reverses along its heading).
//  - A base node's actions (actionType, actionId, blockingType) are the route's actions at its
//    waypoint; how long each type takes is the scenario's (route.action_durations_s).
//  - Refused, since amrtwin cannot follow them: any other orientation (a skid-steer robot does not
//    drive sideways), a NURBS trajectory that leaves the straight line between its nodes, base
//    nodes on more than one map, another protocol major version.
//  - Listed as ignored (Route::notes): edge actions (they run while driving), allowedDeviationXY,
//    a straight trajectory, corridor, maxHeight, minHeight, direction, length, zoneSetId.
// The header fields (headerId, timestamp, version, manufacturer, serialNumber, orderId,
// orderUpdateId) may be absent; a field the schema does not know is refused (a typo).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/embedded.h"
#include "trajectory/route_file.h"

namespace amr {

// theta matches a leg's heading within this when the node gives no allowedDeviationTheta: an
// order written with 4 decimals (1.5708 for pi/2) is 4e-6 rad off.
constexpr double kHeadingMatch_rad = 1e-3;
// An edge's orientation names forwards (0) or backwards (pi) within this: a fleet manager's pi
// written with 2 decimals (3.14) is 1.6e-3 rad off, and a GLOBAL orientation set from node
// positions rounded to 5 mm is up to 0.05 rad off the robot's 0.1 m edge. Further off it asks
// the robot to drive sideways, which a skid-steer cannot; the twin drives along the edge.
constexpr double kEdgeOrientationMatch_rad = 0.05;

// A node of the order, base or horizon, as a vehicle reports it in nodeStates.
struct Vda5050Node {
  std::string id;
  long long sequence_id = 0;
  bool released = false;
  std::optional<double> x_m, y_m, theta_rad;  // nodePosition, if given
  std::string map_id;
  double allowed_deviation_xy_m = 0;  // [m] 0: not given
  std::vector<RouteAction> actions;   // their waypoint: the route's, for a base node
};

// An edge of the order, base or horizon (its actions run while the robot drives it).
struct Vda5050Edge {
  std::string id;
  long long sequence_id = 0;
  bool released = false;
  std::vector<RouteAction> actions;
};

// The whole order as read once: the header's ids (absent in a file, required of a message by
// its receiver), every node and edge in sequenceId order, and the route the base drives.
struct Vda5050Order {
  std::optional<std::string> version, manufacturer, serial, order_id;
  std::optional<long long> update_id;
  std::vector<Vda5050Node> nodes;
  std::vector<Vda5050Edge> edges;
  RouteFile route;
};

// Throws InputError with the order's file, line and field.
RouteFile readVda5050Order(const std::string& path);
// An order received as text (a vehicle's MQTT message): f.name names it in errors.
Vda5050Order readVda5050OrderText(const TextFile& f);

}  // namespace amr
