// amrtwin as a VDA 5050 2.0 vehicle, without the broker: messages in (order, instantActions) as
// text, messages out (connection, state, visualization, factsheet) in an outbox, the twin
// (vehicle/vehicle_twin.h) stepped to a time the caller gives. The MQTT client
// (vehicle/mqtt_client.h) and the command line (cli/vehicle_command.cpp) only carry messages and
// pace the time; everything VDA 5050 says a vehicle does is here, testable with a fake clock.
//  - Orders: a new orderId is accepted when no order is under way and the robot stands within
//    the first node's allowedDeviationXY (else orderError, noRouteError); an update (same orderId,
//    higher orderUpdateId) must begin at the last released node (else orderUpdateError) and
//    extends the base there; a lower orderUpdateId is refused, the same one ignored. A broken or
//    schema-invalid message, a version other than 2.x: validationError. Errors stay in the state
//    until the next accepted order; a refused message changes nothing else.
//  - The base is driven one plan at a time (trajectory/route.h, the scenario's strategy and
//    limits) from where the robot stands through the released nodes; the robot stops at the end of
//    the base if no update has released more by then, and drives on when one does. A node is
//    reached when the commanded path passes it (its closest approach); the robot farther than
//    allowedDeviationXY from it then is a nodeMissed error.
//  - A node's actions take the scenario's route.action_durations_s by actionType (0 s for a type
//    it does not give), scheduled as `amrtwin run` schedules them (trajectory/route.h,
//    actionSchedule): the robot stands for the HARD and SOFT ones, NONE ones run on while it
//    drives; an edge's actions run from leaving its start node until reaching its end node. A
//    pause pauses the running ones (PAUSED) and a resume goes on with what is left of them.
//  - newBaseRequest: the base ends within kNewBaseLead_s (wall), the order has a horizon and the
//    vehicle is not paused.
//  - Instant actions: cancelOrder (the robot brakes at the limits; the order's unfinished actions
//    FAILED; noOrderToCancel without one), startPause/stopPause (brake; drive on from where it
//    stopped), startCharging/stopCharging (only at rest, with a battery model; the charger's
//    current until full), stateRequest, factsheetRequest, initPosition (x, y, theta, mapId,
//    lastNodeId; only with no order under way: the twin's frame is placed on the map there).
//  - A motor at its voltage or current limit while driving is a motorSaturated warning while it
//    lasts (and kSaturationHold_s after).
// Intervals are wall-clock seconds; the twin runs time_scale times faster than the wall clock.
#pragma once

#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "vehicle/vda_order.h"
#include "vehicle/vehicle_twin.h"

namespace amr {

// A motorSaturated warning stays this long [s, twin time] after the last saturated step: long
// enough that a motor at its limit for a few steps a corner does not flood the state topic.
constexpr double kSaturationHold_s = 1.0;
// newBaseRequest is set this long [s, wall clock] before the robot would stop at the end of its
// base: a master control's time to answer (the MQTT round trip and its planning, well under a
// second on a local network, a few seconds for a busy fleet manager).
constexpr double kNewBaseLead_s = 5.0;

struct VehicleOptions {
  std::string interface_name = "uagv", manufacturer, serial;
  TwinBackend backend = TwinBackend::Analytic;
  double time_scale = 1;                  // twin seconds per wall second, [1, 100]
  double visualization_interval_s = 0.1;  // [s] wall
  double state_interval_s = 30;           // [s] wall: a state at least this often
  std::string map_id = "map";             // agvPosition's mapId before an order names one
  double charge_current_A = 0;            // the charger's; 0: half the capacity an hour (0.5 C)
};

struct OutMessage {
  std::string topic, payload;
  bool retain = false;
};

class Vehicle {
 public:
  // now_unix_s: the wall clock when the twin's time is 0 (the messages' timestamps).
  Vehicle(const Scenario& sc, const VehicleOptions& opt, double now_unix_s);

  // The topic <interface>/v2/<manufacturer>/<serial>/<name>.
  std::string topic(const std::string& name) const;
  // A message on subtopic "order" or "instantActions" (others are ignored).
  void receive(const std::string& subtopic, const std::string& payload);
  // Steps the twin up to twin time t_s [s], publishing what falls due on the way.
  void advanceTo(double t_s);
  // After (re)connecting: factsheet and state now (connection ONLINE is the client's).
  void announce();
  nlohmann::json connectionMessage(const std::string& state);  // ONLINE, OFFLINE, ...
  // The last will (CONNECTIONBROKEN) for a connection about to be made: a headerId of its own,
  // or, for a `retry` of an attempt that was never accepted, that attempt's; the time now.
  nlohmann::json connectionWill(bool retry);
  std::vector<OutMessage> takeOutbox();
  // Notes for the terminal since the last call: a blocking action type the scenario gives no
  // time (once a type), as `amrtwin run` notes it.
  std::vector<std::string> takeNotes();

  const VehicleTwin& twin() const { return twin_; }
  nlohmann::json state() const;  // the state message as it would be published now
  double time() const { return twin_.time(); }

 private:
  struct OrderNode {
    Vda5050Node node;
    LegLimits leg_in;  // the edge that arrives here (the first node's unused)
    std::optional<WaypointHeading> heading;
    bool reached = false;
  };
  struct ActionState {
    std::string id, type, status, result;
    ActionBlocking blocking = ActionBlocking::Hard;
    double remaining_s = 0;           // [s] of its duration still to run
    std::optional<std::size_t> node;  // index in nodes_ of the node it belongs to
    std::optional<std::size_t> edge;  // or in edges_ of its edge; neither: an instant action
    double start_s = kNever, end_s = kNever;  // [s] plan time, as the present plan schedules it
  };
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  struct PlanTarget {
    std::size_t node;  // index in nodes_
    double at_s;       // plan time of arrival
  };

  void receiveOrder(const std::string& payload);
  void receiveInstantActions(const std::string& payload);
  void instantAction(const VdaAction& a);
  void acceptNew(VdaOrder o);
  void acceptUpdate(VdaOrder o);
  void refuse(VdaError e);
  void appendNodes(const VdaOrder& o, std::size_t from);
  // The order's actions of nodes_[first_node...] and edges_[first_edge...], WAITING.
  void listActions(std::size_t first_node, std::size_t first_edge);
  // Before a brake: the running actions' time left kept, their schedule dropped; for a pause
  // they are PAUSED (for a cancel they run on until the stop fails them).
  void holdActions(bool pause);
  void updateActions();               // after each step: started and ended by the plan's schedule
  void finishAction(ActionState& a);  // FINISHED, and why when its type was given no time
  static bool unfinished(const ActionState& a);
  bool standingForActions() const;  // a blocking action of the order running
  bool newBaseRequest() const;
  bool orderActive() const;      // base nodes left to reach, or the horizon waiting
  std::size_t released() const;  // base nodes in nodes_
  void startPlan();              // from the robot to the last released node
  void reachNode(std::size_t i);
  void checkProgress();  // after each step
  void setAction(const std::string& id, const std::string& status, const std::string& result = "");
  Pose2 mapPose() const;  // the twin's pose on the map
  double wallTime() const { return twin_.time() / opt_.time_scale; }
  std::string stamp();  // header fields' timestamp now
  nlohmann::json header(const std::string& topic);
  nlohmann::json header(long long id);
  void publish(const std::string& name, const nlohmann::json& body, bool retain = false);
  void publishState();
  nlohmann::json factsheet();
  nlohmann::json position() const;
  nlohmann::json velocity() const;
  std::vector<VdaError> errors() const;

  const Scenario& sc_;
  VehicleOptions opt_;
  VehicleTwin twin_;
  double epoch_unix_s_;
  std::map<std::string, long long> header_ids_;
  long long will_header_id_ = -1;  // the last will's, kept for retries
  std::vector<OutMessage> outbox_;
  std::vector<std::string> notes_;
  std::set<std::string> timeless_noted_;  // the action types noted given no time
  // The map's frame: map pose = map_from_twin_ ∘ twin pose (initPosition moves it).
  Pose2 map_from_twin_;
  std::string map_id_;
  // The order.
  std::string order_id_;
  long long update_id_ = 0;
  std::vector<OrderNode> nodes_;    // base and horizon, in sequence
  std::vector<Vda5050Edge> edges_;  // edges_[i] from nodes_[i] to nodes_[i + 1]
  std::vector<bool> edge_done_;
  std::string last_node_id_;
  long long last_node_sequence_ = 0;
  double distance_at_last_node_m_ = 0;
  std::vector<PlanTarget> targets_;  // the plan's nodes not reached yet, first first
  std::size_t plan_end_ = 0;         // index of the node the plan ends at
  bool paused_ = false, braking_ = false, cancelled_ = false;
  std::string pause_action_, cancel_action_;  // running until the brake ends
  std::vector<ActionState> actions_;
  std::vector<VdaError> errors_;
  double saturated_until_s_ = -1;
  bool saturation_shown_ = false, new_base_shown_ = false;
  bool state_due_ = true;
  double next_visualization_s_ = 0, next_state_s_ = 0;  // twin time
};

}  // namespace amr
