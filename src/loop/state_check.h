// The time-step limits of a run's fastest dynamics, and the watchdog every backend calls each
// step: a state that is not finite or beyond its physical bound stops the run with the step, the
// time, the quantity and the likely cause, instead of finishing with a silently wrong answer.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/run_config.h"
#include "results/run_accumulator.h"
#include "results/run_result.h"

namespace amr {

// Steps per period of the stiffest soft contact, 2π·√(m_wheel/k): below ~10 the explicit contact
// solve pumps energy (the measured ledger residual is −46 % at 2.5 steps a period).
constexpr double kStepsPerContactPeriod = 10;
// Steps per time constant of a wheel's speed loop, J·Ra/(Kt·(Ke + Kp)): the controller acts on
// the speed of the step before, and overshoots without bound near 1 step a time constant.
constexpr double kStepsPerDriveTimeConstant = 5;
// Steps per motion of the profile (from rest to rest: a leg, a turn in place, a whole smooth
// route): a shorter one falls between samples (a 90° turn of 79 µs at 1 ms steps was never
// turned at all).
constexpr double kStepsPerMotion = 10;
// A ledger that misses by more than this fraction of the battery energy is flagged: the analytic
// backend closes to ~1e-4 and the physics to 2 % at the default step (both tested).
constexpr double kLedgerResidualBound = 0.05;

struct StepLimit {
  double dt_max_s;
  std::string reason;  // the dynamics and the figures that set it
};
// The largest time step each of the run's fast dynamics allows (contact: physics only).
std::vector<StepLimit> timeStepLimits(const RunConfig& cfg, bool contact);

// A run stopped because its state left what the robot can physically do.
class RunDiverged : public std::runtime_error {
 public:
  RunDiverged(const std::string& backend, long step, double t_s, const std::string& quantity,
              double value, double bound, const std::string& cause);
};

class StateCheck {
 public:
  // Bounds from the run: wheels at most 3× the no-load speed at the supply voltage, currents what
  // that speed's back-EMF and the supply can drive, the body what those wheels can carry it, and
  // its position within twice the route's length of the start (+1 m), its heading within twice
  // the profile's turning (+2 turns).
  StateCheck(const RunConfig& cfg, std::string backend, bool contact);
  // Throws RunDiverged for a quantity that is not finite or beyond its bound.
  void step(long step, double t_s, const Pose2& pose, double v_m_s, double w_rad_s,
            const std::array<WheelStep, kWheels>& wheels) const;

 private:
  std::string backend_, cause_;
  Pose2 start_;
  double wheel_speed_max_, current_max_, speed_max_, yaw_rate_max_, distance_max_,
      heading_change_max_;
  // Inline, the check costs two comparisons a quantity; it runs ~10 times a step.
  void require(long step, double t_s, const char* quantity, double value, double bound) const {
    if (__builtin_expect(!(std::abs(value) <= bound), 0)) fail(step, t_s, quantity, value, bound);
  }
  [[noreturn]] void fail(long step, double t_s, const char* quantity, double value,
                         double bound) const;
};

bool ledgerResidualWithinBound(const EnergyLedger& ledger);

}  // namespace amr
