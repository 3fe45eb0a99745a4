#include "sweep/sweep.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "common/input_error.h"
#include "run/run_scenario.h"
#include "scenario/run_checks.h"
#include "trajectory/mission_profile.h"

namespace amr {

const ParamEntry* sweepParam(const std::string& name) {
  const ParamEntry* e = findParam(name);
  if (e && e->sweepable) return e;
  std::string known;
  for (const auto& p : paramRegistry())
    if (p.sweepable) {
      known += (known.empty() ? "" : ", ") + p.name;
      for (const auto& alias : p.aliases) known += " | " + alias;
    }
  throw std::invalid_argument("unknown sweep parameter '" + name + "': expected " + known);
}

std::vector<double> parseValues(const std::string& spec) {
  auto number = [&](const std::string& t) {
    const double x = isDecimalNumber(t) ? std::strtod(t.c_str(), nullptr) : NAN;
    if (!std::isfinite(x))
      throw std::invalid_argument("sweep values '" + spec + "': '" + t +
                                  "' is not a finite number" +
                                  (t.empty() ? " (an empty item)" : ""));
    return x;
  };
  std::vector<std::string> parts;
  std::string part;
  const char sep = spec.find(':') != std::string::npos ? ':' : ',';
  std::istringstream in(spec);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!spec.empty() && spec.back() == sep) parts.push_back("");  // "1,2," has an empty last item
  if (sep == ':') {
    if (parts.size() != 3)
      throw std::invalid_argument("sweep values '" + spec + "': expected FROM:TO:COUNT");
    const double a = number(parts[0]), b = number(parts[1]), n = number(parts[2]);
    if (n < 2 || n != std::floor(n) || n > 10000)
      throw std::invalid_argument("sweep values '" + spec +
                                  "': COUNT must be an integer from 2 to 10000");
    std::vector<double> v;
    for (int i = 0; i < static_cast<int>(n); ++i)
      v.push_back(i + 1 == n ? b : a + (b - a) * i / (n - 1));
    return v;
  }
  std::vector<double> v;
  for (const auto& p : parts) v.push_back(number(p));
  if (v.empty()) throw std::invalid_argument("sweep values are empty");
  return v;
}

namespace {
std::string choiceList(const ParamEntry& p) {
  std::string s;
  for (const auto& n : p.choices) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

double choiceIndex(const ParamEntry& p, const std::string& name) {
  const auto it = std::find(p.choices.begin(), p.choices.end(), name);
  if (it == p.choices.end())
    throw std::invalid_argument("'" + name + "' is not a choice of " + p.name + " (" +
                                choiceList(p) + ")");
  return static_cast<double>(it - p.choices.begin());
}

std::string axisValueText(const ParamEntry& p, double x) {
  const bool index = p.kind == ParamKind::Choice && x >= 0 &&
                     x < static_cast<double>(p.choices.size()) && x == std::floor(x);
  return index ? p.choices[static_cast<size_t>(x)] : showNumber(x);
}

std::vector<double> parseAxisValues(const ParamEntry& p, const std::string& spec) {
  if (p.kind != ParamKind::Choice) return parseValues(spec);
  std::vector<double> v;
  std::string name;
  std::istringstream in(spec);
  while (std::getline(in, name, ',')) {
    try {
      v.push_back(choiceIndex(p, name));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("sweep values '" + spec + "': " + e.what());
    }
  }
  if (spec.empty() || spec.back() == ',')  // "a," has an empty last item
    throw std::invalid_argument("sweep values '" + spec + "': an empty item (expected " +
                                choiceList(p) + ")");
  return v;
}

std::vector<SweepCase> sweepCases(const std::vector<SweepAxis>& axes) {
  std::vector<SweepCase> out{{0, {}}};
  for (const auto& ax : axes) {
    std::vector<SweepCase> next;
    for (const auto& c : out)
      for (double v : ax.values) {
        SweepCase n = c;
        n.values.push_back(v);
        next.push_back(n);
      }
    out = next;
  }
  for (size_t i = 0; i < out.size(); ++i) out[i].index = static_cast<int>(i);
  return out;
}

std::vector<SweepCase> shardOf(const std::vector<SweepCase>& all, int k, int n) {
  // N may exceed the cases (a job array sized before the sweep): the shards past them hold none,
  // write the table's header alone and merge.
  if (n < 1 || k < 1 || k > n) throw std::invalid_argument("shard must be K/N with 1 <= K <= N");
  std::vector<SweepCase> out;
  for (const auto& c : all)
    if (c.index % n == k - 1) out.push_back(c);
  return out;
}

Scenario applyCase(const Scenario& base, const std::vector<SweepAxis>& axes, const SweepCase& c) {
  std::string values;  // "cruise_speed_m_s = 2, payload_kg = 5": where a refusal points
  for (size_t i = 0; i < axes.size(); ++i)
    values +=
        (i ? ", " : "") + axes[i].param->name + " = " + axisValueText(*axes[i].param, c.values[i]);
  const InputLocation swept{"--values", 0, "case " + std::to_string(c.index) + " (" + values + ")"};
  // Each value through its registry entry (the scenario's requirement, the key's range) into the
  // scenario's spec, resolved again: the load-time checks at the swept values.
  ScenarioSpec spec = caseSpec(base);
  for (size_t i = 0; i < axes.size(); ++i) {
    const ParamEntry& p = *axes[i].param;
    if (p.requirement && !p.requirement(spec))
      throw InputError({base.source, 0, p.requires_field}, p.requires_what);
    const Range index{0, static_cast<double>(p.choices.size()) - 1, "",
                      "the index of one of the choices"};
    p.assign(spec, p.kind == ParamKind::Choice ? requireIntegerInRange(c.values[i], swept, index)
                                               : requireInRange(c.values[i], swept, *p.range));
  }
  // The route plan's keys are not swept: a refusal there names the file's line.
  spec.at = {{swept, swept, swept, swept, swept, swept, swept},
             swept,
             {},
             "a route the swept limits can drive",
             spec.at.route_plan};
  spec.given_run.name = base.run.name + "#" + std::to_string(c.index);
  return resolve(spec);
}

namespace {
std::vector<Variant> analyticVariants(const SweepBackends& b) {
  return b.analytic ? std::vector<Variant>{Variant::Paper, Variant::Extended}
                    : std::vector<Variant>{};
}

SweepRow runCase(const Scenario& base, const std::vector<SweepAxis>& axes, const SweepCase& c,
                 const SweepBackends& b) {
  const Scenario sc = applyCase(base, axes, c);
  SweepRow row{c, {}, commandedDistance_m(sc.run.profile)};
  RunOptions opt;
  opt.analytic_variants = analyticVariants(b);
  opt.physics = b.physics;
  opt.physics_tracked = false;
  opt.time_series = false;  // only the totals are kept
  row.results = runScenario(sc, opt).results;
  return row;
}
}  // namespace

SweepLayout sweepLayout(const Scenario& base, const std::vector<SweepAxis>& axes,
                        const std::vector<SweepCase>& all_cases, const SweepBackends& b) {
  SweepLayout l;
  for (Variant v : analyticVariants(b))
    l.backends.push_back(BackendId{BackendId::Engine::Analytic, v, false}.name());
  if (b.physics)
    l.backends.push_back(BackendId{BackendId::Engine::Physics, Variant::Extended, false}.name());
  l.battery = !all_cases.empty() && batteryAccounting(applyCase(base, axes, all_cases.front()).run);
  return l;
}

std::vector<SweepRow> runSweep(const Scenario& base, const std::vector<SweepAxis>& axes,
                               const std::vector<SweepCase>& cases, const SweepBackends& backends,
                               int jobs,
                               const std::function<void(int, int, const SweepRow&)>& progress) {
  // Refuse bad values before any work, and start the longest routes first (a case costs about its
  // duration) so that no thread is left with a long case at the end; rows stay in case order.
  std::vector<double> duration;
  for (const auto& c : cases) duration.push_back(plannedDuration(applyCase(base, axes, c).run));
  std::vector<size_t> order(cases.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return duration[a] > duration[b]; });
  std::vector<SweepRow> rows(cases.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex report;
  std::exception_ptr failure;
  auto worker = [&] {
    for (size_t n; (n = next++) < cases.size();) {
      const size_t i = order[n];
      try {
        rows[i] = runCase(base, axes, cases[i], backends);
      } catch (...) {
        std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
        next = cases.size();
        return;
      }
      std::lock_guard<std::mutex> lock(report);
      if (progress) progress(++done, static_cast<int>(cases.size()), rows[i]);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, jobs); ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {  // no more threads to be had: the ones running do the work
      if (pool.empty()) throw;
      break;
    }
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return rows;
}

}  // namespace amr
