#include "report/skidpad_chart.h"

#include "report/plot.h"

namespace amr {
namespace {

Series curve(const SkidpadResult& r, const std::string& label, double CircleFigures::*field,
             bool model, const Eigen::Vector3i& rgb) {
  Series s{label, {}, {}, rgb, 2.0, model};
  for (const SkidpadCircle& c : r.circles) {
    if (!model && !c.usable()) continue;     // a saturated or unsettled window measures no circle
    if (model && !c.model.solved) continue;  // nor a model without a solution
    s.x.push_back(c.radius_m);
    s.y.push_back((model ? c.model : c.measured).*field);
  }
  return s;
}

}  // namespace

void writeSkidpadCharts(const SkidpadResult& r, const OutputDir& out) {
  const Eigen::Vector3i physics = backendColour("physics"),
                        model = backendColour("analytic:extended");
  const Eigen::Vector3i bus{214, 39, 40};
  const std::string x = "circle radius [m] (0: in place)";
  linePlot(out.path("resistance_moment.png"),
           {"Resistance moment b(F_R - F_L) on steady circles", x, "moment [N m]"},
           {curve(r, "physics", &CircleFigures::resistance_moment_Nm, false, physics),
            curve(r, "extended model", &CircleFigures::resistance_moment_Nm, true, model)});
  linePlot(out.path("power.png"), {"Power on steady circles", x, "power [W]"},
           {curve(r, "wheel power, physics", &CircleFigures::wheel_power_W, false, physics),
            curve(r, "wheel power, extended model", &CircleFigures::wheel_power_W, true, model),
            curve(r, "bus power, physics", &CircleFigures::bus_power_W, false, bus),
            curve(r, "bus power, extended model", &CircleFigures::bus_power_W, true, bus)});
  linePlot(out.path("track_ratio.png"),
           {"Effective track / geometric track (wheel_separation_multiplier)", x, "ratio [-]"},
           {curve(r, "physics", &CircleFigures::track_ratio, false, physics),
            curve(r, "extended model", &CircleFigures::track_ratio, true, model)});
}

}  // namespace amr
