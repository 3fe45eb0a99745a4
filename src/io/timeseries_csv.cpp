#include "io/timeseries_csv.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "io/csv_format.h"
#include "results/log_spool.h"

namespace amr {

namespace {
// Every row of one backend's log in order: from memory, or from its spool for a long run.
class LogReader {
 public:
  explicit LogReader(const BackendResult& r) : r_(r) {
    if (r_.full_log) r_.full_log->rewind();
  }
  size_t size() const {
    return r_.full_log ? static_cast<size_t>(r_.full_log->size()) : r_.log.size();
  }
  const LogRow& next() {
    if (!r_.full_log) return r_.log[k_++];
    if (!r_.full_log->next(row_)) throw std::logic_error("log spool shorter than its row count");
    return row_;
  }

 private:
  const BackendResult& r_;
  size_t k_ = 0;
  LogRow row_{};
};
}  // namespace

void writeTimeseriesCsv(std::ostream& out, const std::vector<BackendResult>& results) {
  // The drive log's names (io/drive_log.h) and its wheel order, so that one backend's columns are
  // a log `amrtwin replay` reads as they are.
  static const char* kWheel[kWheels] = {"fl", "fr", "rl", "rr"};
  static const int kLogOrder[kWheels] = {kFrontLeft, kFrontRight, kRearLeft, kRearRight};
  std::string s = "t_s,cmd_v_m_s,cmd_w_rad_s";
  std::vector<LogReader> logs(results.begin(), results.end());
  // A battery can end each backend's run at its own time (its cutoff): every row of the longest
  // log, with empty cells for the backends that had ended. Otherwise the logs have one length.
  const bool battery = !results.empty() && results[0].battery.present;
  size_t rows = logs.empty() ? 0 : logs[0].size();
  for (size_t b = 0; b < results.size(); ++b) {
    rows = battery ? std::max(rows, logs[b].size()) : std::min(rows, logs[b].size());
    std::string p = results[b].backend;
    std::replace(p.begin(), p.end(), ':', '_');
    for (const char* c : {"x_m", "y_m", "yaw_rad", "vx_m_s", "yaw_rate_rad_s"})
      s += "," + p + "." + c;
    for (const char* q : {"wheel_%s_rad_s", "torque_%s_Nm", "current_%s_A", "voltage_%s_V"})
      for (const char* w : kWheel) {
        char name[32];
        std::snprintf(name, sizeof name, q, w);
        s += "," + p + "." + name;
      }
    s += "," + p + ".battery_A," + p + ".charge_drawn_Ah," + p + ".energy_drawn_Wh";
    if (battery) s += "," + p + ".soc," + p + ".battery_V";
  }
  const size_t cells = 5 + 4 * kWheels + 3 + (battery ? 2 : 0);  // a backend's columns
  out << s << "\n";
  std::string line;
  std::vector<const LogRow*> row(logs.size());
  for (size_t k = 0; k < rows; ++k) {
    line.clear();
    const LogRow* head = nullptr;
    for (size_t b = 0; b < logs.size(); ++b) {
      row[b] = k < logs[b].size() ? &logs[b].next() : nullptr;
      if (!head) head = row[b];
    }
    for (double x : {head->t_s, head->cmd_v_m_s, head->cmd_w_rad_s}) appendNumber(line, x);
    for (const LogRow* r : row) {
      if (!r) {
        line.append(cells, ',');
        continue;
      }
      if (r->t_s != head->t_s) throw std::logic_error("backend logs are not on one time axis");
      for (double x : {r->pose.x_m, r->pose.y_m, r->pose.theta_rad, r->v_m_s, r->w_rad_s})
        appendNumber(line, x);
      for (const auto* arr : {&r->wheel_speed_rad_s, &r->torque_Nm, &r->current_A, &r->voltage_V})
        for (int w : kLogOrder) appendNumber(line, (*arr)[w]);
      for (double x : {r->battery_current_A, r->charge_drawn_Ah, r->energy_drawn_Wh})
        appendNumber(line, x);
      if (battery)
        for (double x : {r->soc, r->battery_voltage_V}) appendNumber(line, x);
    }
    line += '\n';
    out << line;
  }
}

}  // namespace amr
