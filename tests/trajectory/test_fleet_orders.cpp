// VDA 5050 orders as fleet managers send them: an edge driven backwards, an order of one node (a
// turn or an action in place), and actions that hold the robot for the time the scenario gives
// their type.
#include <catch2/catch.hpp>
#include <cmath>

#include "../io/temp_dir.h"
#include "common/input_error.h"
#include "io/vda5050_order.h"
#include "route_test_files.h"
#include "scenario/scenario.h"
#include "trajectory/commanded_path.h"
#include "trajectory/mission_profile.h"

using namespace amr;
using namespace amr::test;

namespace {
const MotionLimits kLimits{0.3, 0.3, 2.7, 4.0};

double headingError(double a, double b) { return std::remainder(a - b, 2 * M_PI); }

// The smallest and largest commanded speed over a time window.
std::pair<double, double> speedRange(const Profile& p, double t0, double t1) {
  double lo = 0, hi = 0;
  for (double t = t0; t <= t1; t += 1e-3) {
    lo = std::min(lo, p.sample(t).v_m_s);
    hi = std::max(hi, p.sample(t).v_m_s);
  }
  return {lo, hi};
}

// A two-node order: dock (0, 0) to bay (2, 0), the edge's orientation and the nodes' actions
// given.
std::string twoNodeOrder(const std::string& edge_extra, const std::string& bay_actions) {
  return R"({"version": "2.0.0", "orderId": "o", "orderUpdateId": 0,
  "nodes": [
    {"nodeId": "dock", "sequenceId": 0, "released": true,
     "nodePosition": {"x": 0, "y": 0, "theta": 0, "mapId": "m"}, "actions": []},
    {"nodeId": "bay", "sequenceId": 2, "released": true,
     "nodePosition": {"x": 2, "y": 0, "mapId": "m"}, "actions": [)" +
         bay_actions + R"(]}],
  "edges": [
    {"edgeId": "e", "sequenceId": 1, "released": true, "startNodeId": "dock", "endNodeId": "bay",
     "actions": [])" +
         edge_extra + R"(}]})";
}

const std::string kPick = R"({"actionType": "pick", "actionId": "p1", "blockingType": "HARD"})";
}  // namespace

TEST_CASE("an edge with orientation pi is driven backwards: the robot faces away and reverses") {
  const test::TempDir dir("order");
  const std::string path =
      dir.write("back.json",
                twoNodeOrder(R"(, "orientation": 3.14159, "orientationType": "TANGENTIAL")", ""));
  Route r = readVda5050Order(path).route;
  REQUIRE(r.legs.size() == 1);
  CHECK(r.legs[0].backwards);
  // The dock's theta is 0 (facing the bay), so it turns half a turn before it backs off...
  CHECK(startHeading(r) == 0.0);
  const Profile p = buildProfile(r, kLimits);
  REQUIRE(p.events().size() >= 2);
  CHECK(p.events()[1].label == "heading at waypoint 0");
  // ...then drives at negative speed only, and ends on the bay facing the dock.
  const double t_drive = p.duration() - 2 * 0.3 / 0.3 - (2 - 0.3 * 0.3 / 0.3) / 0.3;
  const auto [lo, hi] = speedRange(p, t_drive, p.duration());
  CHECK(lo == Approx(-0.3).epsilon(kClosedForm));
  CHECK(hi == 0.0);
  const Pose2 end = integrateCommand(p, {0, 0, startHeading(r)}, 1e-4);
  CHECK(std::hypot(end.x_m - 2, end.y_m) < kClosure_m);
  CHECK(headingError(end.theta_rad, M_PI) == Approx(0).margin(kHeadingClosure_rad));
  CHECK(headingError(endHeading(r), M_PI) == Approx(0).margin(kClosedForm));

  // GLOBAL: pi is the edge's heading (+x) plus a half turn, so backwards too; 0 is forwards.
  r = readVda5050Order(
          dir.write("g.json",
                    twoNodeOrder(R"(, "orientation": -3.14159, "orientationType": "GLOBAL")", "")))
          .route;
  CHECK(r.legs[0].backwards);
  r = readVda5050Order(
          dir.write("f.json",
                    twoNodeOrder(R"(, "orientation": 0, "orientationType": "GLOBAL")", "")))
          .route;
  CHECK_FALSE(r.legs[0].backwards);
  // Pi as fleet managers write it (2 decimals, 1.6e-3 rad off) is backwards; 0.1 rad off either
  // is sideways (kEdgeOrientationMatch_rad).
  r = readVda5050Order(dir.write("p.json", twoNodeOrder(R"(, "orientation": 3.14)", ""))).route;
  CHECK(r.legs[0].backwards);
  CHECK_THROWS_AS(
      readVda5050Order(dir.write("q.json", twoNodeOrder(R"(, "orientation": 3.04)", ""))),
      InputError);
  // Sideways is refused: a skid-steer robot cannot drive it.
  try {
    readVda5050Order(dir.write("s.json", twoNodeOrder(R"(, "orientation": 1.5708)", "")));
    FAIL("not refused");
  } catch (const InputError& e) {
    CHECK(e.where().field == "edges[0].orientation");
    CHECK_THAT(e.expected(), Catch::Contains("pi (backwards)"));
  }
}

TEST_CASE("a route backwards and forwards: sharp stops to change direction, smooth refuses") {
  Route r;
  r.waypoints_m = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  r.legs.resize(3);
  r.legs[1].backwards = true;  // up the second leg in reverse: facing -y
  const Profile p = buildProfile(r, kLimits);
  const Pose2 end = integrateCommand(p, {0, 0, startHeading(r)}, 1e-4);
  CHECK(std::hypot(end.x_m, end.y_m - 2) < kClosure_m);
  CHECK(headingError(end.theta_rad, M_PI) == Approx(0).margin(kHeadingClosure_rad));
  r.strategy = Strategy::Smooth;
  try {
    buildProfile(r, kLimits);
    FAIL("not refused");
  } catch (const RouteError& e) {
    CHECK(e.waypoint == 1);
    CHECK_THAT(e.what(), Catch::Contains("driving direction"));
  }
  // Every leg backwards, smooth: the corners are rounded in reverse and the path still closes.
  for (auto& leg : r.legs) leg.backwards = true;
  const Profile s = buildProfile(r, kLimits);
  CHECK(speedRange(s, 0, s.duration()).second == 0.0);
  const Pose2 s_end = integrateCommand(s, {0, 0, startHeading(r)}, 1e-4);
  CHECK(std::hypot(s_end.x_m, s_end.y_m - 2) < kClosure_m);
  // A mission drives it back with each leg in the direction it went out, to the start pose.
  r.strategy = Strategy::Sharp;
  r.legs = {LegLimits{}, LegLimits{}, LegLimits{}};
  r.legs[1].backwards = true;
  const Profile m = missionProfile(r, kLimits);
  const Pose2 home = integrateCommand(m, {0, 0, startHeading(r)}, 1e-4);
  CHECK(std::hypot(home.x_m, home.y_m) < kClosure_m);
  CHECK(headingError(home.theta_rad, startHeading(r)) == Approx(0).margin(kHeadingClosure_rad));
}

TEST_CASE("a one-node order is a turn in place and its actions") {
  const test::TempDir dir("order");
  const std::string one = R"({"version": "2.0.0", "orderId": "o", "orderUpdateId": 0,
    "nodes": [{"nodeId": "bay", "sequenceId": 0, "released": true,
               "nodePosition": {"x": 1, "y": 2, "theta": 1.5708, "mapId": "m"},
               "actions": [)" +
                          kPick + R"(]}], "edges": []})";
  Route r = readVda5050Order(dir.write("one.json", one)).route;
  REQUIRE(r.waypoints_m.size() == 1);
  REQUIRE(r.actions.size() == 1);
  CHECK(r.actions[0].type == "pick");
  CHECK(r.actions[0].blocking == ActionBlocking::Hard);
  // Already at its theta and the pick given no time: nothing to drive, refused with the reason.
  CHECK_THROWS_AS(buildProfile(r, kLimits), RouteError);
  // From a start heading of 0: a quarter turn in place, then the pick's 5 s.
  r.start_heading_rad = 0.0;
  r.actions[0].duration_s = 5.0;
  const Profile p = buildProfile(r, kLimits);
  const Pose2 end = integrateCommand(p, {1, 2, 0}, 1e-4);
  CHECK(std::hypot(end.x_m - 1, end.y_m - 2) < kClosure_m);
  CHECK(headingError(end.theta_rad, 1.5708) == Approx(0).margin(kHeadingClosure_rad));
  const double turn_s = p.events()[2].t_s - p.events()[1].t_s;
  CHECK(p.events()[2].label == "actions at waypoint 0");
  CHECK(p.duration() - p.events()[2].t_s == Approx(5.0).epsilon(kClosedForm));
  CHECK(turn_s > 0);
}

TEST_CASE("actions hold the robot: HARD in sequence, SOFT side by side, NONE while driving") {
  Route r;
  r.waypoints_m = {{0, 0}, {2, 0}};
  const Profile plain = buildProfile(r, kLimits);
  r.actions = {{1, "drop", "d1", ActionBlocking::Hard, 4.0},
               {1, "scan", "s1", ActionBlocking::Soft, 2.0},
               {1, "beep", "b1", ActionBlocking::Soft, 3.0},
               {1, "light", "l1", ActionBlocking::None, 9.0}};
  CHECK(dwellAt(r, 1) == 4.0 + 3.0);
  CHECK(dwellAt(r, 0) == 0.0);
  const Profile p = buildProfile(r, kLimits);
  CHECK(p.duration() - plain.duration() == Approx(7.0).epsilon(kClosedForm));
  // A smooth route cannot pass a node with a blocking action without stopping.
  r.waypoints_m = {{0, 0}, {2, 0}, {2, 2}};
  r.strategy = Strategy::Smooth;
  for (auto& a : r.actions) a.waypoint = 1;
  try {
    buildProfile(r, kLimits);
    FAIL("not refused");
  } catch (const RouteError& e) {
    CHECK(e.waypoint == 1);
  }
}

TEST_CASE("actions run in list order: a HARD one alone, SOFT and NONE ones side by side") {
  Route r;
  r.waypoints_m = {{0, 0}, {2, 0}};
  r.actions = {{1, "scan", "s1", ActionBlocking::Soft, 2.0},
               {1, "drop", "d1", ActionBlocking::Hard, 4.0},
               {1, "beep", "b1", ActionBlocking::Soft, 3.0},
               {1, "light", "l1", ActionBlocking::None, 9.0},
               {0, "lift", "x1", ActionBlocking::Hard, 1.0}};
  const std::vector<ActionSlot> s = actionSchedule(r, 1);
  REQUIRE(s.size() == 4);
  const double want[4][2] = {{0, 2}, {2, 6}, {6, 9}, {6, 15}};
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(s[k].action == k);
    CHECK(s[k].start_s == want[k][0]);
    CHECK(s[k].end_s == want[k][1]);
  }
  CHECK(dwellAt(r, 1) == 9.0);  // the NONE action runs on while the robot drives
  CHECK(dwellAt(r, 0) == 1.0);
}

TEST_CASE("a scenario gives each action type its time, a blocking one given none is noted") {
  const test::TempDir dir("order");
  dir.write("o.json", twoNodeOrder("", kPick));
  const std::string base = test::replaced(
      test::replaced(test::replaced(slurp(kWorlds + "route_sharp_turns_vda5050.yaml"),
                                    "../urdf/amr", kWorlds + "../urdf/amr"),
                     "../urdf/motors", kWorlds + "../urdf/motors"),
      "vda5050_order: orders/route_serpentine.json", "vda5050_order: o.json");
  const Scenario none = loadScenario(dir.write("none.yaml", base));
  std::string notes;
  for (const auto& n : none.route.notes) notes += n + "\n";
  CHECK_THAT(notes, Catch::Contains("action 'pick' blocks the robot but is given no time"));
  const Scenario timed = loadScenario(dir.write(
      "timed.yaml", test::replaced(base, "  strategy: sharp\n",
                                   "  strategy: sharp\n  action_durations_s: {pick: 6.5}\n")));
  CHECK(timed.route.notes.size() + 1 == none.route.notes.size());
  CHECK(timed.run.profile.duration() - none.run.profile.duration() ==
        Approx(6.5).epsilon(kClosedForm));
  // A duration out of range is refused at its key.
  try {
    loadScenario(dir.write(
        "bad.yaml", test::replaced(base, "  strategy: sharp\n",
                                   "  strategy: sharp\n  action_durations_s: {pick: -1}\n")));
    FAIL("not refused");
  } catch (const InputError& e) {
    CHECK(e.where().field == "route.action_durations_s.pick");
  }
  // The start heading: the robot starts facing -x and turns to the edge first.
  const Scenario turned = loadScenario(
      dir.write("turned.yaml", test::replaced(base, "  strategy: sharp\n",
                                              "  strategy: sharp\n  start_heading_deg: 180\n")));
  CHECK(turned.run.start.theta_rad == Approx(M_PI).epsilon(kClosedForm));
  CHECK(turned.run.profile.duration() > none.run.profile.duration());
}
