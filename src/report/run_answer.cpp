#include "report/run_answer.h"

#include <cmath>
#include <cstdio>

#include "report/run_writer.h"

namespace amr {
namespace {

std::string format(const char* fmt, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

// A charge in the unit that shows it: mAh under 1 Ah.
std::string charge(double Ah) {
  return std::abs(Ah) < 1 ? format("%.4g mAh", 1e3 * Ah) : format("%.4g Ah", Ah);
}

std::string trustedName(const BackendResult& r) {
  if (r.backend == "physics") return "contact physics";
  if (r.backend == "analytic:extended") return "the extended model";
  return r.backend;
}

const std::string& nameOf(const ScenarioRun& run) { return run.scenario->run.name; }

bool sameRoute(const ScenarioRun& a, const ScenarioRun& b) {
  return a.scenario->route.waypoints_m == b.scenario->route.waypoints_m;
}

// "2.86 mAh, 0.0343 Wh, 18.83 s, peak motor current 1.38 A"
std::string cost(const BackendResult& r) {
  return charge(r.charge_Ah) + ", " + format("%.3g Wh", r.energy_Wh) + ", " +
         format("%.2f s", r.duration_s) + ", peak motor current " +
         format("%.3g A", r.peak_motor_current_A);
}

// The scenarios that drive one route, compared on the backend to trust: the cheapest in charge
// among those that drove as asked first, the others by how much more they draw.
std::string compareStrategies(const std::vector<const ScenarioRun*>& group) {
  const ScenarioRun* best = nullptr;
  for (const ScenarioRun* run : group) {
    const BackendResult* r = trustedResult(*run);
    if (!r || !r->warnings.empty()) continue;
    if (!best || r->charge_Ah < trustedResult(*best)->charge_Ah) best = run;
  }
  if (!best) {
    std::string s = "No way of driving the route of";
    for (const ScenarioRun* run : group) s += " " + nameOf(*run);
    return s + " drove as asked (the warnings below say why): none is an answer.";
  }
  const BackendResult& b = *trustedResult(*best);
  std::string s = nameOf(*best) + " costs least of the " + std::to_string(group.size()) +
                  " ways of driving its route (" + trustedName(b) + "): " + cost(b);
  for (const ScenarioRun* run : group) {
    if (run == best) continue;
    const BackendResult* r = trustedResult(*run);
    if (!r) continue;
    s += "; " + nameOf(*run) + " " +
         (b.charge_Ah > 0 ? format("%+.1f %%", 100 * (r->charge_Ah / b.charge_Ah - 1)) : "") +
         " charge, " + format("%.2f s", r->duration_s) +
         (r->warnings.empty() ? "" : " (with warnings)");
  }
  return s + ".";
}

// The physics run against the extended model, where both ran.
const BackendDifference* physicsAgainstModel(const ScenarioRun& run) {
  for (const BackendDifference& d : run.differences)
    if (d.of.physics() && !d.of.tracked && !d.against.physics() &&
        d.against.variant == Variant::Extended && !d.against.tracked)
      return &d;
  return nullptr;
}

std::string agreement(const std::vector<const ScenarioRun*>& runs) {
  std::string parted;
  double largest = -1;
  const ScenarioRun* at = nullptr;
  int compared = 0;
  for (const ScenarioRun* run : runs) {
    const BackendDifference* d = physicsAgainstModel(*run);
    if (!d) continue;
    ++compared;
    const double gap = std::abs(d->charge_relative);
    if (gap > largest) largest = gap, at = run;
    if (gap > kModelsAgreeCharge)
      parted += (parted.empty() ? "" : ", ") + nameOf(*run) + " (" +
                format("%+.1f %%", 100 * d->charge_relative) + ")";
  }
  if (compared == 0) return "";
  if (!parted.empty())
    return "Contact physics and the extended model part in charge on " + parted + ", beyond the " +
           format("%.0f %%", 100 * kModelsAgreeCharge) +
           " they agree within elsewhere: those figures depend on which model is right (the "
           "differences table says by how much).";
  return "Contact physics and the extended model agree within " + format("%.1f %%", 100 * largest) +
         " in charge" +
         (compared > 1 ? " on every scenario (the largest gap: " + nameOf(*at) + ")" : "") + ".";
}

std::string verdicts(const std::vector<const ScenarioRun*>& runs) {
  size_t count = 0;
  std::string which;
  for (const ScenarioRun* run : runs)
    for (const ScenarioWarning& w : run->warnings()) {
      which += std::string(count++ == 0 ? "" : "; ") + nameOf(*run) +
               (w.backend.empty() ? "" : " " + w.backend) + " " + w.warning.kind;
    }
  if (count == 0) return "Every backend drove as asked: no warning.";
  return std::to_string(count) + (count == 1 ? " warning" : " warnings") +
         " (each in full below): " + which + ".";
}

}  // namespace

const BackendResult* trustedResult(const ScenarioRun& run) {
  const BackendResult* trusted = nullptr;
  for (const BackendResult& r : run.results) {
    if (r.backend == "physics") return &r;
    if (r.backend == "analytic:extended" || !trusted) trusted = &r;
  }
  return trusted;
}

RunAnswer runAnswer(const std::vector<const ScenarioRun*>& runs) {
  RunAnswer a;
  std::vector<bool> done(runs.size(), false);
  for (size_t i = 0; i < runs.size(); ++i) {
    if (done[i]) continue;
    std::vector<const ScenarioRun*> group{runs[i]};
    for (size_t j = i + 1; j < runs.size(); ++j)
      if (!done[j] && sameRoute(*runs[i], *runs[j])) group.push_back(runs[j]), done[j] = true;
    if (group.size() > 1) {
      a.lines.push_back(compareStrategies(group));
    } else if (const BackendResult* r = trustedResult(*runs[i])) {
      a.lines.push_back(nameOf(*runs[i]) + ": " + cost(*r) + " (" + trustedName(*r) + ").");
    }
  }
  for (const ScenarioRun* run : runs) {
    std::string shift = shiftHeadline(*run);
    if (!shift.empty() && shift.back() == '\n') shift.pop_back();
    if (!shift.empty()) a.lines.push_back(shift);
  }
  const std::string agree = agreement(runs);
  if (!agree.empty()) a.lines.push_back(agree);
  a.lines.push_back(verdicts(runs));
  return a;
}

}  // namespace amr
