#include "report/figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/interrupt.h"
#include "render/offscreen_renderer.h"
#include "render/scale_bar.h"
#include "report/log_playback.h"
#include "report/plot.h"
#include "report/run_scene.h"

namespace amr {
namespace {

// The perspective overview's free border: 8 % of each half-side.
constexpr double kOverviewMarginFraction = 0.08;

std::string slug(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

}  // namespace

std::vector<Figure> writeSnapshots(const ScenarioRun& run, const PictureOptions& opt,
                                   const std::string& dir, const std::string& rel) {
  const Scenario& sc = *run.scenario;
  const BackendResult& shown = shownBackend(run);
  RunScene rs = runScene(run);
  Scene& scene = rs.scene;

  OffscreenRenderer renderer;
  Image img;
  std::vector<Figure> out;
  std::filesystem::create_directories(dir);
  auto shoot = [&](const Camera& cam, const std::string& name, const std::string& caption,
                   bool scale_bar = false) {
    renderer.render(scene, cam, img);
    if (scale_bar) drawScaleBar(img, cam);
    writePng(img, dir + "/" + name);
    out.push_back({rel + name, caption});
  };

  // Overviews: every path, the robot where it ended; from above with a scale bar.
  scene.robots = {rs.end};
  const Camera top = topDownFraming(rs.lo, rs.hi, opt.width_px, opt.height_px, kOverviewMargin_m);
  shoot(top, "overview_top.png",
        "From above: commanded path (grey) and the driven paths; the " + shown.backend +
            " robot at the end; the bar is " + scaleBarFor(top).label,
        true);
  shoot(obliqueFraming(rs.framed, opt.width_px, opt.height_px, opt.camera_elevation_deg,
                       opt.camera_azimuth_deg, opt.fov_deg, kOverviewMarginFraction),
        "overview_perspective.png", "Perspective overview");
  const double close_up_m =
      closeUpDistance(rs, opt, static_cast<double>(opt.width_px) / opt.height_px);

  std::vector<ProfileEvent> moments = sc.run.profile.events();
  for (double t : opt.extra_times_s) moments.push_back({t, "t = " + std::to_string(t) + " s"});
  int k = 0;
  for (const auto& e : moments) {
    throwIfInterrupted();
    const RobotPose p = LogPlayback(shown).poseAt(e.t_s);  // event times are not in order
    scene.robots = {p};
    char name[64];
    std::snprintf(name, sizeof name, "event_%02d_%s.png", k++, slug(e.label).c_str());
    char caption[160];
    std::snprintf(caption, sizeof caption, "%s at t = %.2f s (%s)", e.label.c_str(), e.t_s,
                  shown.backend.c_str());
    shoot(obliqueView({p.x_m, p.y_m, 0.05}, close_up_m, opt.width_px, opt.height_px,
                      opt.camera_elevation_deg, opt.camera_azimuth_deg, opt.fov_deg),
          name, caption);
  }
  return out;
}

std::vector<Figure> writeScenarioCharts(const ScenarioRun& run, const std::string& dir,
                                        const std::string& rel) {
  std::filesystem::create_directories(dir);
  std::vector<Figure> out;
  const std::string name = run.scenario->run.name;

  std::vector<Series> paths;
  Series cmd{"commanded", {}, {}, backendColour("command"), 1.5, true};
  for (const auto& p : commandedPath(run)) {
    cmd.x.push_back(p.x());
    cmd.y.push_back(p.y());
  }
  paths.push_back(cmd);
  for (const auto& r : run.results) {
    Series s{r.backend, {}, {}, backendColour(r.backend)};
    for (const auto& row : r.log) {
      s.x.push_back(row.pose.x_m);
      s.y.push_back(row.pose.y_m);
    }
    paths.push_back(s);
  }
  linePlot(dir + "/xy_paths.png", {name + ": paths", "x [m]", "y [m]", 700, 650, true}, paths);
  out.push_back({rel + "xy_paths.png", "XY paths: commanded, analytic and physics"});

  std::vector<Series> current, torque;
  for (const auto& r : run.results) {
    Series s{r.backend, {}, {}, backendColour(r.backend)};
    for (const auto& row : r.log) {
      s.x.push_back(row.t_s);
      s.y.push_back(row.battery_current_A);
    }
    current.push_back(s);
    if ((!r.id.physics() && r.id.variant == Variant::Paper) || r.id.tracked) continue;
    for (int side = 0; side < 2; ++side) {
      Series t{r.backend + (side ? " right" : " left"),
               {},
               {},
               backendColour(r.backend),
               1.6,
               side == 1};
      for (const auto& row : r.log) {
        t.x.push_back(row.t_s);
        t.y.push_back(side ? row.torque_Nm[kFrontRight] + row.torque_Nm[kRearRight]
                           : row.torque_Nm[kFrontLeft] + row.torque_Nm[kRearLeft]);
      }
      torque.push_back(t);
    }
  }
  linePlot(dir + "/battery_current.png",
           {name + ": battery current", "time [s]", "battery current [A]"}, current);
  out.push_back(
      {rel + "battery_current.png", "Battery current (all four motors through the driver)"});
  linePlot(dir + "/wheel_torques.png",
           {name + ": side torques", "time [s]", "side torque tau_l, tau_r [N m]"}, torque);
  out.push_back(
      {rel + "wheel_torques.png", "Side torques: extended model against contact physics"});

  if (!run.results.empty() && run.results.front().battery.present) {
    std::vector<Series> soc, volts;
    for (const auto& r : run.results) {
      Series a{r.backend, {}, {}, backendColour(r.backend)};
      Series b = a;
      for (const auto& row : r.log) {
        a.x.push_back(row.t_s / 3600.0);
        a.y.push_back(100.0 * row.soc);
        b.x.push_back(row.t_s / 3600.0);
        b.y.push_back(row.battery_voltage_V);
      }
      soc.push_back(a);
      volts.push_back(b);
    }
    linePlot(dir + "/battery_soc.png", {name + ": state of charge", "time [h]", "SoC [%]"}, soc);
    out.push_back({rel + "battery_soc.png", "Battery state of charge"});
    linePlot(dir + "/battery_voltage.png",
             {name + ": battery terminal voltage (the driver's supply)", "time [h]",
              "terminal voltage [V]"},
             volts);
    out.push_back({rel + "battery_voltage.png",
                   "Battery terminal voltage: the sag under load limits the motors"});
  }

  const std::vector<std::string> cats = {"copper",  "gear+brush", "sliding", "rolling",
                                         "viscous", "kinetic",    "regen"};
  std::vector<BarGroup> bars;
  for (const auto& r : run.results) {
    const EnergyLedger& L = r.ledger;
    bars.push_back(
        {r.backend,
         {L.copper_loss_J, L.gear_friction_loss_J, L.sliding_friction_J, L.rolling_resistance_J,
          L.viscous_J, std::max(0.0, L.kinetic_energy_change_J), L.regenerated_J},
         backendColour(r.backend)});
  }
  barPlot(dir + "/energy_ledger.png", {name + ": where the energy went", "", "energy [J]"}, cats,
          bars);
  out.push_back({rel + "energy_ledger.png", "Energy ledger per backend"});
  return out;
}

std::vector<Figure> writeComparisonCharts(const std::vector<ScenarioRun>& runs,
                                          const std::string& dir) {
  static const Eigen::Vector3i kPalette[] = {{214, 39, 40},   {31, 119, 180}, {44, 160, 44},
                                             {148, 103, 189}, {255, 127, 14}, {140, 86, 75}};
  // One backend shown for every experiment: named in the titles, so that the legend's labels
  // are the experiments' names alone and fit beside the box.
  bool one_backend = true;
  for (const ScenarioRun& run : runs)
    one_backend = one_backend && shownBackend(run).backend == shownBackend(runs[0]).backend;
  const std::string of =
      one_backend && !runs.empty() ? " (" + shownBackend(runs[0]).backend + ")" : "";
  std::vector<Series> current, charge;
  for (size_t i = 0; i < runs.size(); ++i) {
    const BackendResult& r = shownBackend(runs[i]);
    const Eigen::Vector3i c = kPalette[i % 6];
    Series a{
        runs[i].scenario->run.name + (one_backend ? "" : " (" + r.backend + ")"), {}, {}, c, 1.6};
    Series q = a;
    for (const auto& row : r.log) {
      a.x.push_back(row.t_s);
      a.y.push_back(row.battery_current_A);
      q.x.push_back(row.t_s);
      q.y.push_back(row.charge_drawn_Ah * 1000.0);
    }
    current.push_back(a);
    charge.push_back(q);
  }
  std::filesystem::create_directories(dir);
  linePlot(dir + "/current_strategies.png",
           {"Battery current, every experiment" + of, "time [s]", "battery current [A]"}, current);
  linePlot(dir + "/charge_strategies.png",
           {"Charge drawn from the battery" + of, "time [s]", "charge [mAh]"}, charge);
  return {{"current_strategies.png",
           "Battery current of every experiment (the paper's Figs. 4 and 7, with real currents)"},
          {"charge_strategies.png", "Cumulative charge drawn from the battery"}};
}

}  // namespace amr
