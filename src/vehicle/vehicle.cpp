#include "vehicle/vehicle.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"
#include "io/vda5050_order.h"
#include "trajectory/commanded_path.h"

namespace amr {
namespace {

using json = nlohmann::json;

// The charger's current when none is given: 0.5 C, a standard charge for the packs amrtwin
// ships (LiFePO4, Li-ion): half the capacity an hour.
constexpr double kDefaultChargeRate_per_h = 0.5;
// A commanded path's approach to a node counts within this of its closest [m]: the path of a
// sharp route stops on its nodes and stands there turning (its closest approach then repeats to
// rounding, 1e-12 m), a smooth one passes its corner nodes once, at a few cm.
constexpr double kApproachSlack_m = 1e-6;
// The robot within this of the next node when a plan starts has reached it [m]: buildProfile
// refuses a leg shorter than this.
constexpr double kAtNode_m = 1e-3;

double chargeCurrent(const Scenario& sc, double given_A) {
  if (given_A > 0) return given_A;
  return kDefaultChargeRate_per_h * sc.run.battery.model.capacity_Ah;
}

Pose2 compose(const Pose2& a, const Pose2& b) {  // a ∘ b
  const double c = std::cos(a.theta_rad), s = std::sin(a.theta_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, a.theta_rad + b.theta_rad};
}
Pose2 inverse(const Pose2& a) {
  const double c = std::cos(a.theta_rad), s = std::sin(a.theta_rad);
  return {-c * a.x_m - s * a.y_m, s * a.x_m - c * a.y_m, -a.theta_rad};
}

// The serialNumber of a message, "" if it has none (or is not JSON).
std::string messageSerial(const std::string& payload) {
  const json m = json::parse(payload, nullptr, false);
  if (m.is_object() && m.contains("serialNumber") && m["serialNumber"].is_string())
    return m["serialNumber"];
  return "";
}

// Plan times at which the commanded path from `start` passes each of `points`, in order: the
// first sample within kApproachSlack_m of its closest approach over the rest of the path.
std::vector<double> arrivals(const Profile& p, const Pose2& start, double dt,
                             const std::vector<Eigen::Vector2d>& points) {
  const std::vector<Pose2> path = commandedPath(p, start, dt, 1);
  std::vector<double> out;
  std::size_t from = 0;
  for (const Eigen::Vector2d& q : points) {
    std::vector<double> d(path.size() - from);
    for (std::size_t k = from; k < path.size(); ++k)
      d[k - from] = std::hypot(path[k].x_m - q.x(), path[k].y_m - q.y());
    const double closest = *std::min_element(d.begin(), d.end());
    std::size_t k = 0;
    while (d[k] > closest + kApproachSlack_m) ++k;
    from += k;
    out.push_back(static_cast<double>(from) * dt);
  }
  return out;
}

}  // namespace

Vehicle::Vehicle(const Scenario& sc, const VehicleOptions& opt, double now_unix_s)
    : sc_(sc),
      opt_(opt),
      twin_(sc.run, opt.backend, chargeCurrent(sc, opt.charge_current_A)),
      epoch_unix_s_(now_unix_s),
      map_id_(opt.map_id) {}

std::string Vehicle::topic(const std::string& name) const {
  return opt_.interface_name + "/v2/" + opt_.manufacturer + "/" + opt_.serial + "/" + name;
}

std::vector<OutMessage> Vehicle::takeOutbox() {
  std::vector<OutMessage> out;
  out.swap(outbox_);
  return out;
}

std::vector<std::string> Vehicle::takeNotes() {
  std::vector<std::string> out;
  out.swap(notes_);
  return out;
}

void Vehicle::receive(const std::string& subtopic, const std::string& payload) {
  const std::string serial = messageSerial(payload);
  if (!serial.empty() && serial != opt_.serial) return;  // another vehicle's
  if (subtopic == "order")
    receiveOrder(payload);
  else if (subtopic == "instantActions")
    receiveInstantActions(payload);
}

void Vehicle::refuse(VdaError e) {
  errors_.push_back(std::move(e));
  state_due_ = true;
}

bool Vehicle::unfinished(const ActionState& a) {
  return a.status != "FINISHED" && a.status != "FAILED";
}

bool Vehicle::orderActive() const {
  return std::any_of(nodes_.begin(), nodes_.end(), [](const OrderNode& n) { return !n.reached; }) ||
         std::any_of(actions_.begin(), actions_.end(),
                     [&](const ActionState& a) { return (a.node || a.edge) && unfinished(a); });
}

std::size_t Vehicle::released() const {
  std::size_t n = 0;
  while (n < nodes_.size() && nodes_[n].node.released) ++n;
  return n;
}

void Vehicle::receiveOrder(const std::string& payload) {
  auto parsed = parseOrder(payload);
  if (auto* e = std::get_if<VdaError>(&parsed)) return refuse(*e);
  VdaOrder& o = std::get<VdaOrder>(parsed);
  if (o.order_id == order_id_ && !order_id_.empty()) return acceptUpdate(std::move(o));
  if (orderActive() && !cancelled_)
    return refuse({"orderError",
                   "order '" + o.order_id + "' while order '" + order_id_ +
                       "' is under way (cancel it first, or update it under its orderId)",
                   "WARNING",
                   {{"orderId", o.order_id}}});
  acceptNew(std::move(o));
}

void Vehicle::appendNodes(const VdaOrder& o, std::size_t from) {
  std::size_t base_index = 0;  // the route's waypoint of a released node
  for (std::size_t i = 0; i < o.nodes.size(); ++i) {
    OrderNode n{o.nodes[i], {}, std::nullopt, false};
    for (const std::string& type : setActionDurations(sc_.action_durations_s, n.node.actions))
      if (timeless_noted_.insert(type).second) notes_.push_back(timelessActionNote(type));
    if (n.node.released) {
      const Route& r = o.route.route;
      if (base_index > 0 && !r.legs.empty()) n.leg_in = r.legs[base_index - 1];
      if (!r.headings.empty()) n.heading = r.headings[base_index];
      ++base_index;
    }
    if (i >= from) nodes_.push_back(std::move(n));
  }
  for (std::size_t i = from; i < o.edges.size(); ++i) {
    edges_.push_back(o.edges[i]);
    edge_done_.push_back(false);
  }
}

void Vehicle::listActions(std::size_t first_node, std::size_t first_edge) {
  const auto add = [&](const RouteAction& a, std::optional<std::size_t> node,
                       std::optional<std::size_t> edge) {
    actions_.push_back({a.id, a.type, "WAITING", "", a.blocking, a.duration_s, node, edge});
  };
  for (std::size_t i = first_node; i < nodes_.size(); ++i)
    for (const RouteAction& a : nodes_[i].node.actions) add(a, i, std::nullopt);
  for (std::size_t i = first_edge; i < edges_.size(); ++i)
    for (const RouteAction& a : edges_[i].actions) add(a, std::nullopt, i);
}

void Vehicle::acceptNew(VdaOrder o) {
  const Pose2 at = mapPose();
  const Vda5050Node& first = o.nodes.front();
  const double off = std::hypot(*first.x_m - at.x_m, *first.y_m - at.y_m);
  // Without allowedDeviationXY the robot must stand on the node within the arrival slack.
  const double allowed = std::max(first.allowed_deviation_xy_m, kAtNode_m);
  if (off > allowed)
    return refuse({"noRouteError",
                   "the robot stands " + showNumber(off) + " m from the first node '" + first.id +
                       "', beyond its allowedDeviationXY " + showNumber(allowed) + " m",
                   "WARNING",
                   {{"orderId", o.order_id}, {"nodeId", first.id}}});
  // Checked before anything changes: the base as the twin would drive it from here.
  nodes_.clear();
  edges_.clear();
  edge_done_.clear();
  appendNodes(o, 0);
  errors_.clear();
  actions_.clear();
  listActions(0, 0);
  order_id_ = o.order_id;
  update_id_ = o.update_id;
  cancelled_ = false;
  map_id_ = first.map_id;
  reachNode(0);
  if (!paused_) startPlan();
  state_due_ = true;
}

void Vehicle::acceptUpdate(VdaOrder o) {
  if (o.update_id == update_id_) return;  // the same message again
  if (o.update_id < update_id_)
    return refuse({"orderUpdateError",
                   "orderUpdateId " + std::to_string(o.update_id) + " after " +
                       std::to_string(update_id_) + " of order '" + order_id_ + "'",
                   "WARNING",
                   {{"orderId", o.order_id}, {"orderUpdateId", std::to_string(o.update_id)}}});
  const std::size_t base = released();
  const OrderNode& stitch = nodes_[base - 1];
  const Vda5050Node& first = o.nodes.front();
  if (cancelled_ || first.id != stitch.node.id || first.sequence_id != stitch.node.sequence_id)
    return refuse({"orderUpdateError",
                   cancelled_
                       ? "order '" + order_id_ + "' was cancelled"
                       : "the update begins at node '" + first.id + "' (sequenceId " +
                             std::to_string(first.sequence_id) +
                             "), not at the last released node '" + stitch.node.id +
                             "' (sequenceId " + std::to_string(stitch.node.sequence_id) + ")",
                   "WARNING",
                   {{"orderId", o.order_id}, {"orderUpdateId", std::to_string(o.update_id)}}});
  // The horizon gives way to the update's nodes and edges after the stitching node.
  nodes_.resize(base);
  edges_.resize(base - 1);
  edge_done_.resize(base - 1);
  // The horizon's actions given way too; the stitching node's are the base's.
  actions_.erase(std::remove_if(actions_.begin(), actions_.end(),
                                [&](const ActionState& a) {
                                  return (a.node && *a.node >= base) ||
                                         (a.edge && *a.edge >= base - 1);
                                }),
                 actions_.end());
  appendNodes(o, 1);
  listActions(base, base - 1);
  update_id_ = o.update_id;
  if (targets_.empty() && !paused_ && !braking_) startPlan();  // standing at the stitching node
  state_due_ = true;
}

Pose2 Vehicle::mapPose() const { return compose(map_from_twin_, twin_.pose()); }

void Vehicle::startPlan() {
  const std::size_t base = released();
  std::size_t next = 0;
  while (next < base && nodes_[next].reached) ++next;
  const Pose2 at = mapPose();
  while (next < base &&
         std::hypot(*nodes_[next].node.x_m - at.x_m, *nodes_[next].node.y_m - at.y_m) <= kAtNode_m)
    reachNode(next++);
  // In the twin's frame: from the robot, at its heading, through the released nodes left.
  const Pose2 twin_from_map = inverse(map_from_twin_);
  Route r;
  r.strategy = sc_.route.strategy;
  r.corner_radius_m = sc_.route.corner_radius_m;
  const Pose2 here = twin_.pose();
  r.waypoints_m.emplace_back(here.x_m, here.y_m);
  r.start_heading_rad = here.theta_rad;
  r.headings.push_back(WaypointHeading{here.theta_rad, kHeadingMatch_rad});
  // The actions left at the nodes reached (waypoint 0, where the robot stands) and on the way.
  std::vector<std::size_t> of;  // the actions_ entry of each of r.actions
  for (std::size_t k = 0; k < actions_.size(); ++k) {
    ActionState& a = actions_[k];
    if (!a.node || !unfinished(a) || (*a.node >= next && *a.node >= base)) continue;
    a.start_s = a.end_s = kNever;
    r.actions.push_back(
        {*a.node < next ? 0 : *a.node - next + 1, a.type, a.id, a.blocking, a.remaining_s});
    of.push_back(k);
  }
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = next; i < base; ++i) {
    const OrderNode& n = nodes_[i];
    const Pose2 p = compose(twin_from_map, {*n.node.x_m, *n.node.y_m, 0});
    r.waypoints_m.emplace_back(p.x_m, p.y_m);
    points.emplace_back(p.x_m, p.y_m);
    r.legs.push_back(n.leg_in);
    std::optional<WaypointHeading> h = n.heading;
    if (h) h->theta_rad = wrapAngle(h->theta_rad + twin_from_map.theta_rad);
    r.headings.push_back(h);
  }
  Profile p;
  try {
    if (next < base) {
      p = buildProfile(r, sc_.limits);
    } else {  // nothing to drive: the turn to the node's heading, then the actions left
      std::optional<WaypointHeading> want;
      if (next > 0 && nodes_[next - 1].heading) {
        want = nodes_[next - 1].heading;
        want->theta_rad = wrapAngle(want->theta_rad + twin_from_map.theta_rad);
      }
      const bool turns =
          want && std::abs(wrapAngle(want->theta_rad - here.theta_rad)) > want->tolerance_rad;
      double end = 0;
      for (const ActionSlot& s : actionSchedule(r, 0)) end = std::max(end, s.end_s);
      if (!turns && end <= 0) {
        for (const std::size_t k : of) finishAction(actions_[k]);
        return;
      }
      if (turns) {  // in place, as buildProfile turns at a waypoint
        Route turn = r;
        turn.actions.clear();
        turn.start_heading_rad = here.theta_rad;
        turn.headings = {want};
        p = buildProfile(turn, sc_.limits);
      }
      if (end > 0) {
        p.addEvent("actions at waypoint 0", 0);
        p.append(end, 0.0, 0.0, 0.0, 0.0);
      }
    }
  } catch (const RouteError& e) {
    const int w = e.waypoint;
    const std::string node =
        w >= 1 ? nodes_[next + static_cast<std::size_t>(w) - 1].node.id : nodes_[next].node.id;
    return refuse({"noRouteError",
                   std::string("the twin cannot drive on: ") + e.what(),
                   "WARNING",
                   {{"orderId", order_id_}, {"nodeId", node}}});
  }
  const std::vector<double> at_s = arrivals(p, here, sc_.run.dt_s, points);
  targets_.clear();
  for (std::size_t i = next; i < base; ++i) targets_.push_back({i, at_s[i - next]});
  plan_end_ = base - 1;
  // When each action runs in the plan: from the robot's arrival at its waypoint (w: 0 where it
  // stands), or from the start of the waypoint's dwell where its actions hold the robot; an
  // edge's from leaving its start node to reaching its end node.
  std::vector<double> arrive_s(r.waypoints_m.size(), 0.0);
  for (std::size_t w = 1; w < arrive_s.size(); ++w) arrive_s[w] = at_s[w - 1];
  std::vector<double> leave_s = arrive_s;
  for (const ProfileEvent& e : p.events())
    if (e.actions_at >= 0) {
      const auto w = static_cast<std::size_t>(e.actions_at);
      arrive_s[w] = e.t_s;
      leave_s[w] = e.t_s + dwellAt(r, w);
    }
  for (std::size_t w = 0; w < arrive_s.size(); ++w)
    for (const ActionSlot& s : actionSchedule(r, w)) {
      actions_[of[s.action]].start_s = arrive_s[w] + s.start_s;
      actions_[of[s.action]].end_s = arrive_s[w] + s.end_s;
    }
  for (ActionState& a : actions_)
    if (a.edge && unfinished(a))
      a.start_s = *a.edge + 1 < base ? leave_s[*a.edge < next ? 0 : *a.edge - next + 1] : kNever;
  twin_.follow(std::move(p));
  state_due_ = true;
}

void Vehicle::reachNode(std::size_t i) {
  OrderNode& n = nodes_[i];
  n.reached = true;
  last_node_id_ = n.node.id;
  last_node_sequence_ = n.node.sequence_id;
  distance_at_last_node_m_ = twin_.distance();
  if (i > 0) {
    edge_done_[i - 1] = true;
    for (const RouteAction& a : edges_[i - 1].actions) setAction(a.id, "FINISHED");
  }
  if (i > 0 && n.node.x_m) {
    const Pose2 at = mapPose();
    const double off = std::hypot(*n.node.x_m - at.x_m, *n.node.y_m - at.y_m);
    if (n.node.allowed_deviation_xy_m > 0 && off > n.node.allowed_deviation_xy_m)
      errors_.push_back(
          {"nodeMissed",
           "node '" + n.node.id + "' passed " + showNumber(off) +
               " m away, beyond its allowedDeviationXY " +
               showNumber(n.node.allowed_deviation_xy_m) + " m",
           "WARNING",
           {{"nodeId", n.node.id}, {"sequenceId", std::to_string(n.node.sequence_id)}}});
  }
  state_due_ = true;
}

void Vehicle::setAction(const std::string& id, const std::string& status,
                        const std::string& result) {
  for (ActionState& a : actions_)
    if (a.id == id && a.status != "FINISHED" && a.status != "FAILED") {
      a.status = status;
      a.result = result;
      state_due_ = true;
    }
}

void Vehicle::holdActions(bool pause) {
  const double tau = twin_.planTime();
  for (ActionState& a : actions_) {
    if (!(a.node || a.edge) || !unfinished(a)) continue;
    if (a.status == "RUNNING") {
      if (a.end_s < kNever) a.remaining_s = std::max(a.end_s - tau, 0.0);
      if (pause) setAction(a.id, "PAUSED");
    }
    a.start_s = a.end_s = kNever;
  }
}

void Vehicle::updateActions() {
  const double tau = twin_.planTime();
  for (ActionState& a : actions_) {
    if (!unfinished(a)) continue;
    if (a.end_s <= tau) {
      finishAction(a);
    } else if (a.start_s <= tau && a.status != "RUNNING") {
      setAction(a.id, "RUNNING");
    }
  }
}

void Vehicle::finishAction(ActionState& a) {
  a.remaining_s = 0;
  const bool timeless =
      a.blocking != ActionBlocking::None && a.node && !sc_.action_durations_s.count(a.type);
  setAction(a.id, "FINISHED",
            timeless ? "0 s: the scenario's route.action_durations_s gives '" + a.type + "' no time"
                     : "");
}

bool Vehicle::standingForActions() const {
  return std::any_of(actions_.begin(), actions_.end(), [](const ActionState& a) {
    return a.node && a.status == "RUNNING" && a.blocking != ActionBlocking::None;
  });
}

bool Vehicle::newBaseRequest() const {
  // No horizon to release; or paused: the robot stands where the pause stopped it, not at the
  // base's end, and a new base would not move it.
  if (cancelled_ || paused_ || released() >= nodes_.size()) return false;
  const double left_s = std::max(twin_.plan().duration() - twin_.planTime(), 0.0);
  return !braking_ && left_s / opt_.time_scale <= kNewBaseLead_s;
}

void Vehicle::checkProgress() {
  const double tau = twin_.planTime();
  while (!braking_ && !targets_.empty() && targets_.front().at_s <= tau) {
    reachNode(targets_.front().node);
    targets_.erase(targets_.begin());
  }
  if (!braking_) updateActions();
  if (newBaseRequest() != new_base_shown_) {
    new_base_shown_ = !new_base_shown_;
    state_due_ = true;
  }
  if (twin_.saturatedWheel() >= 0 && !twin_.planDone())
    saturated_until_s_ = twin_.time() + kSaturationHold_s;
  const bool saturated = twin_.time() < saturated_until_s_;
  if (saturated != saturation_shown_) {
    saturation_shown_ = saturated;
    state_due_ = true;
  }
  if (!twin_.planDone()) return;
  if (braking_) {  // stopped
    braking_ = false;
    targets_.clear();
    if (!pause_action_.empty()) setAction(pause_action_, "FINISHED");
    pause_action_.clear();
    if (!cancel_action_.empty()) {
      for (ActionState& a : actions_)
        if (unfinished(a) && a.id != cancel_action_) {
          a.status = "FAILED";
          a.result = "the order was cancelled";
        }
      for (OrderNode& n : nodes_) n.reached = true;  // nodeStates and edgeStates empty
      std::fill(edge_done_.begin(), edge_done_.end(), true);
      cancelled_ = true;
      setAction(cancel_action_, "FINISHED");
      cancel_action_.clear();
    }
    state_due_ = true;
    return;
  }
  if (targets_.empty() && !paused_ && orderActive() && !cancelled_) {
    // The plan ended: drive on if an update released more nodes meanwhile.
    std::size_t reached = 0;
    while (reached < nodes_.size() && nodes_[reached].reached) ++reached;
    if (reached < released()) startPlan();
  }
}

void Vehicle::advanceTo(double t_s) {
  while (twin_.time() + 0.5 * sc_.run.dt_s < t_s) {
    const bool was_driving = !twin_.planDone();
    twin_.step();
    checkProgress();
    if (was_driving != !twin_.planDone()) state_due_ = true;
    const double t = twin_.time();
    if (t >= next_visualization_s_) {
      publish("visualization", json{{"agvPosition", position()}, {"velocity", velocity()}});
      next_visualization_s_ = t + opt_.visualization_interval_s * opt_.time_scale;
    }
    if (state_due_ || t >= next_state_s_) publishState();
  }
}

void Vehicle::announce() {
  publish("factsheet", factsheet(), true);
  publishState();
}

void Vehicle::publishState() {
  publish("state", state());
  state_due_ = false;
  next_state_s_ = twin_.time() + opt_.state_interval_s * opt_.time_scale;
}

void Vehicle::receiveInstantActions(const std::string& payload) {
  auto parsed = parseInstantActions(payload);
  if (auto* e = std::get_if<VdaError>(&parsed)) return refuse(*e);
  for (const VdaAction& a : std::get<VdaInstantActions>(parsed).actions) instantAction(a);
  state_due_ = true;
}

void Vehicle::instantAction(const VdaAction& a) {
  ActionState instant;
  instant.id = a.id;
  instant.type = a.type;
  instant.status = "RUNNING";
  actions_.push_back(instant);
  const auto fail = [&](const std::string& why, const std::string& error_type = "") {
    setAction(a.id, "FAILED", why);
    errors_.push_back({error_type.empty() ? "actionError" : error_type,
                       a.type + ": " + why,
                       "WARNING",
                       {{"actionId", a.id}, {"actionType", a.type}}});
  };
  const bool driving = !twin_.planDone();
  if (a.type == "cancelOrder") {
    if (!orderActive() || cancelled_) return fail("no order to cancel", "noOrderToCancel");
    cancel_action_ = a.id;
    holdActions(false);
    if (!braking_) twin_.brake(sc_.limits);
    braking_ = true;
  } else if (a.type == "startPause") {
    if (paused_) return setAction(a.id, "FINISHED", "already paused");
    paused_ = true;
    pause_action_ = a.id;
    holdActions(true);
    if (!braking_) twin_.brake(sc_.limits);
    braking_ = true;
  } else if (a.type == "stopPause") {
    if (!paused_) return setAction(a.id, "FINISHED", "not paused");
    if (braking_) return fail("still braking for the pause");
    paused_ = false;
    if (orderActive() && !cancelled_) startPlan();
    setAction(a.id, "FINISHED");
  } else if (a.type == "startCharging") {
    if (!twin_.modelledBattery()) return fail("the scenario's battery is ideal: nothing to charge");
    if (driving) return fail("the robot is driving; charge at rest");
    twin_.setCharging(true);
    setAction(a.id, "FINISHED",
              "charging at " + showNumber(chargeCurrent(sc_, opt_.charge_current_A)) + " A");
  } else if (a.type == "stopCharging") {
    twin_.setCharging(false);
    setAction(a.id, "FINISHED");
  } else if (a.type == "stateRequest") {
    setAction(a.id, "FINISHED");
  } else if (a.type == "factsheetRequest") {
    setAction(a.id, "FINISHED");
    publish("factsheet", factsheet(), true);
  } else if (a.type == "initPosition") {
    if (orderActive() && !cancelled_) return fail("an order is under way");
    double x = 0, y = 0, theta = 0;
    int given = 0;
    for (const auto& [k, v] : a.number_parameters) {
      if (k == "x") x = v, ++given;
      if (k == "y") y = v, ++given;
      if (k == "theta") theta = v, ++given;
    }
    if (given != 3) return fail("needs the number parameters x, y and theta");
    for (const auto& [k, v] : a.text_parameters) {
      if (k == "mapId") map_id_ = v;
      if (k == "lastNodeId") last_node_id_ = v;
    }
    map_from_twin_ = compose(Pose2{x, y, theta}, inverse(twin_.pose()));
    setAction(a.id, "FINISHED");
  } else {
    fail("not an instant action amrtwin knows");
  }
}

}  // namespace amr
