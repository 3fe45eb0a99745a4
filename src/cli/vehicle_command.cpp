#include "cli/vehicle_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <thread>

#include "common/input_error.h"
#include "common/interrupt.h"
#include "io/battery_loader.h"
#include "scenario/scenario.h"
#include "vehicle/mqtt_client.h"
#include "vehicle/vehicle.h"

namespace amr::cli {
namespace {

// The credentials' environment variables (never a flag: a command line is visible to every user).
constexpr const char* kUserEnv = "AMRTWIN_MQTT_USERNAME";
constexpr const char* kPasswordEnv = "AMRTWIN_MQTT_PASSWORD";
// The loop's period [s, wall]: messages are handled and the twins stepped this often.
constexpr double kTick_s = 0.005;
// A twin this far behind the clock [s, wall] is not keeping up: said once on stderr.
constexpr double kLagWarning_s = 0.5;

struct VehicleArgs {
  std::string scenario, broker, manufacturer, serial, interface_name = "uagv";
  std::string backend = "analytic", map_id = "map", password_file, cafile;
  double time_scale = 1, visualization_s = 0.1, state_s = 30, charge_current_A = 0;
  double duration_s = 0;
  int fleet = 0, connect_attempts = 5;
};
VehicleArgs args;

struct Unit {
  std::unique_ptr<Vehicle> vehicle;
  std::unique_ptr<MqttClient> client;
  bool announce = true;
};

std::string password(const VehicleArgs& a) {
  if (!a.password_file.empty()) {
    std::ifstream f(a.password_file);
    std::string line;
    if (!f || !std::getline(f, line))
      throw InputError({a.password_file, 0, "--password-file"},
                       "a file whose first line is the password");
    return line;
  }
  const char* p = std::getenv(kPasswordEnv);
  return p ? p : "";
}

double wallSeconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The scenario's `battery:` line, 0 when it has none.
int batteryLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.rfind("battery:", 0) == 0) return n;
  return 0;
}

// A vehicle reports batteryCharge and batteryVoltage: from a battery model, never from the ideal
// bus (100 % for ever). Refused, naming the presets whose mid-charge voltage is nearest the
// scenario's supply.
void requireBattery(const Scenario& sc, const std::string& path) {
  if (!sc.run.battery.model.ideal) return;
  const double supply_V = sc.run.driver.supply_V;
  std::vector<std::pair<double, std::string>> by_gap;
  for (const std::string& n : batteryPresetNames()) {
    const BatteryParams b = loadBatteryFile(batteryPresetPath(n));
    char what[160];
    std::snprintf(what, sizeof what, "%s (%.3g V at half charge, %.3g Ah)", n.c_str(), b.ocv(0.5),
                  b.capacity_Ah);
    by_gap.emplace_back(std::abs(b.ocv(0.5) - supply_V), what);
  }
  std::sort(by_gap.begin(), by_gap.end());
  std::string presets;
  for (const auto& [gap, what] : by_gap) presets += (presets.empty() ? "" : ", ") + what;
  char supply[32];
  std::snprintf(supply, sizeof supply, "%.3g V", supply_V);
  throw InputError({path, batteryLine(path), "battery"},
                   "a battery model: the vehicle's batteryCharge and batteryVoltage come from it. "
                   "Add `battery: {preset: NAME}` (nearest the " +
                       std::string(supply) + " supply first: " + presets +
                       ") or battery.file (urdf/batteries/*.yaml document one)",
                   "an ideal bus (batteryCharge 100 % for ever)");
}

int runVehicle(const std::string&) {
  const VehicleArgs& a = args;
  const Scenario sc = loadScenario(a.scenario);
  requireBattery(sc, a.scenario);
  const BrokerAddress broker = parseBrokerUrl(a.broker);
  MqttOptions mqtt;
  if (const char* u = std::getenv(kUserEnv)) mqtt.username = u;
  mqtt.password = password(a);
  mqtt.cafile = a.cafile;
  mqtt.connect_attempts = a.connect_attempts;

  const double unix0 =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::vector<Unit> units(a.fleet > 0 ? a.fleet : 1);
  for (std::size_t i = 0; i < units.size(); ++i) {
    VehicleOptions opt;
    opt.interface_name = a.interface_name;
    opt.manufacturer = a.manufacturer;
    opt.serial = a.fleet > 0 ? a.serial + "-" + std::to_string(i + 1) : a.serial;
    opt.backend = a.backend == "physics" ? TwinBackend::Physics : TwinBackend::Analytic;
    opt.time_scale = a.time_scale;
    opt.visualization_interval_s = a.visualization_s;
    opt.state_interval_s = a.state_s;
    opt.map_id = a.map_id;
    opt.charge_current_A = a.charge_current_A;
    Unit& u = units[i];
    u.vehicle = std::make_unique<Vehicle>(sc, opt, unix0);
    Vehicle& v = *u.vehicle;
    mqtt.client_id = "amrtwin-" + opt.manufacturer + "-" + opt.serial;
    mqtt.will_topic = v.topic("connection");
    mqtt.will_payload = [&v](bool retry) { return v.connectionWill(retry).dump(); };
    const std::string prefix = v.topic("");
    u.client = std::make_unique<MqttClient>(
        broker, mqtt, std::vector<std::string>{v.topic("order"), v.topic("instantActions")},
        [&v, prefix](const std::string& topic, const std::string& payload) {
          if (topic.rfind(prefix, 0) == 0) v.receive(topic.substr(prefix.size()), payload);
        },
        [&u] { u.announce = true; });
    std::fprintf(stderr, "amrtwin vehicle: %s online on %s:%d\n", v.topic("").c_str(),
                 broker.host.c_str(), broker.port);
  }

  const auto wall0 = std::chrono::steady_clock::now();
  double worst_lag_s = 0;
  bool warned = false;
  while (pendingSignal() == 0 && (a.duration_s == 0 || wallSeconds(wall0) < a.duration_s)) {
    const double target = wallSeconds(wall0) * a.time_scale;
    for (Unit& u : units) {
      u.client->loop(0);
      if (u.announce && u.client->connected()) {
        u.client->publish(u.vehicle->topic("connection"),
                          u.vehicle->connectionMessage("ONLINE").dump(), true);
        u.vehicle->announce();
        u.announce = false;
      }
      u.vehicle->advanceTo(target);
      for (const OutMessage& m : u.vehicle->takeOutbox())
        u.client->publish(m.topic, m.payload, m.retain);
      for (const std::string& note : u.vehicle->takeNotes())
        std::fprintf(stderr, "amrtwin vehicle %s: note: %s\n", u.vehicle->topic("").c_str(),
                     note.c_str());
    }
    const double lag_s = wallSeconds(wall0) - units.back().vehicle->time() / a.time_scale;
    worst_lag_s = std::max(worst_lag_s, lag_s);
    if (lag_s > kLagWarning_s && !warned) {
      std::fprintf(stderr,
                   "amrtwin vehicle: warning: the twins fall behind the clock (%.2f s): this "
                   "machine does not step %zu vehicle(s) at %gx real time\n",
                   lag_s, units.size(), a.time_scale);
      warned = true;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(kTick_s));
  }
  for (Unit& u : units) {
    u.client->publish(u.vehicle->topic("connection"),
                      u.vehicle->connectionMessage("OFFLINE").dump(), true);
    u.client->disconnect();
  }
  std::fprintf(stderr,
               "amrtwin vehicle: %zu vehicle(s), %s, %gx: twin time %.1f s in %.1f s wall; the "
               "twins were at most %.3f s behind the clock\n",
               units.size(), a.backend.c_str(), a.time_scale, units.back().vehicle->time(),
               wallSeconds(wall0), worst_lag_s);
  const int sig = pendingSignal();
  return sig != 0 ? Interrupted(sig).exitStatus() : 0;
}

}  // namespace

Command addVehicleCommand(CLI::App& app) {
  VehicleArgs& a = args;
  CLI::App* v = app.add_subcommand(
      "vehicle", "be a VDA 5050 2.0 vehicle on an MQTT broker, driving orders on the twin");
  v->add_option("scenario", a.scenario, "scenario file (its robot, battery, limits, start)")
      ->required();
  v->add_option("--broker", a.broker, "mqtt://HOST[:PORT] or mqtts://HOST[:PORT]")->required();
  v->add_option("--manufacturer", a.manufacturer, "the topics' manufacturer")->required();
  v->add_option("--serial", a.serial, "the topics' serial number (with --fleet: S-1..S-N)")
      ->required();
  v->add_option("--interface-name", a.interface_name, "the topics' interface name");
  v->add_option("--time-scale", a.time_scale, "twin seconds per wall second")
      ->check(CLI::Range(1.0, 100.0));
  v->add_option("--backend", a.backend, "analytic or physics")
      ->check(CLI::IsMember({"analytic", "physics"}));
  v->add_option("--fleet", a.fleet, "run N vehicles, serials SERIAL-1..SERIAL-N")
      ->check(CLI::Range(1, 1000));
  v->add_option("--visualization-interval", a.visualization_s, "[s] visualization period")
      ->check(CLI::Range(0.01, 3600.0));
  v->add_option("--state-interval", a.state_s, "[s] a state at least this often")
      ->check(CLI::Range(0.1, 30.0));
  v->add_option("--map-id", a.map_id, "agvPosition's mapId before an order names one");
  v->add_option("--charge-current", a.charge_current_A,
                "[A] the charger's current (default 0.5 C of the battery)")
      ->check(CLI::Range(0.0, 1000.0));
  v->add_option("--connect-attempts", a.connect_attempts,
                "tries to reach the broker at start, with back-off, before giving up")
      ->check(CLI::Range(1, 100));
  v->add_option("--duration", a.duration_s, "[s] wall: stop (OFFLINE) after this; 0: never")
      ->check(CLI::Range(0.0, 1e9));
  v->add_option("--password-file", a.password_file,
                std::string("the password's file (first line); else $") + kPasswordEnv +
                    "; the user name from $" + kUserEnv);
  v->add_option("--cafile", a.cafile, "TLS: the broker's CA certificate (PEM)");
  return {v, runVehicle};
}

}  // namespace amr::cli
