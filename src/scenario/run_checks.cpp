#include "scenario/run_checks.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/input_limits.h"
#include "loop/state_check.h"
#include "model/floor_contact.h"

namespace amr {

namespace {

// Every link's friction pair with the floor (model/floor_contact.h) within what one coefficient or
// length can be: each side alone is checked where it is read, but two within range can multiply
// past it (and Bullet would clamp a μ at 10 where the analytic model would not). Under the ellipse
// law the wheels' μ along the wheel is the ratio times the pair's.
void checkFloorPairs(const RunConfig& run, const RunCheckSites& at) {
  const double along = run.physics.contact_law == ContactLaw::Ellipse
                           ? std::max(1.0, run.physics.longitudinal_friction_ratio)
                           : 1.0;
  for (const LinkDesc& l : run.robot.description.links) {
    const FloorContact pair = floorContact(l.contact, run.floor);
    const auto check = [&](double x, const Range& r, const char* what) {
      if (x > r.max)
        throw InputError(at.floor_friction,
                         std::string("a friction pair's ") + what + " in " + describe(r),
                         "link '" + l.name + "' with lateral_friction " +
                             showNumber(l.contact.lateral_friction) + ", rolling " +
                             showNumber(l.contact.rolling_friction_m) + " m on floor " +
                             showNumber(run.floor.lateral_friction) + ", rolling " +
                             showNumber(run.floor.rolling_friction_m) + " m: " + showNumber(x));
    };
    check(pair.friction * along, limits::kFrictionCoefficient,
          along > 1 ? "mu_link*mu_floor*longitudinal_friction_ratio" : "mu_link*mu_floor");
    check(pair.rolling_friction_m, limits::kFrictionLength_m,
          "rolling length rf_link*mu_floor + rf_floor*mu_link");
    check(pair.spinning_friction_m, limits::kFrictionLength_m, "spinning length sf_link*mu_floor");
  }
}

// The soft contact against the robot's weight: deflection and damping ratio.
void checkContact(const RunConfig& run, const RunCheckSites& at) {
  const double k = run.physics.contact_stiffness_N_per_m;
  const double c = run.physics.contact_damping_N_s_per_m;
  const double wheel_load_N = run.robot.mass_kg * run.world.gravity_m_s2 / kWheels;
  const double deflection_m = wheel_load_N / k;
  const double R = run.robot.wheel_radius_m;
  if (deflection_m > kMaxStaticDeflection * R)
    throw InputError(
        at.contact_stiffness,
        "a contact stiffness >= " + showNumber(wheel_load_N / (kMaxStaticDeflection * R)) +
            " N/m: the wheel load m*g/4 = " + showNumber(wheel_load_N) +
            " N may deflect it at most " + showNumber(100 * kMaxStaticDeflection) +
            " % of its radius " + showNumber(R) + " m",
        showNumber(k) + " N/m (deflection " + showNumber(deflection_m) + " m)");
  const double zeta = c / (2 * std::sqrt(k * run.robot.mass_kg / kWheels));
  if (zeta > kMaxContactDampingRatio)
    throw InputError(
        at.contact_damping,
        "a contact damping ratio c/(2*sqrt(k*m/4)) <= " + showNumber(kMaxContactDampingRatio) +
            ": c <= " +
            showNumber(kMaxContactDampingRatio * 2 * std::sqrt(k * run.robot.mass_kg / kWheels)) +
            " N*s/m for k = " + showNumber(k) + " N/m",
        showNumber(c) + " N*s/m (ratio " + showNumber(zeta) + ")");
}

// The time step against the run's fastest dynamics.
void checkStepLimits(const RunConfig& run, const RunCheckSites& at) {
  const bool default_step = at.dt_default && run.dt_s == RunSettings{}.dt_s;
  for (const StepLimit& l : timeStepLimits(run, true))
    if (run.dt_s > l.dt_max_s)
      throw InputError(at.dt, "a time step <= " + showNumber(l.dt_max_s) + " s, set by " + l.reason,
                       showNumber(run.dt_s) +
                           (default_step ? " (the default: the file does not set sim.dt_s)" : ""));
}

// Every motion of the profile, rest to rest, long enough for the steps to sample it.
void checkMotions(const RunConfig& run, const RunCheckSites& at) {
  const double dt = run.dt_s;
  double t_start = 0;
  bool in_place = true;  // the motion so far is a turn on the spot
  for (const ProfilePiece& p : run.profile.pieces()) {
    in_place = in_place && p.v0_m_s == 0 && p.a_m_s2 == 0;
    const double t_end = p.t0_s + p.duration_s;
    const bool at_rest =
        std::abs(p.v0_m_s + p.a_m_s2 * p.duration_s) < 1e-9 &&
        std::abs(p.w0_rad_s + p.alpha_rad_s2 * p.duration_s) < 1e-9;  // rounding of the ramps
    if (!at_rest) continue;
    if (t_end - t_start < kStepsPerMotion * dt)
      throw InputError(
          in_place ? at.turn_limits : at.leg_limits,
          "motions of at least " + showNumber(kStepsPerMotion) +
              " steps of dt_s = " + showNumber(dt) + " s: lower " +
              (in_place ? "w_max_rad_s and alpha_max_rad_s2" : "v_max_m_s and a_max_m_s2") +
              ", or dt_s",
          std::string(in_place ? "a turn" : "a leg") + " of " + showNumber(t_end - t_start) +
              " s at t = " + showNumber(t_start) + " s");
    t_start = t_end;
    in_place = true;
  }
}

// The work the run would do against the stated bounds.
void checkWork(const RunConfig& run, const RunCheckSites& at, bool allow_large) {
  const double factor = allow_large ? limits::kLargeWorkFactor : 1;
  const std::string raise = allow_large ? "" : " (--allow-large raises the bound)";
  const double duration = plannedDuration(run);  // every mission and its dwell
  const auto bound = [&](double count, double limit, const InputLocation& site, const char* what) {
    if (count > limit * factor)
      throw InputError(site,
                       "at most " + showNumber(limit * factor) + " " + what + "; the run lasts " +
                           showNumber(duration) + " s" + raise,
                       showNumber(count));
  };
  bound((duration + run.physics.settle_s) / run.dt_s, limits::kMaxSteps, at.dt,
        "steps ((duration + settle_s) / dt_s)");
  if (run.log_time_series)
    bound(duration / run.log_interval_s, limits::kMaxLogRows, at.log_interval,
          "logged rows (duration / log_interval_s)");
}

}  // namespace

void checkRun(const RunConfig& run, const RunCheckSites& at, bool allow_large) {
  checkFloorPairs(run, at);
  checkContact(run, at);
  checkStepLimits(run, at);
  checkMotions(run, at);
  checkWork(run, at, allow_large);
}

}  // namespace amr
