// The VDA 5050 vehicle without a broker (vehicle/vehicle.h): orders and instant actions fed as
// text, the twin stepped on its own clock, the state read back.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../io/temp_dir.h"
#include "common/angles.h"
#include "loop/analytic_backend.h"
#include "scenario/scenario.h"
#include "vehicle/vehicle.h"

using namespace amr;
using json = nlohmann::json;

namespace {

const std::string kWorlds = AMRTWIN_SOURCE_DIR "/worlds/";
// The vehicle drives the order with the run's own control step and battery step for step, from
// rest (standing before the order costs nothing: no current flows at rest): its SoC equals the
// run's, measured bit for bit; this allows the rounding of the state's percent (x100, /100).
constexpr double kSameSoc = 1e-12;

const Scenario& scenario() {
  static const Scenario sc = loadScenario(kWorlds + "vehicle_serpentine.yaml");
  return sc;
}

// The vehicle's scenario with route.action_durations_s given (its files found from a scratch copy).
Scenario scenarioWithDurations(const std::string& durations) {
  const test::TempDir dir("vehicle-actions");
  std::ifstream f(kWorlds + "vehicle_serpentine.yaml");
  std::stringstream text;
  text << f.rdbuf();
  std::string y = text.str();
  for (const char* rel : {"../urdf/amr_skid4.urdf", "../urdf/motors/"})
    y = test::replaced(y, rel, kWorlds + rel);
  y = test::replaced(
      y, "vda5050_order: orders/",
      "action_durations_s: " + durations + "\n  vda5050_order: " + kWorlds + "orders/");
  return loadScenario(dir.write("s.yaml", y));
}

json shippedOrder() {
  std::ifstream f(kWorlds + "orders/route_serpentine.json");
  json o = json::parse(f);
  o["serialNumber"] = "S1";
  return o;
}

Vehicle makeVehicle(const Scenario& sc = scenario()) {
  VehicleOptions opt;
  opt.manufacturer = "amrtwin";
  opt.serial = "S1";
  opt.time_scale = 1;
  return Vehicle(sc, opt, 1.8e9);
}

// Steps until the state has nothing left to drive (or a time bound), in 1 s slices.
void driveOut(Vehicle& v, double max_s = 300) {
  while (v.time() < max_s) {
    v.advanceTo(v.time() + 1.0);
    if (!v.state()["driving"].get<bool>()) break;
  }
}

bool hasError(const json& state, const std::string& type) {
  for (const json& e : state["errors"])
    if (e["errorType"] == type) return true;
  return false;
}

std::string actionStatus(const json& state, const std::string& id) {
  for (const json& a : state["actionStates"])
    if (a["actionId"] == id) return a["actionStatus"];
  return "";
}

// Steps in `slice_s` slices until action `id` has `status` (or a time bound); the time then.
double stepUntil(Vehicle& v, const std::string& id, const std::string& status,
                 double slice_s = 0.01, double max_s = 300) {
  while (v.time() < max_s && actionStatus(v.state(), id) != status) v.advanceTo(v.time() + slice_s);
  return v.time();
}

json instant(const std::string& id, const std::string& type, json params = json::array()) {
  json a{{"actionId", id}, {"actionType", type}, {"blockingType", "HARD"}};
  if (!params.empty()) a["actionParameters"] = params;
  return json{{"headerId", 1},        {"timestamp", "2026-12-22T06:00:00.000Z"},
              {"version", "2.0.0"},   {"manufacturer", "amrtwin"},
              {"serialNumber", "S1"}, {"actions", {a}}};
}

// The order with its base cut after `base_nodes` nodes (the rest the horizon).
json cutBase(json o, int base_nodes) {
  int seen = 0;
  long long last_base_seq = 0;
  for (json& n : o["nodes"]) {
    n["released"] = seen++ < base_nodes;
    if (n["released"]) last_base_seq = n["sequenceId"];
  }
  for (json& e : o["edges"]) e["released"] = e["sequenceId"].get<long long>() < last_base_seq;
  return o;
}

// The update that releases the rest: from the old base's last node on, everything released.
json releaseFrom(json o, int first_node, long long update_id) {
  json nodes = json::array(), edges = json::array();
  const long long from_seq = o["nodes"][first_node]["sequenceId"];
  for (json n : o["nodes"])
    if (n["sequenceId"].get<long long>() >= from_seq) nodes.push_back(n);
  for (json e : o["edges"])
    if (e["sequenceId"].get<long long>() > from_seq) edges.push_back(e);
  o["nodes"] = nodes;
  o["edges"] = edges;
  o["orderUpdateId"] = update_id;
  return o;
}

}  // namespace

TEST_CASE("the shipped order driven as a vehicle costs what amrtwin run says", "[vehicle]") {
  Vehicle v = makeVehicle();
  v.advanceTo(100.5);  // standing first: the battery and the twin at rest
  v.receive("order", shippedOrder().dump());
  json s = v.state();
  CHECK(s["orderId"] == "serpentine-1");
  CHECK(s["lastNodeId"] == "dock");
  CHECK(s["driving"] == true);
  CHECK(s["errors"].empty());
  // Every node's position when it is reached, against its allowedDeviationXY.
  const json order = shippedOrder();
  std::string last = "dock";
  double worst_m = 0;
  while (v.time() < 300 && v.state()["driving"].get<bool>()) {
    v.advanceTo(v.time() + 0.01);
    const json st = v.state();
    if (st["lastNodeId"] != last) {
      last = st["lastNodeId"];
      for (const json& n : order["nodes"])
        if (n["nodeId"] == last)
          worst_m = std::max(worst_m, std::hypot(st["agvPosition"]["x"].get<double>() -
                                                     n["nodePosition"]["x"].get<double>(),
                                                 st["agvPosition"]["y"].get<double>() -
                                                     n["nodePosition"]["y"].get<double>()));
    }
  }
  s = v.state();
  CHECK(s["lastNodeId"] == "pick_station");
  CHECK(s["lastNodeSequenceId"] == 18);
  REQUIRE(s["nodeStates"].size() == 1);  // the horizon's node, waiting for an update
  CHECK(s["nodeStates"][0]["nodeId"] == "outfeed");
  CHECK(s["errors"].empty());
  CHECK(worst_m < 0.05);  // the order's allowedDeviationXY

  RunConfig cfg = scenario().run;
  cfg.log_time_series = false;
  cfg.variant = Variant::Extended;
  const BackendResult run = runAnalytic(cfg);
  const double soc = s["batteryState"]["batteryCharge"].get<double>() / 100.0;
  CHECK(soc < scenario().run.battery.model.initial_soc - 1e-4);  // it did drain
  INFO("vehicle " << soc << " run " << run.battery.soc_end << " t " << v.time() << " run t "
                  << run.duration_s);
  CHECK(std::abs(soc - run.battery.soc_end) < kSameSoc);
}

TEST_CASE("a broken, schema-invalid or foreign order changes nothing but the errors", "[vehicle]") {
  Vehicle v = makeVehicle();
  v.receive("order", "{\"orderId\": \"x\", \"nodes\": [");
  json s = v.state();
  CHECK(hasError(s, "validationError"));
  CHECK(s["orderId"] == "");
  CHECK(s["driving"] == false);

  json o = shippedOrder();
  o["version"] = "3.0.0";
  v.receive("order", o.dump());
  CHECK(v.state()["orderId"] == "");
  CHECK(v.state()["errors"].size() == 2);

  o = shippedOrder();
  o["nodes"][1]["nodePosition"]["z"] = 1;  // a field the schema does not know
  v.receive("order", o.dump());
  CHECK(v.state()["errors"].size() == 3);

  o = shippedOrder();
  o["serialNumber"] = "another";
  v.receive("order", o.dump());
  CHECK(v.state()["errors"].size() == 3);  // not ours: ignored
  CHECK(v.state()["orderId"] == "");

  v.receive("order", shippedOrder().dump());  // a good one clears the errors
  CHECK(v.state()["orderId"] == "serpentine-1");
  CHECK(v.state()["errors"].empty());
}

TEST_CASE("an order is refused where the robot does not stand, or while another runs",
          "[vehicle]") {
  Vehicle v = makeVehicle();
  json o = shippedOrder();
  o["nodes"][0]["nodePosition"]["x"] = 1.0;
  o["edges"][0]["maxSpeed"] = 1.0;
  v.receive("order", o.dump());
  CHECK(hasError(v.state(), "noRouteError"));
  CHECK(v.state()["orderId"] == "");

  v.receive("order", shippedOrder().dump());
  o = shippedOrder();
  o["orderId"] = "other";
  v.receive("order", o.dump());
  CHECK(hasError(v.state(), "orderError"));
  CHECK(v.state()["orderId"] == "serpentine-1");
}

TEST_CASE("an order update is stitched at the last released node", "[vehicle]") {
  Vehicle v = makeVehicle();
  v.receive("order", cutBase(shippedOrder(), 4).dump());
  // The base's end more than kNewBaseLead_s ahead: no request yet.
  CHECK(v.state()["newBaseRequest"] == false);
  driveOut(v);
  json s = v.state();
  CHECK(s["lastNodeId"] == "aisle2_west");  // the base's end: stopped, waiting
  CHECK(s["newBaseRequest"] == true);
  CHECK(s["nodeStates"].size() == 7);

  json bad = releaseFrom(shippedOrder(), 2, 1);  // begins at a node already passed
  v.receive("order", bad.dump());
  CHECK(hasError(v.state(), "orderUpdateError"));
  CHECK(v.state()["orderUpdateId"] == 0);

  v.receive("order", releaseFrom(shippedOrder(), 3, 2).dump());
  CHECK(v.state()["orderUpdateId"] == 2);
  CHECK(v.state()["driving"] == true);
  driveOut(v);
  s = v.state();
  CHECK(s["lastNodeId"] == "pick_station");
  CHECK(s["newBaseRequest"] == true);  // standing at the base's end, outfeed still the horizon

  v.receive("order", releaseFrom(shippedOrder(), 3, 1).dump());  // older than the one applied
  CHECK(v.state()["orderUpdateId"] == 2);
}

TEST_CASE("each connection's last will has a headerId of its own, a retry's the same",
          "[vehicle]") {
  Vehicle v = makeVehicle();
  const json first = v.connectionWill(false);
  CHECK(first["connectionState"] == "CONNECTIONBROKEN");
  CHECK(first["headerId"] == 0);
  v.advanceTo(2.0);
  const json retry = v.connectionWill(true);  // the first attempt never accepted
  CHECK(retry["headerId"] == 0);
  CHECK(retry["timestamp"].get<std::string>() > first["timestamp"].get<std::string>());
  CHECK(v.connectionMessage("ONLINE")["headerId"] == 1);
  v.advanceTo(4.0);
  const json again = v.connectionWill(false);  // a reconnection after a connected spell
  CHECK(again["headerId"] == 2);
  CHECK(again["timestamp"].get<std::string>() > retry["timestamp"].get<std::string>());
}

TEST_CASE("no newBaseRequest while paused, at the base's end or on the way", "[vehicle]") {
  Vehicle v = makeVehicle();
  v.receive("order", cutBase(shippedOrder(), 4).dump());
  driveOut(v);
  REQUIRE(v.state()["lastNodeId"] == "aisle2_west");  // standing at the base's end
  REQUIRE(v.state()["newBaseRequest"] == true);
  v.receive("instantActions", instant("p1", "startPause").dump());
  v.advanceTo(v.time() + 2.0);
  CHECK(v.state()["paused"] == true);
  CHECK(v.state()["newBaseRequest"] == false);
  v.receive("instantActions", instant("p2", "stopPause").dump());
  v.advanceTo(v.time() + 0.1);
  CHECK(v.state()["newBaseRequest"] == true);  // waiting at the base's end again

  Vehicle w = makeVehicle();
  w.receive("order", cutBase(shippedOrder(), 2).dump());  // the base's end a few seconds away
  w.advanceTo(1.0);
  w.receive("instantActions", instant("p3", "startPause").dump());
  for (double t = 1.0; t < 20.0; t += 0.5) {
    w.advanceTo(t);
    INFO("t = " << t);
    CHECK(w.state()["newBaseRequest"] == false);
  }
}

TEST_CASE("pause and resume, cancel", "[vehicle]") {
  Vehicle v = makeVehicle();
  v.receive("order", shippedOrder().dump());
  v.advanceTo(3.0);
  v.receive("instantActions", instant("p1", "startPause").dump());
  v.advanceTo(6.0);
  json s = v.state();
  CHECK(s["paused"] == true);
  CHECK(s["driving"] == false);
  CHECK(actionStatus(s, "p1") == "FINISHED");
  const double x = s["agvPosition"]["x"];
  v.advanceTo(8.0);
  CHECK(v.state()["agvPosition"]["x"].get<double>() == Approx(x).margin(1e-3));  // stays put

  v.receive("instantActions", instant("p2", "stopPause").dump());
  CHECK(v.state()["paused"] == false);
  v.advanceTo(12.0);
  CHECK(v.state()["driving"] == true);
  v.receive("instantActions", instant("c1", "cancelOrder").dump());
  v.advanceTo(16.0);
  s = v.state();
  CHECK(actionStatus(s, "c1") == "FINISHED");
  CHECK(s["nodeStates"].empty());
  CHECK(s["edgeStates"].empty());
  CHECK(s["driving"] == false);
  CHECK(s["orderId"] == "serpentine-1");

  v.receive("instantActions", instant("c2", "cancelOrder").dump());
  CHECK(actionStatus(v.state(), "c2") == "FAILED");
  CHECK(hasError(v.state(), "noOrderToCancel"));
}

TEST_CASE("charging at rest raises the charge, not while driving", "[vehicle]") {
  Vehicle v = makeVehicle();
  v.receive("order", cutBase(shippedOrder(), 2).dump());
  v.advanceTo(2.0);
  v.receive("instantActions", instant("ch0", "startCharging").dump());
  CHECK(actionStatus(v.state(), "ch0") == "FAILED");
  driveOut(v);
  const double before = v.state()["batteryState"]["batteryCharge"];
  v.receive("instantActions", instant("ch1", "startCharging").dump());
  CHECK(actionStatus(v.state(), "ch1") == "FINISHED");
  v.advanceTo(v.time() + 60);
  json s = v.state();
  CHECK(s["batteryState"]["charging"] == true);
  // 0.5 C for 60 s: 60/7200 of the capacity, 0.83 % (the pack's charge efficiency below 1).
  const double gained = s["batteryState"]["batteryCharge"].get<double>() - before;
  CHECK(gained > 0.7);
  CHECK(gained < 0.84);
  v.receive("instantActions", instant("ch2", "stopCharging").dump());
  CHECK(v.state()["batteryState"]["charging"] == false);
}

TEST_CASE("initPosition places the twin on the map, unknown actions fail", "[vehicle]") {
  Vehicle v = makeVehicle();
  v.receive("instantActions", instant("i1", "initPosition",
                                      {{{"key", "x"}, {"value", 2.0}},
                                       {{"key", "y"}, {"value", -1.0}},
                                       {{"key", "theta"}, {"value", 1.0}},
                                       {{"key", "mapId"}, {"value", "hall"}},
                                       {{"key", "lastNodeId"}, {"value", "n7"}}})
                                  .dump());
  json s = v.state();
  CHECK(actionStatus(s, "i1") == "FINISHED");
  CHECK(s["agvPosition"]["x"].get<double>() == Approx(2.0));
  CHECK(s["agvPosition"]["y"].get<double>() == Approx(-1.0));
  CHECK(s["agvPosition"]["theta"].get<double>() == Approx(1.0));
  CHECK(s["agvPosition"]["mapId"] == "hall");
  CHECK(s["lastNodeId"] == "n7");
  v.receive("instantActions", instant("u1", "fly").dump());
  CHECK(actionStatus(v.state(), "u1") == "FAILED");
  v.receive("instantActions", "[1, 2");
  CHECK(hasError(v.state(), "validationError"));
}

TEST_CASE("the vehicle publishes state on events and visualization at its interval", "[vehicle]") {
  Vehicle v = makeVehicle();
  v.announce();
  std::vector<OutMessage> out = v.takeOutbox();
  REQUIRE(out.size() == 2);
  CHECK(out[0].topic == "uagv/v2/amrtwin/S1/factsheet");
  CHECK(out[1].topic == "uagv/v2/amrtwin/S1/state");
  // urdf/amr_skid4.urdf: the chassis box 0.36 x 0.20 x 0.10 m centred 0.03 m above the axles,
  // the wheel spheres (r 0.06 m) at x ±0.10, y ±0.14: 0.36 long (the box), 0.40 wide (the
  // wheels), 0.14 high (a wheel's bottom to the box's top).
  const json physical = json::parse(out[0].payload)["physicalParameters"];
  CHECK(physical["length"].get<double>() == Approx(0.36).margin(1e-12));
  CHECK(physical["width"].get<double>() == Approx(0.40).margin(1e-12));
  CHECK(physical["heightMax"].get<double>() == Approx(0.14).margin(1e-12));
  v.advanceTo(1.0);
  int vis = 0, state = 0;
  for (const OutMessage& m : v.takeOutbox()) {
    vis += m.topic == "uagv/v2/amrtwin/S1/visualization";
    state += m.topic == "uagv/v2/amrtwin/S1/state";
  }
  CHECK(vis == 10);   // 10 Hz
  CHECK(state == 0);  // nothing happened, and 30 s have not passed
  v.receive("order", shippedOrder().dump());
  v.advanceTo(1.01);
  state = 0;
  for (const OutMessage& m : v.takeOutbox()) state += m.topic == "uagv/v2/amrtwin/S1/state";
  CHECK(state == 1);
}

TEST_CASE(
    "a node's actions take the scenario's time, as amrtwin run gives it, and a pause holds them",
    "[vehicle]") {
  // One step of the twin and one slice of the test loop: when a status change is seen [s].
  constexpr double kSlice_s = 0.01;
  const Scenario sc = scenarioWithDurations("{drop: 4.0}");
  Vehicle v = makeVehicle(sc);
  json order = shippedOrder();
  // An edge's action runs from leaving its start node to reaching its end node.
  json& last_edge = order["edges"][order["edges"].size() - 2];  // the last one is the horizon's
  REQUIRE(last_edge["edgeId"] == "aisle5_west-pick_station");
  last_edge["actions"] =
      json::array({{{"actionId", "light-1"}, {"actionType", "light"}, {"blockingType", "NONE"}}});
  v.receive("order", order.dump());
  const double on_edge = stepUntil(v, "light-1", "RUNNING", kSlice_s);
  CHECK(v.state()["driving"] == true);
  CHECK(actionStatus(v.state(), "drop-1") == "WAITING");
  const double started = stepUntil(v, "drop-1", "RUNNING", kSlice_s);
  CHECK(started > on_edge);
  json s = v.state();
  CHECK(actionStatus(s, "light-1") == "FINISHED");
  CHECK(s["lastNodeId"] == "pick_station");
  CHECK(s["driving"] == false);  // standing for a HARD action
  const double finished = stepUntil(v, "drop-1", "FINISHED", kSlice_s);
  CHECK(finished - started == Approx(4.0).margin(kSlice_s + sc.run.dt_s));
  // The same charge as `amrtwin run` of the scenario, whose profile holds the robot for the drop.
  RunConfig cfg = sc.run;
  cfg.log_time_series = false;
  cfg.variant = Variant::Extended;
  const BackendResult run = runAnalytic(cfg);
  CHECK(run.duration_s == Approx(finished).margin(kSlice_s + sc.run.dt_s));
  const double soc = v.state()["batteryState"]["batteryCharge"].get<double>() / 100.0;
  CHECK(std::abs(soc - run.battery.soc_end) < kSameSoc);

  // Paused 1 s into the drop for 5 s: PAUSED, then the 3 s left after the resume.
  Vehicle w = makeVehicle(sc);
  w.receive("order", shippedOrder().dump());
  const double t0 = stepUntil(w, "drop-1", "RUNNING", kSlice_s);
  w.advanceTo(t0 + 1.0);
  w.receive("instantActions", instant("p1", "startPause").dump());
  w.advanceTo(t0 + 6.0);
  CHECK(actionStatus(w.state(), "drop-1") == "PAUSED");
  w.receive("instantActions", instant("p2", "stopPause").dump());
  w.advanceTo(w.time() + 2 * kSlice_s);
  CHECK(actionStatus(w.state(), "drop-1") == "RUNNING");
  const double resumed = w.time();
  const double done = stepUntil(w, "drop-1", "FINISHED", kSlice_s);
  CHECK(done - resumed == Approx(3.0).margin(3 * kSlice_s));
}

TEST_CASE("a one-node order turns the robot to the node's heading, then runs its actions",
          "[vehicle]") {
  // Standing at the dock (0, 0) facing +x; the node there asks a quarter turn and a HARD pick,
  // which the default scenario gives no time.
  Vehicle v = makeVehicle();
  json o = shippedOrder();
  o["orderId"] = "turn-1";
  o["edges"] = json::array();
  json node = o["nodes"][0];
  node["nodePosition"]["theta"] = kPi / 2;
  node["nodePosition"]["allowedDeviationTheta"] = 0.05;
  node["actions"] = {{{"actionId", "p1"}, {"actionType", "pick"}, {"blockingType", "HARD"}}};
  o["nodes"] = {node};
  v.receive("order", o.dump());
  CHECK(v.state()["driving"] == true);
  driveOut(v, 30);
  const json s = v.state();
  CHECK(s["errors"].empty());
  CHECK(s["agvPosition"]["theta"].get<double>() == Approx(kPi / 2).margin(0.05));
  CHECK(actionStatus(s, "p1") == "FINISHED");
  bool said_why = false;
  for (const json& a : s["actionStates"])
    if (a["actionId"] == "p1")
      said_why = a.value("resultDescription", "").find("no time") != std::string::npos;
  CHECK(said_why);
  const std::vector<std::string> notes = v.takeNotes();  // once, for the terminal
  REQUIRE(notes.size() == 1);
  CHECK(notes[0].find("'pick'") != std::string::npos);
  CHECK(v.takeNotes().empty());
}
