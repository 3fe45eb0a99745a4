// Calibration against a truth it was not made from (issue 30 item 1): logs of commanded physics
// runs of the smooth route (commanded_log.h: the run path, the robot's own controllers following
// the route, not a replay) with known changed parameters, through realistic sensors (2048-count
// encoders differenced at 100 Hz, 5 mm / 5 mrad pose noise, 20 mA current noise), one continuous
// segment; fitted as `amrtwin calibrate` fits it (the fit's step, the log cut into windows of the
// default length, the extended model replaying each window). The fit must recover the truth
// within kCoverage standard errors plus the model–physics agreement, and must not call a value
// off by more `calibrated`.
#include <catch2/catch.hpp>
#include <cmath>

#include "calibrate/fit_problem.h"
#include "calibrate/log_windows.h"
#include "commanded_log.h"
#include "fit_test_helpers.h"
#include "replay/replay.h"

using namespace amr;
using namespace amr::test;

namespace {

const BackendId kModel{BackendId::Engine::Analytic, Variant::Extended, false};

ReplayTrace onModel(const RunConfig& cfg, const LogSegment& s) {
  return replaySegment(cfg, s, kModel, ReplayInput::Wheels);
}

// [-] The extended model against contact physics in effective track, skid moment and turning
// torque, in place and on arcs (issue 22: tests/physics/test_engine_vs_model.cpp's kAxleLoads):
// a value read through them is off by up to this fraction of itself.
constexpr double kModelPhysicsAgreement = 0.03;

FitReport fitAsCalibrateDoes(const LogSegment& log, const std::vector<const FitParameter*>& p) {
  FitSettings fs;
  fs.params = p;
  return fitSegments(fitScenario(smoothRoute()), cutWindows({log}, kDefaultWindow_s), fs, onModel);
}

// The value is the truth's within kCoverage standard errors plus the agreement, and the fit said
// `calibrated` (converged, no misfit) with it.
void checkCalibrated(const FitReport& r, const std::string& name, double truth) {
  const ParameterEstimate& e = estimate(r, name);
  INFO(name << " = " << e.value << " +- " << e.std_error << " (truth " << truth << ", from "
            << e.initial << "); chi2_red " << r.reduced_chi_square << ", " << r.termination << "; "
            << e.reason);
  REQUIRE(r.converged);
  CHECK_FALSE(r.misfit);
  REQUIRE(e.identifiable);
  CHECK(std::abs(e.value - truth) <
        kCoverage * e.std_error + kModelPhysicsAgreement * std::abs(truth));
}

}  // namespace

TEST_CASE("calibrate: the floor's grip is recovered from the currents of a commanded physics run",
          "[calibrate][physics][truth]") {
  checkCalibrated(fitAsCalibrateDoes(gripLog(), named({"floor.lateral_friction"})),
                  "floor.lateral_friction", 0.8);
}
