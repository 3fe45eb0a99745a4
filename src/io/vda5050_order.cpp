#include "io/vda5050_order.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "common/angles.h"
#include "common/input_limits.h"
#include "io/json_document.h"

namespace amr {
namespace {

using json = nlohmann::json;

// The schema's range of theta and orientation.
constexpr Range kOrderAngle_rad{-3.14159265359, 3.14159265359, "rad",
                                "the VDA 5050 schema's range, -pi to pi"};
constexpr Range kDeviation_m{0, 1e4, "m", "a deviation radius within the route's extent"};
constexpr Range kAngleDeviation_rad{0, 3.14159265359, "rad", "a deviation of at most half a turn"};
// A trajectory whose control points all lie this close to the straight edge is that edge: a NURBS
// curve lies in the convex hull of its control points.
constexpr double kStraightTrajectory_m = 1e-3;
// Lines are kept down to a trajectory's control point: edges[i].trajectory.controlPoints[j].
constexpr int kKeptDepth = 5;

struct Element {
  long long sequence_id;
  bool is_node;
  std::size_t index;  // in nodes or edges
  bool released;
  JsonPath path;
};

struct Node {
  std::string id;
  std::optional<JsonObject> position;
};

// Counts of what the order holds that the route does not use, for the notes.
struct Ignored {
  std::map<std::string, int> count;
  void add(const std::string& what, int n = 1) {
    if (n > 0) count[what] += n;
  }
};

// A node's or an edge's actions (VDA 5050 2.0 action: actionType, actionId, blockingType,
// actionDescription, actionParameters).
std::vector<RouteAction> actionsOf(const JsonDocument& doc, const JsonObject& o,
                                   std::size_t waypoint) {
  std::vector<RouteAction> out;
  if (!o.has("actions")) return out;
  const json& a = o.value("actions");
  if (!a.is_array()) throw InputError(o.at("actions"), "an array of actions [...]");
  for (std::size_t k = 0; k < a.size(); ++k) {
    const JsonObject act(doc, a[k], o.path().key("actions").index(k));
    act.onlyKeys(
        {"actionType", "actionId", "actionDescription", "blockingType", "actionParameters"},
        "a VDA 5050 action");
    act.text("actionDescription");
    RouteAction r;
    r.waypoint = waypoint;
    r.type = act.requiredText("actionType");
    r.id = act.requiredText("actionId");
    const std::string blocking = act.requiredText("blockingType");
    static const std::map<std::string, ActionBlocking> kBlocking = {{"NONE", ActionBlocking::None},
                                                                    {"SOFT", ActionBlocking::Soft},
                                                                    {"HARD", ActionBlocking::Hard}};
    if (!kBlocking.count(blocking))
      throw InputError(act.at("blockingType"), "NONE, SOFT or HARD", "'" + blocking + "'");
    r.blocking = kBlocking.at(blocking);
    out.push_back(std::move(r));
  }
  return out;
}

const json& array(const JsonObject& o, const std::string& key) {
  const json& a = o.value(key);
  if (!a.is_array()) throw InputError(o.at(key), "an array [...]");
  if (a.size() > limits::kMaxRouteWaypoints)
    throw InputError(o.at(key), "at most " + std::to_string(limits::kMaxRouteWaypoints) + " " + key,
                     std::to_string(a.size()));
  return a;
}

// A trajectory must lie on the straight line from a to b; else amrtwin would drive another path.
void checkStraight(const JsonDocument& doc, const JsonObject& edge, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b) {
  const JsonObject traj(doc, edge.value("trajectory"), edge.path().key("trajectory"));
  traj.onlyKeys({"degree", "knotVector", "controlPoints"}, "a NURBS trajectory");
  const json& points = traj.value("controlPoints");
  if (!points.is_array()) throw InputError(traj.at("controlPoints"), "an array of control points");
  const Eigen::Vector2d d = b - a;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const JsonObject cp(doc, points[k], traj.path().key("controlPoints").index(k));
    cp.onlyKeys({"x", "y", "weight"}, "a control point");
    const Eigen::Vector2d p(cp.requiredNumber("x", limits::kCoordinate_m),
                            cp.requiredNumber("y", limits::kCoordinate_m));
    const double s = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double off = (p - (a + s * d)).norm();
    if (off > kStraightTrajectory_m)
      throw InputError(cp.here(),
                       "a control point on the straight line between the edge's nodes (within " +
                           showNumber(kStraightTrajectory_m) +
                           " m): amrtwin drives every edge straight; give a curve as nodes",
                       showNumber(off) + " m off it");
  }
}

// An edge's orientation: a skid-steer robot drives along its heading, forwards or backwards.
// Returns whether it drives the edge backwards.
bool backwardsOn(const JsonObject& edge, double edge_heading) {
  const auto type = edge.text("orientationType").value_or("TANGENTIAL");
  if (type != "TANGENTIAL" && type != "GLOBAL")
    throw InputError(edge.at("orientationType"), "TANGENTIAL or GLOBAL", "'" + type + "'");
  const auto o = edge.number("orientation", kOrderAngle_rad);
  if (!o) return false;
  const double off = wrapAngle(*o - (type == "GLOBAL" ? edge_heading : 0.0));
  if (std::abs(off) <= kEdgeOrientationMatch_rad) return false;
  if (std::abs(std::abs(off) - kPi) <= kEdgeOrientationMatch_rad) return true;
  throw InputError(edge.at("orientation"),
                   type == "GLOBAL"
                       ? "the edge's own heading " + showNumber(edge_heading) +
                             " rad or it + pi "
                             "(backwards): a skid-steer robot drives along its heading"
                       : "0 (forwards) or pi (backwards): a skid-steer robot does not drive "
                         "sideways along an edge",
                   showNumber(*o));
}

std::vector<std::string> notesFrom(const Ignored& ig) {
  static const std::map<std::string, std::string> kWhy = {
      {"horizon", "not released: only the base is driven"},
      {"edge actions", "they run while the robot drives and take no time of the route"},
      {"allowedDeviationXY",
       "the sharp strategy drives through each node, the smooth one rounds it (corner_radius_m)"},
      {"trajectory", "each is the straight line between its nodes, as amrtwin drives it"},
      {"corridor", "the robot follows the straight line between the nodes"},
      {"maxHeight, minHeight, direction, length", "they do not change the motion"},
      {"maxRotationSpeed",
       "it caps the smooth corners on its edge; the sharp strategy turns on the nodes"},
      {"zoneSetId", "amrtwin has no zones"},
  };
  std::vector<std::string> out;
  for (const auto& [what, n] : ig.count)
    out.push_back(what + " (" + std::to_string(n) +
                  "): " + (kWhy.count(what) ? kWhy.at(what) : "ignored"));
  return out;
}

// A node's position as far as the vehicle needs it (its checks are the base's, when released).
void positionOf(const JsonObject& pos, Vda5050Node& n) {
  n.x_m = pos.number("x", limits::kCoordinate_m);
  n.y_m = pos.number("y", limits::kCoordinate_m);
  n.theta_rad = pos.number("theta", kOrderAngle_rad);
  n.map_id = pos.text("mapId").value_or("");
  for (const char* k : {"allowedDeviationXy", "allowedDeviationXY"})
    if (const auto d = pos.number(k, kDeviation_m)) n.allowed_deviation_xy_m = *d;
}

}  // namespace

RouteFile readVda5050Order(const std::string& path) {
  return readVda5050OrderText(readText(path)).route;
}

Vda5050Order readVda5050OrderText(const TextFile& f) {
  const JsonDocument doc(f, kKeptDepth);
  const JsonObject order(doc, doc.root(), {"", ""});
  order.onlyKeys({"headerId", "timestamp", "version", "manufacturer", "serialNumber", "orderId",
                  "orderUpdateId", "zoneSetId", "nodes", "edges"},
                 "a VDA 5050 order");
  if (const auto v = order.text("version"); v && v->substr(0, v->find('.')) != "2")
    throw InputError(order.at("version"),
                     "a VDA 5050 2.x order (2.0.0, 2.1.0: the schema this reader follows; 3.0 "
                     "renames maxSpeed and makes startNodeId and endNodeId optional)",
                     "'" + *v + "'");
  Vda5050Order msg;
  msg.version = order.text("version");
  msg.manufacturer = order.text("manufacturer");
  msg.serial = order.text("serialNumber");
  msg.order_id = order.text("orderId");
  for (const char* k : {"timestamp", "zoneSetId"}) order.text(k);
  if (order.has("headerId")) order.wholeNumber("headerId", 0);
  if (order.has("orderUpdateId")) msg.update_id = order.wholeNumber("orderUpdateId", 0);
  Ignored ignored;
  if (order.has("zoneSetId")) ignored.add("zoneSetId");

  const json& nodes_json = array(order, "nodes");
  const json& edges_json = array(order, "edges");
  std::vector<Element> seq;
  std::vector<Node> nodes;
  std::vector<JsonObject> edges;
  std::vector<Vda5050Node> msg_nodes;  // as nodes
  std::vector<Vda5050Edge> msg_edges;  // as edges
  std::set<std::string> node_ids;
  for (std::size_t i = 0; i < nodes_json.size(); ++i) {
    const JsonPath p = JsonPath{"/nodes", "nodes"}.index(i);
    const JsonObject n(doc, nodes_json[i], p);
    n.onlyKeys({"nodeId", "sequenceId", "nodeDescription", "released", "nodePosition", "actions"},
               "a VDA 5050 node");
    n.text("nodeDescription");
    Node node{n.requiredText("nodeId"), std::nullopt};
    if (n.has("nodePosition"))
      node.position.emplace(doc, n.value("nodePosition"), p.key("nodePosition"));
    node_ids.insert(node.id);
    if (!n.has("released")) n.value("released");
    const bool released = *n.flag("released");
    seq.push_back({n.wholeNumber("sequenceId", 0), true, i, released, p});
    // The actions' waypoint is set when the node is driven.
    msg_nodes.push_back(
        {node.id, seq.back().sequence_id, released, {}, {}, {}, {}, 0, actionsOf(doc, n, 0)});
    nodes.push_back(std::move(node));
  }
  for (std::size_t i = 0; i < edges_json.size(); ++i) {
    const JsonPath p = JsonPath{"/edges", "edges"}.index(i);
    const JsonObject e(doc, edges_json[i], p);
    e.onlyKeys(
        {"edgeId", "sequenceId", "edgeDescription", "released", "startNodeId", "endNodeId",
         "maxSpeed", "maxHeight", "minHeight", "orientation", "orientationType", "direction",
         "rotationAllowed", "maxRotationSpeed", "length", "trajectory", "corridor", "actions"},
        "a VDA 5050 edge");
    const std::string edge_id = e.requiredText("edgeId");
    e.text("edgeDescription");
    e.requiredText("startNodeId");
    e.requiredText("endNodeId");
    if (!e.has("released")) e.value("released");
    const bool released = *e.flag("released");
    seq.push_back({e.wholeNumber("sequenceId", 0), false, i, released, p});
    msg_edges.push_back({edge_id, seq.back().sequence_id, released, actionsOf(doc, e, 0)});
    if (released) ignored.add("edge actions", static_cast<int>(msg_edges.back().actions.size()));
    edges.push_back(e);
  }

  // One sequence across nodes and edges; the base (released) before the horizon.
  std::stable_sort(seq.begin(), seq.end(), [](const Element& a, const Element& b) {
    return a.sequence_id < b.sequence_id;
  });
  for (std::size_t k = 1; k < seq.size(); ++k)
    if (seq[k].sequence_id == seq[k - 1].sequence_id)
      throw InputError(doc.at(seq[k].path.key("sequenceId")),
                       "a sequenceId of its own (nodes and edges share one sequence)",
                       std::to_string(seq[k].sequence_id) + ", as " + seq[k - 1].path.field);
  std::size_t base = 0;
  while (base < seq.size() && seq[base].released) ++base;
  for (std::size_t k = base; k < seq.size(); ++k)
    if (seq[k].released)
      throw InputError(doc.at(seq[k].path.key("released")),
                       "the base (released) before the horizon in sequenceId order",
                       "released after " + seq[base].path.field + ", which is not");
  ignored.add("horizon", static_cast<int>(seq.size() - base));

  RouteFile& out = msg.route;
  Route& r = out.route;
  r.source_file = f.name;
  std::optional<std::string> map_id;
  for (std::size_t k = 0; k < base; ++k) {
    const Element& el = seq[k];
    const bool want_node = k % 2 == 0;
    if (el.is_node != want_node)
      throw InputError(doc.at(el.path.key("sequenceId")),
                       want_node ? "a node after " + seq[k - 1].path.field +
                                       " in sequenceId order (nodes and edges alternate)"
                                 : "an edge between " + seq[k - 1].path.field +
                                       " and this node in sequenceId order",
                       el.path.field);
    if (el.is_node) {
      const Node& n = nodes[el.index];
      if (!n.position)
        throw InputError(doc.at(el.path),
                         "nodePosition {x, y, mapId} on every base node (amrtwin drives to it)");
      const JsonObject& pos = *n.position;
      pos.onlyKeys({"x", "y", "theta", "allowedDeviationXy", "allowedDeviationXY",
                    "allowedDeviationTheta", "mapId", "mapDescription"},
                   "a VDA 5050 nodePosition");
      r.waypoints_m.emplace_back(pos.requiredNumber("x", limits::kCoordinate_m),
                                 pos.requiredNumber("y", limits::kCoordinate_m));
      for (RouteAction& a : msg_nodes[el.index].actions) {
        a.waypoint = r.waypoints_m.size() - 1;
        r.actions.push_back(a);
      }
      out.waypoint_at.push_back(doc.at(el.path));
      const std::string map = pos.requiredText("mapId");
      pos.text("mapDescription");
      if (map_id && map != *map_id)
        throw InputError(
            pos.at("mapId"),
            "the map of the base's first node, '" + *map_id + "' (amrtwin drives on one floor)",
            "'" + map + "'");
      map_id = map;
      for (const char* k2 : {"allowedDeviationXy", "allowedDeviationXY"})
        if (pos.number(k2, kDeviation_m)) ignored.add("allowedDeviationXY");
      positionOf(pos, msg_nodes[el.index]);
      const auto dev = pos.number("allowedDeviationTheta", kAngleDeviation_rad);
      const auto theta = pos.number("theta", kOrderAngle_rad);
      r.headings.push_back(theta ? std::optional<WaypointHeading>(WaypointHeading{
                                       *theta, std::max(dev.value_or(0.0), kHeadingMatch_rad)})
                                 : std::nullopt);
      continue;
    }
    // An edge: from the node before it to the node after it.
    const JsonObject& e = edges[el.index];
    if (k + 1 >= base)
      throw InputError(doc.at(el.path.key("released")),
                       "a base that ends with a node (its endNodeId released too)",
                       "the base ends with " + el.path.field);
    const Node& from = nodes[seq[k - 1].index];
    const Node& to = nodes[seq[k + 1].index];
    for (const auto& [key, node] :
         {std::pair<const char*, const Node*>{"startNodeId", &from}, {"endNodeId", &to}}) {
      const std::string id = e.requiredText(key);
      if (!node_ids.count(id))
        throw InputError(e.at(key), "the nodeId of a node of the order",
                         "unknown node '" + id + "'");
      if (id != node->id)
        throw InputError(e.at(key),
                         "'" + node->id + "', the node " + (node == &from ? "before" : "after") +
                             " this edge in sequenceId order" +
                             " (an edge links consecutive nodes)",
                         "'" + id + "'");
    }
    LegLimits leg;
    if (const auto v = e.number("maxSpeed", limits::kSpeed_m_s)) leg.v_max_m_s = *v;
    if (const auto w = e.number("maxRotationSpeed", limits::kYawRate_rad_s)) {
      leg.w_max_rad_s = *w;
      ignored.add("maxRotationSpeed");
    }
    leg.rotation_allowed = e.flag("rotationAllowed").value_or(true);
    // The end node's position is checked when its turn comes; here it is only needed for the
    // edge's heading and the trajectory, so read it without the checks.
    if (to.position && to.position->has("x") && to.position->has("y")) {
      const Eigen::Vector2d a = r.waypoints_m.back();
      const Eigen::Vector2d b(to.position->requiredNumber("x", limits::kCoordinate_m),
                              to.position->requiredNumber("y", limits::kCoordinate_m));
      if ((b - a).norm() > 0) {
        leg.backwards = backwardsOn(e, std::atan2(b.y() - a.y(), b.x() - a.x()));
        if (e.has("trajectory")) {
          checkStraight(doc, e, a, b);
          ignored.add("trajectory");
        }
      }
    }
    r.legs.push_back(leg);
    if (e.has("corridor")) ignored.add("corridor");
    for (const char* k2 : {"maxHeight", "minHeight", "direction", "length"})
      if (e.has(k2)) ignored.add("maxHeight, minHeight, direction, length");
  }
  if (r.waypoints_m.empty())
    throw InputError(doc.at({"/nodes", "nodes"}), "at least one base node (released: true)",
                     "none");
  r.notes = notesFrom(ignored);
  for (std::size_t k = base; k < seq.size(); ++k)
    if (seq[k].is_node && nodes[seq[k].index].position)
      positionOf(*nodes[seq[k].index].position, msg_nodes[seq[k].index]);
  for (const Element& el : seq)
    if (el.is_node)
      msg.nodes.push_back(std::move(msg_nodes[el.index]));
    else
      msg.edges.push_back(std::move(msg_edges[el.index]));
  return msg;
}

}  // namespace amr
