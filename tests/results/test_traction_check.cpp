// The floor's grip against a commanded profile (results/traction_check.h), and the analytic
// backends' traction_exceeded verdict (results/run_verdict.h).
#include <catch2/catch.hpp>
#include <cmath>

#include "report/summary_json.h"
#include "results/run_result.h"
#include "results/run_verdict.h"
#include "results/traction_check.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
// A robot of round figures: μ·g = 4.905 m/s², μ·m·g·b/Iz = 19.62 rad/s².
AnalyticParams roundRobot() {
  AnalyticParams p;
  p.m_kg = 10;
  p.Iz_kgm2 = 0.5;
  p.L_m = 0.4;
  p.mu_s = 0.5;
  p.g_m_s2 = 9.81;
  return p;
}
constexpr double kDt = 1e-3;
// Each case is 2 % either side of its edge: far beyond the sampling (exact within a piece).
constexpr double kBelow = 0.98, kAbove = 1.02;

TractionCheck check(const AnalyticParams& p, double v0, double a, double w0, double alpha,
                    double duration_s = 1.0) {
  Profile profile;
  profile.append(duration_s, v0, a, w0, alpha);
  return checkTraction(p, profile, Pose2{}, kDt);
}
}  // namespace

TEST_CASE("traction: each axis alone at the floor's edge, and shared", "[traction]") {
  const AnalyticParams p = roundRobot();
  const TractionLimits l = tractionLimits(p);
  CHECK(l.accel_m_s2 == Approx(0.5 * 9.81));
  CHECK(l.yaw_accel_rad_s2 == Approx(0.5 * 10 * 9.81 * 0.2 / 0.5));
  CHECK_FALSE(check(p, 0, kBelow * l.accel_m_s2, 0, 0).exceeded());
  const TractionCheck fast = check(p, 0, kAbove * l.accel_m_s2, 0, 0);
  REQUIRE(fast.exceeded());
  CHECK(fast.first_excess_t_s < kDt);  // from the start
  CHECK(fast.first_excess.dv_m_s2 == Approx(kAbove * l.accel_m_s2));
  CHECK_FALSE(check(p, 0, 0, 0, kBelow * l.yaw_accel_rad_s2).exceeded());
  CHECK(check(p, 0, 0, 0, kAbove * l.yaw_accel_rad_s2).exceeded());
  // Force and moment share each wheel's μ·N: half of each is the whole grip. A 10 ms ramp: the
  // speeds it reaches ask v·ω of 0.05 % of the grip, far inside the 2 % margins.
  constexpr double kRamp_s = 0.01;
  CHECK_FALSE(
      check(p, 0, 0.5 * kBelow * l.accel_m_s2, 0, 0.5 * kBelow * l.yaw_accel_rad_s2, kRamp_s)
          .exceeded());
  CHECK(check(p, 0, 0.5 * kAbove * l.accel_m_s2, 0, 0.5 * kAbove * l.yaw_accel_rad_s2, kRamp_s)
            .exceeded());
  // Centripetal: v·ω at 1 m/s.
  CHECK_FALSE(check(p, 1.0, 0, kBelow * l.accel_m_s2, 0).exceeded());
  CHECK(check(p, 1.0, 0, kAbove * l.accel_m_s2, 0).exceeded());
}

TEST_CASE("traction: a frictionless floor carries rest only; slope and ellipse", "[traction]") {
  AnalyticParams p = roundRobot();
  p.mu_s = 0.5e-9;  // lateral_friction 1e-9 on the wheels' 0.5
  CHECK_FALSE(check(p, 0, 0, 0, 0).exceeded());
  CHECK(check(p, 0, 0.01, 0, 0).exceeded());
  p = roundRobot();
  p.grade_rad = 0.1;  // uphill along +x, the robot facing it at rest: tanθ/μ of the grip
  CHECK(check(p, 0, 0, 0, 0).peak_demand == Approx(std::tan(0.1) / 0.5));
  CHECK(tractionLimits(p).accel_m_s2 == Approx(0.5 * 9.81 * std::cos(0.1) - 9.81 * std::sin(0.1)));
  p = roundRobot();
  p.contact_law = ContactLaw::Ellipse;
  p.longitudinal_friction_ratio = 0.5;  // half the grip along the wheels
  CHECK(tractionLimits(p).accel_m_s2 == Approx(0.25 * 9.81));
  CHECK(check(p, 0, kAbove * 0.25 * 9.81, 0, 0).exceeded());
  CHECK_FALSE(check(p, 1.0, 0, kBelow * 0.5 * 9.81, 0).exceeded());  // across: μ_lat
}

TEST_CASE("traction: the analytic backends' verdict on a frictionless floor, not physics'",
          "[traction][verdict]") {
  RunConfig cfg = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml").run;
  BackendResult r;  // what analytic:paper reports there: the route driven, arrived
  r.duration_s = cfg.profile.duration();
  r.distance_m = 4.0;
  r.arrived = true;
  judgeRun(cfg, r);
  CHECK(r.warnings.empty());  // the bundled floor carries the square
  cfg.floor.lateral_friction = 1e-9;
  judgeRun(cfg, r);
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].kind == "traction_exceeded");
  CHECK(r.warnings[0].message.find("first at t = 0.00 s") != std::string::npos);
  CHECK_FALSE(r.arrived);
  const nlohmann::json v = verdictJson(r);
  CHECK_FALSE(v.at("ok").get<bool>());
  CHECK(v.at("achieved").at("time_s").is_null());
  CHECK(v.at("achieved").at("time_s_missing").get<std::string>().rfind("traction exceeded", 0) ==
        0);
  r.id.engine = BackendId::Engine::Physics;  // contact physics slips: judged by where it went
  r.arrived = true;
  judgeRun(cfg, r);
  CHECK(r.warnings.empty());
}
