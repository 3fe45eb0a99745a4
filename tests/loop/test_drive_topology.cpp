// robot.drive: per_side (one motor a side, both wheels through a chain) against per_wheel (a motor
// a wheel), model/drive_topology.h: by the equivalence of two motors in parallel, by hand
// arithmetic on the sizing figures, and in Bullet the chain holding a side's wheels at one speed.
#include <catch2/catch.hpp>
#include <cmath>

#include "../io/temp_dir.h"
#include "control/derived_gains.h"
#include "io/embedded.h"
#include "loop/analytic_backend.h"
#include "physics/physics_backend.h"
#include "scenario/scenario.h"
#include "sizing/motor_sizing.h"

using namespace amr;

namespace {

const std::string kSquare = AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml";
const std::string kRounded = AMRTWIN_SOURCE_DIR "/worlds/square_rounded_corners.yaml";
const std::string kPololu = AMRTWIN_SOURCE_DIR "/urdf/motors/pololu_37d_12v_50to1.yaml";

// The default square with the files named absolutely, `drive` set and the motor `motor_file`.
std::string squareWith(const test::TempDir& dir, const std::string& name, const std::string& drive,
                       const std::string& motor_file = kPololu,
                       const std::string& world = kSquare) {
  std::string y = readText(world).text;
  y = test::replaced(y, "../urdf/amr_skid4.urdf", AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf");
  y = test::replaced(y, "../urdf/motors/pololu_37d_12v_50to1.yaml", motor_file);
  y = test::replaced(y, "  viscous_N_s_per_m:", "  drive: " + drive + "\n  viscous_N_s_per_m:");
  return dir.write(name, y);
}

// Two Pololu 37D on one shaft, wired in parallel, as one motor: the same speed and voltage, twice
// the torque and the current (stall and no-load), so Ra/2, the same Ke and Kt, twice τf, La/2
// and twice the rotor inertia. Every figure doubled or halved is exact in binary floating point.
std::string pololuPair(const test::TempDir& dir) {
  std::string y = readText(kPololu).text;
  for (const auto& [from, to] :
       {std::pair{"no_load_current_A: 0.2", "no_load_current_A: 0.4"},
        {"stall_torque_kgcm: 21", "stall_torque_kgcm: 42"},
        {"stall_current_A: 5.5", "stall_current_A: 11"},
        {"max_efficiency_torque_Nm: 0.216", "max_efficiency_torque_Nm: 0.432"},
        {"max_efficiency_current_A: 0.66", "max_efficiency_current_A: 1.32"},
        {"max_output_power_W: 10", "max_output_power_W: 20"},
        {"assumed_inductance_mH: 1.0", "assumed_inductance_mH: 0.5"},
        {"assumed_rotor_inertia_gcm2: 3.0", "assumed_rotor_inertia_gcm2: 6.0"}})
    y = test::replaced(y, from, to);
  return dir.write("pololu_pair.yaml", y);
}

// The chain is a velocity row the solver meets last in each iteration and without bound, so it
// leaves its two wheels at one speed up to rounding (1e-16 of ~20 rad/s); its impulse is a torque
// pair on two parallel joints, which moves neither the base nor so the other side's chain.
// Measured: 0 exactly. 1e-9 rad/s bounds rounding with margin.
constexpr double kChainSpeedTolerance_rad_s = 1e-9;
// Unchained, the two wheels of a side at one voltage turn at different speeds on the rounded
// square's arcs (measured 1.84 rad/s at most): 0.1 rad/s shows the chain is what holds them.
constexpr double kUnchainedSpread_rad_s = 0.1;

}  // namespace

TEST_CASE("drive: per_side with a motor of twice the torque is per_wheel in the analytic model") {
  const test::TempDir dir("drive-analytic");
  const Scenario wheel = loadScenario(squareWith(dir, "wheel.yaml", "per_wheel"));
  const Scenario side = loadScenario(squareWith(dir, "side.yaml", "per_side", pololuPair(dir)));
  REQUIRE(side.run.drive == DriveTopology::PerSide);
  REQUIRE(side.run.motor.Ra_ohm == 0.5 * wheel.run.motor.Ra_ohm);
  REQUIRE(side.run.motor.Ke_V_s_per_rad == wheel.run.motor.Ke_V_s_per_rad);
  // The plant: per wheel a rotor each, per side one rotor of twice the inertia over two wheels.
  CHECK(lumpedAnalytic(side.run, Variant::Extended).wheel_inertia_kgm2 ==
        lumpedAnalytic(wheel.run, Variant::Extended).wheel_inertia_kgm2);
  const BackendResult a = runAnalytic(wheel.run), b = runAnalytic(side.run);
  // The same voltages and a side torque of one motor at twice the current: the bus power is the
  // same sum, 2·(V·2i) against 4·(V·i), apart from the rounding of the sum's order (1e-16 a step).
  CHECK(b.charge_Ah == Approx(a.charge_Ah).epsilon(1e-12));
  CHECK(b.energy_Wh == Approx(a.energy_Wh).epsilon(1e-12));
  CHECK(b.ledger.copper_loss_J == Approx(a.ledger.copper_loss_J).epsilon(1e-12));
  CHECK(b.peak_battery_current_A == Approx(a.peak_battery_current_A).epsilon(1e-12));
  CHECK(b.peak_motor_current_A == Approx(2 * a.peak_motor_current_A).epsilon(1e-12));
  CHECK(b.paper_integrated_torque_Nms == Approx(a.paper_integrated_torque_Nms).epsilon(1e-12));
  CHECK(b.final_pose.x_m == Approx(a.final_pose.x_m).margin(1e-12));
  CHECK(b.final_pose.y_m == Approx(a.final_pose.y_m).margin(1e-12));
}

TEST_CASE("drive: a per_side motor is sized for both wheels of its side, by hand") {
  const test::TempDir dir("drive-sizing");
  const Scenario wheel = loadScenario(squareWith(dir, "wheel.yaml", "per_wheel"));
  const Scenario side = loadScenario(squareWith(dir, "side.yaml", "per_side"));
  const MotorSizing a = sizeMotors(wheel.run), b = sizeMotors(side.run);
  CHECK(a.motors == 4);
  CHECK(a.wheels_per_motor == 1);
  CHECK(b.motors == 2);
  CHECK(b.wheels_per_motor == 2);
  REQUIRE(a.cases.size() == b.cases.size());
  // The side's torque from one motor instead of two, at the wheels' speed; per side the plant's
  // J per wheel is the wheel's spin and half the one rotor, so the torques differ by the rotor's
  // share: compare against the per-wheel figures recomputed with that J.
  RunConfig half_rotor = wheel.run;
  half_rotor.motor.rotor_inertia_kgm2 *= 0.5;
  const MotorSizing c = sizeMotors(half_rotor);
  for (size_t i = 0; i < b.cases.size(); ++i) {
    INFO(sizingCaseName(b.cases[i].kind));
    CHECK(b.cases[i].torque_needed_Nm == Approx(2 * c.cases[i].torque_needed_Nm).epsilon(1e-12));
    CHECK(b.cases[i].speed_needed_rad_s == a.cases[i].speed_needed_rad_s);
  }
  // The speed loop's inertia: both wheels' share of the body, both wheel spins, one rotor.
  const AnalyticParams p = lumpedAnalytic(side.run, side.run.variant);
  const double R2 = p.R_m * p.R_m;
  const double body = std::min(p.m_kg * R2 / 4, p.Iz_kgm2 * R2 / (p.L_m * p.L_m));
  const double J_side =
      2 * (body + side.run.robot.wheel_spin_inertia_kgm2) + side.run.motor.rotor_inertia_kgm2;
  CHECK(motorLoopInertia_kgm2(p, DriveTopology::PerSide) == Approx(J_side).epsilon(1e-12));
  CHECK(motorLoopInertia_kgm2(lumpedAnalytic(wheel.run, wheel.run.variant),
                              DriveTopology::PerWheel) ==
        Approx(body + side.run.robot.wheel_spin_inertia_kgm2 + side.run.motor.rotor_inertia_kgm2)
            .epsilon(1e-12));
}

TEST_CASE("drive: in Bullet a per_side chain holds a side's wheels at one speed", "[physics]") {
  // The rounded square's arcs load a side's front and rear wheels unequally (on the sharp
  // square's in-place turns the robot is symmetric fore and aft and they turn alike unchained).
  const test::TempDir dir("drive-physics");
  double worst[2] = {0, 0};  // per_wheel, per_side: the largest |ω_front − ω_rear| [rad/s]
  for (const int chained : {0, 1}) {
    const Scenario sc =
        loadScenario(chained ? squareWith(dir, "side.yaml", "per_side", pololuPair(dir), kRounded)
                             : squareWith(dir, "wheel.yaml", "per_wheel", kPololu, kRounded));
    runPhysics(sc.run, [&](const StepSample& x) {
      const auto& w = x.wheel_speed_rad_s;
      worst[chained] = std::max({worst[chained], std::abs(w[kFrontLeft] - w[kRearLeft]),
                                 std::abs(w[kFrontRight] - w[kRearRight])});
    });
  }
  INFO("per_wheel " << worst[0] << " rad/s, per_side " << worst[1] << " rad/s");
  CHECK(worst[1] < kChainSpeedTolerance_rad_s);
  CHECK(worst[0] > kUnchainedSpread_rad_s);
}
