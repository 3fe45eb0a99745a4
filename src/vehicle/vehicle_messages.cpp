// The messages a Vehicle publishes (vehicle/vehicle.h): header, state, visualization, factsheet,
// connection, as the VDA 5050 2.0.0 schemas give them (tests/data/vda5050_schemas/).
#include <cmath>
#include <ctime>

#include "common/angles.h"
#include "model/shape_bounds.h"
#include "vehicle/vehicle.h"

namespace amr {
namespace {

using json = nlohmann::json;

constexpr const char* kProtocolVersion = "2.0.0";
constexpr double kSecondsPerHour = 3600.0;

// ISO 8601 UTC with milliseconds, as the schemas' examples: 2026-12-22T06:00:00.000Z.
std::string isoTime(double unix_s) {
  const double whole = std::floor(unix_s);
  const std::time_t t = static_cast<std::time_t>(whole);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[96];  // room for any int the fields could hold (-Wformat-truncation)
  const int ms = std::min(999, static_cast<int>(std::lround((unix_s - whole) * 1000.0)));
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buf;
}

json references(const std::vector<std::pair<std::string, std::string>>& refs) {
  json out = json::array();
  for (const auto& [k, v] : refs) out.push_back({{"referenceKey", k}, {"referenceValue", v}});
  return out;
}

}  // namespace

std::string Vehicle::stamp() { return isoTime(epoch_unix_s_ + wallTime()); }

json Vehicle::header(const std::string& name) { return header(header_ids_[name]++); }

json Vehicle::header(long long id) {
  return {{"headerId", id},
          {"timestamp", stamp()},
          {"version", kProtocolVersion},
          {"manufacturer", opt_.manufacturer},
          {"serialNumber", opt_.serial}};
}

void Vehicle::publish(const std::string& name, const json& body, bool retain) {
  json m = header(name);
  m.update(body);
  outbox_.push_back({topic(name), m.dump(), retain});
}

json Vehicle::connectionMessage(const std::string& state) {
  json m = header("connection");
  m["connectionState"] = state;
  return m;
}

json Vehicle::connectionWill(bool retry) {
  if (!retry || will_header_id_ < 0) will_header_id_ = header_ids_["connection"]++;
  json m = header(will_header_id_);
  m["connectionState"] = "CONNECTIONBROKEN";
  return m;
}

json Vehicle::position() const {
  const Pose2 p = mapPose();
  // The twin knows where it is: a localisation score of 1 and no deviation.
  return {{"x", p.x_m},
          {"y", p.y_m},
          {"theta", wrapAngle(p.theta_rad)},
          {"mapId", map_id_},
          {"positionInitialized", true},
          {"localizationScore", 1.0},
          {"deviationRange", 0.0}};
}

json Vehicle::velocity() const {
  const Twist t = twin_.twist();  // the vehicle's own axes, as VDA 5050 gives velocity
  return {{"vx", t.v_m_s}, {"vy", t.v_lateral_m_s}, {"omega", t.w_rad_s}};
}

std::vector<VdaError> Vehicle::errors() const {
  std::vector<VdaError> out = errors_;
  if (saturation_shown_)
    out.push_back({"motorSaturated",
                   "a motor ran at its driver's voltage or current limit: the robot may fall "
                   "behind its command",
                   "WARNING",
                   {}});
  return out;
}

json Vehicle::state() const {
  json s;
  s["orderId"] = order_id_;
  s["orderUpdateId"] = update_id_;
  s["lastNodeId"] = last_node_id_;
  s["lastNodeSequenceId"] = last_node_sequence_;
  json nodes = json::array(), edges = json::array();
  for (const OrderNode& n : nodes_) {
    if (n.reached) continue;
    json j{
        {"nodeId", n.node.id}, {"sequenceId", n.node.sequence_id}, {"released", n.node.released}};
    if (n.node.x_m)
      j["nodePosition"] = {{"x", *n.node.x_m},
                           {"y", *n.node.y_m},
                           {"theta", n.node.theta_rad.value_or(0.0)},
                           {"mapId", n.node.map_id}};
    nodes.push_back(j);
  }
  for (std::size_t i = 0; i < edges_.size(); ++i)
    if (!edge_done_[i])
      edges.push_back({{"edgeId", edges_[i].id},
                       {"sequenceId", edges_[i].sequence_id},
                       {"released", edges_[i].released}});
  s["nodeStates"] = nodes;
  s["edgeStates"] = edges;
  s["agvPosition"] = position();
  s["velocity"] = velocity();
  s["driving"] = !twin_.planDone() && !standingForActions();
  s["paused"] = paused_;
  s["newBaseRequest"] = newBaseRequest();
  s["distanceSinceLastNode"] = twin_.distance() - distance_at_last_node_m_;
  json actions = json::array();
  for (const ActionState& a : actions_) {
    json j{{"actionId", a.id}, {"actionType", a.type}, {"actionStatus", a.status}};
    if (!a.result.empty()) j["resultDescription"] = a.result;
    actions.push_back(j);
  }
  s["actionStates"] = actions;
  json battery{{"batteryCharge", 100.0 * twin_.soc()},
               {"batteryVoltage", twin_.voltage()},
               {"charging", twin_.charging()}};
  // The reach at the charge drawn per metre so far [m]: what is left over that rate.
  if (twin_.modelledBattery() && twin_.distance() > 1.0 && twin_.chargeDrawn() > 0) {
    const double left_As = twin_.soc() * sc_.run.battery.model.capacity_Ah * kSecondsPerHour;
    s["batteryState"]["reach"] =
        static_cast<long long>(left_As / (twin_.chargeDrawn() / twin_.distance()));
  }
  s["batteryState"].update(battery);
  json errs = json::array();
  for (const VdaError& e : errors()) {
    json j{{"errorType", e.type}, {"errorLevel", e.level}, {"errorDescription", e.description}};
    if (!e.references.empty()) j["errorReferences"] = references(e.references);
    errs.push_back(j);
  }
  s["errors"] = errs;
  s["operatingMode"] = "AUTOMATIC";
  s["safetyState"] = {{"eStop", "NONE"}, {"fieldViolation", false}};
  return s;
}

json Vehicle::factsheet() {
  const RobotModel& r = sc_.run.robot;
  const MotionLimits& lim = sc_.limits;
  const Eigen::AlignedBox3d body = collisionBounds(sc_.urdf_description);
  // Without collision geometry (the wheels' would be there): the wheels' centres and radii.
  const Eigen::Vector3d size =
      body.isEmpty()
          ? Eigen::Vector3d(r.wheelbase_m + 2 * r.wheel_radius_m, r.track_m, 2 * r.wheel_radius_m)
          : Eigen::Vector3d(body.sizes());
  json wheels = json::array();
  for (const WheelInfo& w : r.wheels)
    wheels.push_back({{"type", "DRIVE"},
                      {"isActiveDriven", true},
                      {"isActiveSteered", false},
                      {"position", {{"x", w.p_B_m.x()}, {"y", w.p_B_m.y()}, {"theta", 0.0}}},
                      {"diameter", 2 * w.radius_m},
                      {"width", 0.0}});
  json actions = json::array();
  for (const char* a : {"cancelOrder", "startPause", "stopPause", "startCharging", "stopCharging",
                        "stateRequest", "factsheetRequest", "initPosition"})
    actions.push_back({{"actionType", a}, {"actionScopes", {"INSTANT"}}});
  return {{"typeSpecification",
           {{"seriesName", sc_.run.name},
            {"seriesDescription",
             "amrtwin's digital twin of a skid-steer robot (" + sc_.urdf_path + ")"},
            {"agvKinematic", "DIFF"},
            {"agvClass", "CARRIER"},
            {"maxLoadMass", 0.0},
            {"localizationTypes", {"NATURAL"}},
            {"navigationTypes", {"AUTONOMOUS"}}}},
          // The scenario's motion limits; the footprint the URDF's collision geometry spans,
          // the wheels included (the robot stands on its lowest point).
          {"physicalParameters",
           {{"speedMin", 0.0},
            {"speedMax", lim.v_max_m_s},
            {"accelerationMax", lim.a_max_m_s2},
            {"decelerationMax", lim.a_max_m_s2},
            {"heightMax", size.z()},
            {"width", size.y()},
            {"length", size.x()}}},
          {"protocolLimits",
           {{"maxStringLens", json::object()},
            {"maxArrayLens", json::object()},
            {"timing",
             {{"minOrderInterval", 0.0},
              {"minStateInterval", 0.0},
              {"defaultStateInterval", opt_.state_interval_s},
              {"visualizationInterval", opt_.visualization_interval_s}}}}},
          {"protocolFeatures", {{"optionalParameters", json::array()}, {"agvActions", actions}}},
          {"agvGeometry", {{"wheelDefinitions", wheels}}},
          {"loadSpecification", json::object()}};
}

}  // namespace amr
