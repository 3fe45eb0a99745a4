// Routes from files: a VDA 5050 order and a waypoint CSV against their YAML twins, per-leg speed
// limits, headings at waypoints, and bad orders refused with the field named.
#include <catch2/catch.hpp>
#include <cmath>

#include "../io/temp_dir.h"
#include "common/input_error.h"
#include "io/vda5050_order.h"
#include "io/waypoint_csv.h"
#include "route_test_files.h"
#include "scenario/scenario.h"
#include "trajectory/commanded_path.h"
#include "trajectory/route_plan.h"

using namespace amr;
using namespace amr::test;

namespace {
// Bit-identical: every piece, every event.
void requireSameProfile(const Profile& a, const Profile& b) {
  REQUIRE(a.pieces().size() == b.pieces().size());
  for (std::size_t i = 0; i < a.pieces().size(); ++i) {
    const ProfilePiece &p = a.pieces()[i], &q = b.pieces()[i];
    INFO("piece " << i);
    CHECK(p.t0_s == q.t0_s);
    CHECK(p.duration_s == q.duration_s);
    CHECK(p.v0_m_s == q.v0_m_s);
    CHECK(p.a_m_s2 == q.a_m_s2);
    CHECK(p.w0_rad_s == q.w0_rad_s);
    CHECK(p.alpha_rad_s2 == q.alpha_rad_s2);
  }
  REQUIRE(a.events().size() == b.events().size());
  for (std::size_t i = 0; i < a.events().size(); ++i) {
    CHECK(a.events()[i].t_s == b.events()[i].t_s);
    CHECK(a.events()[i].label == b.events()[i].label);
  }
}

// The InputError `load` throws, or a test failure.
template <class Load>
InputError refusal(Load load) {
  try {
    load();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("not refused");
  throw std::logic_error("unreachable");
}

Route line3(Strategy s) {
  Route r;
  r.strategy = s;
  r.corner_radius_m = 0.1;
  r.waypoints_m = {{0, 0}, {2, 0}, {2, 2}};
  return r;
}

double peakSpeed(const Profile& p, double t0, double t1) {
  double v = 0;
  for (const ProfilePiece& q : p.pieces())
    if (q.t0_s >= t0 - kClosedForm && q.t0_s + q.duration_s <= t1 + kClosedForm)
      v = std::max({v, q.v0_m_s, q.v0_m_s + q.a_m_s2 * q.duration_s});
  return v;
}
}  // namespace

TEST_CASE("the shipped VDA 5050 order drives the YAML route's profile, bit for bit") {
  const Scenario yaml = loadScenario(kWorlds + "route_sharp_turns.yaml");
  const Scenario order = loadScenario(kWorlds + "route_sharp_turns_vda5050.yaml");
  requireSameProfile(order.run.profile, yaml.run.profile);
  CHECK(order.run.start.theta_rad == yaml.run.start.theta_rad);
  CHECK(order.route.waypoints_m == yaml.route.waypoints_m);
  // The same order with the smooth strategy and limits is the smooth YAML route.
  const Scenario smooth = loadScenario(kWorlds + "route_smooth_turns.yaml");
  Route r = readVda5050Order(kOrder).route;
  r.strategy = smooth.route.strategy;
  r.corner_radius_m = smooth.route.corner_radius_m;
  r.allow_for_slide = smooth.route.allow_for_slide;
  const AnalyticParams robot = lumpedAnalytic(smooth.run, Variant::Extended);
  requireSameProfile(planRoute(r, smooth.limits, robot, smooth.run.dt_s).profile,
                     smooth.run.profile);
  // What the order holds that the route does not use is listed, each with its reason.
  std::string notes;
  for (const auto& n : order.route.notes) notes += n + "\n";
  CHECK_THAT(notes, Catch::Contains("horizon (2)"));
  CHECK_THAT(notes, Catch::Contains("action 'drop' blocks the robot but is given no time"));
  CHECK_THAT(notes, Catch::Contains("allowedDeviationXY (10)"));
  // The order is an input of the run (output safety refuses an --out holding it).
  const auto inputs = inputFiles(order);
  CHECK(std::find(inputs.begin(), inputs.end(), order.route.source_file) != inputs.end());
}

TEST_CASE("the waypoint CSV drives the YAML route's profile, bit for bit") {
  const Scenario yaml = loadScenario(kWorlds + "route_smooth_turns.yaml");
  const Scenario csv = loadScenario(kWorlds + "route_smooth_turns_csv.yaml");
  requireSameProfile(csv.run.profile, yaml.run.profile);
  CHECK(csv.run.start.theta_rad == yaml.run.start.theta_rad);
}

TEST_CASE("an edge's maxSpeed caps its leg: the trapezoid under min(v_max, maxSpeed)") {
  const MotionLimits lim{0.8, 0.3, 5.6, 4.0};
  Route r = line3(Strategy::Sharp);
  r.legs = {LegLimits{}, LegLimits{}};
  r.legs[0].v_max_m_s = 0.4;
  const Profile p = buildProfile(r, lim);
  // Leg 0: 2 m at 0.4 m/s, a = 0.3: T = d/v + v/a (it cruises: d > v²/a). Leg 1 uncapped: a
  // triangle to sqrt(a·d) = 0.775 m/s < 0.8, T = 2·sqrt(d/a).
  const double t_leg0 = 2 / 0.4 + 0.4 / 0.3;
  CHECK(peakSpeed(p, 0, t_leg0) == Approx(0.4).epsilon(kClosedForm));
  const double t_turn = p.events()[1].t_s;  // "corner 1"
  CHECK(t_turn == Approx(t_leg0).epsilon(kClosedForm));
  CHECK(peakSpeed(p, t_turn, p.duration()) == Approx(std::sqrt(0.3 * 2)).epsilon(kClosedForm));
  // The rest (the turn and leg 1) is the uncapped route's, whose leg 0 is the triangle.
  const Profile uncapped = buildProfile(line3(Strategy::Sharp), lim);
  CHECK(p.duration() - t_leg0 ==
        Approx(uncapped.duration() - 2 * std::sqrt(2 / 0.3)).epsilon(kClosedForm));
}

TEST_CASE("smooth corners pass at the speed both legs allow, and the path still closes") {
  const MotionLimits lim{0.3, 0.3, 2.7, 4.0};
  Route r = line3(Strategy::Smooth);
  r.legs = {LegLimits{}, LegLimits{}};
  r.legs[1].v_max_m_s = 0.1;
  const Profile p = buildProfile(r, lim);
  const double t_corner = p.events()[1].t_s;
  CHECK(p.sample(t_corner + 1e-6).v_m_s == Approx(0.1).epsilon(kClosedForm));
  CHECK(peakSpeed(p, 0, t_corner) == Approx(0.3).epsilon(kClosedForm));
  CHECK(peakSpeed(p, t_corner, p.duration()) == Approx(0.1).epsilon(kClosedForm));
  const Pose2 end = integrateCommand(p, {0, 0, 0}, 1e-4);
  CHECK(std::hypot(end.x_m - 2, end.y_m - 2) < kClosure_m);
  // An edge's maxRotationSpeed caps the corner's yaw rate.
  r.legs[1] = LegLimits{};
  r.legs[0].w_max_rad_s = 1.0;
  const Profile q = buildProfile(r, lim);
  double w = 0;
  for (const ProfilePiece& piece : q.pieces()) w = std::max(w, std::abs(piece.w0_rad_s));
  CHECK(w == Approx(1.0).epsilon(kClosedForm));
  // No rotation allowed on a leg a smooth corner turns on: refused, naming the leg's waypoint.
  r.legs[0] = LegLimits{};
  r.legs[0].rotation_allowed = false;
  try {
    buildProfile(r, lim);
    FAIL("not refused");
  } catch (const RouteError& e) {
    CHECK(e.waypoint == 0);
  }
  r.strategy = Strategy::Sharp;  // the sharp strategy turns on the waypoint, not on the leg
  CHECK_NOTHROW(buildProfile(r, lim));
}

TEST_CASE("a waypoint's heading: turns in place (sharp), on the corner's sweep (smooth)") {
  const MotionLimits lim{0.3, 0.3, 2.7, 4.0};
  Route r = line3(Strategy::Sharp);
  r.headings.resize(3);
  r.headings[0] = WaypointHeading{M_PI / 2, kHeadingMatch_rad};   // starts facing +y
  r.headings[1] = WaypointHeading{-M_PI / 2, kHeadingMatch_rad};  // faces -y at the corner
  r.headings[2] = WaypointHeading{M_PI, kHeadingMatch_rad};       // ends facing -x
  CHECK(startHeading(r) == M_PI / 2);
  const Profile p = buildProfile(r, lim);
  const Pose2 end = integrateCommand(p, {0, 0, startHeading(r)}, 1e-4);
  CHECK(std::hypot(end.x_m - 2, end.y_m - 2) < kClosure_m);
  CHECK(std::remainder(end.theta_rad - M_PI, 2 * M_PI) == Approx(0).margin(kHeadingClosure_rad));
  // Turns: +pi/2 -> 0 at the start, 0 -> -pi/2 -> +pi/2 at the corner, pi/2 -> pi at the end:
  // three of pi/2 and one of pi, each a trapezoid in ω.
  int turns = 0;
  for (const auto& e : p.events())
    turns += e.label.rfind("heading", 0) == 0 || e.label.rfind("corner", 0) == 0;
  CHECK(turns == 4);
  // A heading that matches a leg's (within its tolerance) adds no turn.
  Route plain = line3(Strategy::Sharp);
  r.headings = {WaypointHeading{1e-4, kHeadingMatch_rad}, WaypointHeading{M_PI / 2, 1e-3},
                std::nullopt};
  requireSameProfile(buildProfile(r, lim), buildProfile(plain, lim));
  // Smooth: a heading on the corner's sweep (0 to pi/2) is held as the robot rounds it...
  r = line3(Strategy::Smooth);
  r.headings = {std::nullopt, WaypointHeading{M_PI / 4, kHeadingMatch_rad}, std::nullopt};
  CHECK_NOTHROW(buildProfile(r, lim));
  // ...one off it would need a stop: refused at that waypoint.
  r.headings[1] = WaypointHeading{-M_PI / 4, kHeadingMatch_rad};
  try {
    buildProfile(r, lim);
    FAIL("not refused");
  } catch (const RouteError& e) {
    CHECK(e.waypoint == 1);
  }
}

namespace {
// The shipped order with one edit, written to a scratch folder; the refusal.
InputError badOrder(const std::string& from, const std::string& to) {
  const test::TempDir dir("order");
  const std::string order = dir.write("order.json", test::replaced(slurp(kOrder), from, to));
  return refusal([&] { readVda5050Order(order); });
}
}  // namespace

TEST_CASE("bad orders are refused with the field and its line") {
  const std::string text = slurp(kOrder);
  const int node1_line = objectLineOf(text, "\"aisle1_east\"");
  SECTION("missing nodePosition") {
    std::string t = text;
    const auto a = t.find("\"nodePosition\"", t.find("\"aisle1_east\""));
    const auto b = t.find("}", a);
    t.erase(a, b + 2 - a);
    const test::TempDir dir("order");
    const InputError e = refusal([&] { readVda5050Order(dir.write("o.json", t)); });
    CHECK(e.where().field == "nodes[1]");
    CHECK(e.where().line == node1_line);
    CHECK_THAT(e.expected(), Catch::Contains("nodePosition"));
  }
  SECTION("an edge that does not link consecutive nodes") {
    const InputError e = badOrder("\"startNodeId\": \"aisle1_east\"", "\"startNodeId\": \"dock\"");
    CHECK(e.where().field == "edges[1].startNodeId");
    CHECK_THAT(e.expected(), Catch::Contains("'aisle1_east', the node before this edge"));
  }
  SECTION("an unknown node id") {
    const InputError e = badOrder("\"endNodeId\": \"aisle2_east\"", "\"endNodeId\": \"nowhere\"");
    CHECK(e.where().field == "edges[1].endNodeId");
    CHECK_THAT(e.got(), Catch::Contains("unknown node 'nowhere'"));
  }
  SECTION("a non-finite maxSpeed") {
    const InputError e = badOrder("\"maxSpeed\": 1.0", "\"maxSpeed\": 1e999");
    CHECK(e.where().field == "edges[0].maxSpeed");
    CHECK(e.where().line == lineOf(text, "\"maxSpeed\": 1.0"));
    CHECK(e.expected() == "a finite number");
  }
  SECTION("a duplicate sequenceId") {
    const InputError e = badOrder("\"sequenceId\": 4,", "\"sequenceId\": 2,");
    CHECK(e.where().field == "nodes[2].sequenceId");
    CHECK_THAT(e.got(), Catch::Contains("as nodes[1]"));
  }
  SECTION("a syntax error, with line and column") {
    const InputError e = badOrder("\"orderUpdateId\": 0,", "\"orderUpdateId\": 0,,");
    CHECK(e.where().line == lineOf(text, "\"orderUpdateId\": 0,"));
    CHECK(e.where().field == "");
    CHECK_THAT(e.got(), Catch::StartsWith("column 22: "));
  }
  SECTION("a key twice in one object") {
    const InputError e =
        badOrder("\"orderUpdateId\": 0,", "\"orderUpdateId\": 0, \"orderId\": \"x\",");
    CHECK(e.where().line == lineOf(text, "\"orderUpdateId\": 0,"));
    CHECK(e.where().field == "orderId");
  }
  SECTION("a misspelt field") {
    const InputError e = badOrder("\"maxSpeed\": 1.0", "\"maxspeed\": 1.0");
    CHECK(e.where().field == "edges[0].maxspeed");
  }
  SECTION("another protocol version") {
    const InputError e = badOrder("\"version\": \"2.0.0\"", "\"version\": \"3.0.0\"");
    CHECK(e.where().field == "version");
  }
  SECTION("a curved NURBS trajectory, which amrtwin cannot drive") {
    const InputError e =
        badOrder("\"maxSpeed\": 1.0",
                 "\"maxSpeed\": 1.0, \"trajectory\": {\"degree\": 2, \"knotVector\": "
                 "[0, 0, 0, 1, 1, 1], \"controlPoints\": [{\"x\": 0, \"y\": 0}, "
                 "{\"x\": 1.75, \"y\": 0.5}, {\"x\": 3.5, \"y\": 0}]}");
    CHECK(e.where().field == "edges[0].trajectory.controlPoints[1]");
    CHECK_THAT(e.got(), Catch::Contains("0.5 m off"));
  }
  SECTION("driving an edge sideways") {
    const InputError e = badOrder("\"maxSpeed\": 1.0", "\"maxSpeed\": 1.0, \"orientation\": 1.57");
    CHECK(e.where().field == "edges[0].orientation");
  }
  SECTION("base nodes on two maps") {
    const std::string second = "\"y\": 0,\n        \"mapId\": \"factory_cell\"";
    const auto at = text.find(second, text.find("\"aisle1_east\""));
    REQUIRE(at != std::string::npos);
    std::string t = text;
    t.replace(at, second.size(), "\"y\": 0,\n        \"mapId\": \"floor2\"");
    const test::TempDir dir("order");
    const InputError e = refusal([&] { readVda5050Order(dir.write("o.json", t)); });
    CHECK(e.where().field == "nodes[1].nodePosition.mapId");
  }
  SECTION("nesting beyond the bound") {
    const InputError e =
        badOrder("\"actions\": []", "\"actions\": " + std::string(40, '[') + std::string(40, ']'));
    CHECK_THAT(e.expected(), Catch::Contains("nested at most"));
  }
}

TEST_CASE("a straight trajectory is ignored with a note, a route error names the node's line") {
  const test::TempDir dir("order");
  const std::string straight = test::replaced(
      slurp(kOrder), "\"maxSpeed\": 1.0",
      "\"maxSpeed\": 1.0, \"trajectory\": {\"degree\": 1, \"knotVector\": [0, 0, 1, 1], "
      "\"controlPoints\": [{\"x\": 0, \"y\": 0}, {\"x\": 3.5, \"y\": 0}]}");
  const RouteFile f = readVda5050Order(dir.write("straight.json", straight));
  std::string notes;
  for (const auto& n : f.route.notes) notes += n + "\n";
  CHECK_THAT(notes, Catch::Contains("trajectory (1)"));
  // Smooth with theta off the corner's sweep at aisle1_east (nodes[1], line 23): refused there.
  const std::string off_sweep = test::replaced(slurp(kOrder), "\"x\": 3.5,\n        \"y\": 0,",
                                               "\"x\": 3.5,\n        \"y\": 0, \"theta\": -1.5,");
  dir.write("off.json", off_sweep);
  const std::string scenario = test::replaced(
      test::replaced(test::replaced(slurp(kWorlds + "route_smooth_turns.yaml"), "../urdf/amr",
                                    kWorlds + "../urdf/amr"),
                     "../urdf/motors", kWorlds + "../urdf/motors"),
      "  waypoints_m: [[0, 0], [3.5, 0], [3.5, 1.2], [0.8, 1.2], [0.8, 2.4], [3.5, 2.4], [3.5, "
      "3.6],\n                [0.8, 3.6], [0.8, 4.8], [4.5, 4.8]]",
      "  vda5050_order: off.json");
  const InputError e = refusal([&] { loadScenario(dir.write("s.yaml", scenario)); });
  CHECK(e.where().file == dir.path("off.json"));
  CHECK(e.where().line == objectLineOf(off_sweep, "\"aisle1_east\""));
  CHECK_THAT(e.got(), Catch::Contains("sharp strategy"));
}

TEST_CASE("waypoint CSV: per-leg v_max, and bad lines refused at their line and column") {
  const test::TempDir dir("csv");
  const RouteFile f = readWaypointCsv(dir.write("w.csv", "x,y,v_max\n0,0,0.2\n\n2,0,\n2,2,\n"));
  REQUIRE(f.route.waypoints_m.size() == 3);
  REQUIRE(f.route.legs.size() == 2);
  CHECK(f.route.legs[0].v_max_m_s == 0.2);
  CHECK(std::isinf(f.route.legs[1].v_max_m_s));
  CHECK(f.waypoint_at[1].line == 4);
  auto bad = [&](const std::string& text) {
    return refusal([&] { readWaypointCsv(dir.write("b.csv", text)); });
  };
  CHECK(bad("x;y\n0;0\n1;0\n").where().field == "header");
  CHECK(bad("x,y\n0,0\n1,zero\n").where().line == 3);
  CHECK(bad("x,y\n0,0\n1,zero\n").where().field == "y");
  CHECK(bad("x,y,v_max\n0,0,0.2\n1,0,0.3\n").where().field == "v_max");
  CHECK(bad("x,y,v_max\n0,0,nan\n1,0,\n").where().line == 2);
  CHECK(bad("x,y\n0,0\n").expected() == "at least 2 waypoints");
}
