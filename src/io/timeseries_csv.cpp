#include "io/timeseries_csv.h"

#include <algorithm>
#include <stdexcept>

#include "io/csv_format.h"
#include "sim/log_spool.h"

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
  static const char* kWheel[kWheels] = {"fl", "rl", "fr", "rr"};
  std::string s = "t_s,cmd_v_m_s,cmd_w_rad_s";
  std::vector<LogReader> logs(results.begin(), results.end());
  size_t rows = logs.empty() ? 0 : logs[0].size();
  for (size_t b = 0; b < results.size(); ++b) {
    rows = std::min(rows, logs[b].size());
    std::string p = results[b].backend;
    std::replace(p.begin(), p.end(), ':', '_');
    for (const char* c : {"x_m", "y_m", "theta_rad", "v_m_s", "w_rad_s"}) s += "," + p + "." + c;
    for (const char* q : {"wheel_speed_rad_s", "torque_Nm", "current_A", "voltage_V"})
      for (const char* w : kWheel) s += "," + p + "." + q + "_" + w;
    s += "," + p + ".battery_current_A," + p + ".charge_drawn_Ah," + p + ".energy_drawn_Wh";
  }
  out << s << "\n";
  std::string line;
  for (size_t k = 0; k < rows; ++k) {
    line.clear();
    double head_t_s = 0;
    for (size_t b = 0; b < logs.size(); ++b) {
      const LogRow& row = logs[b].next();
      if (b == 0) {
        head_t_s = row.t_s;
        for (double x : {row.t_s, row.cmd_v_m_s, row.cmd_w_rad_s}) appendNumber(line, x);
      } else if (row.t_s != head_t_s) {
        throw std::logic_error("backend logs are not on one time axis");
      }
      for (double x : {row.pose.x_m, row.pose.y_m, row.pose.theta_rad, row.v_m_s, row.w_rad_s})
        appendNumber(line, x);
      for (const auto* arr :
           {&row.wheel_speed_rad_s, &row.torque_Nm, &row.current_A, &row.voltage_V})
        for (double x : *arr) appendNumber(line, x);
      for (double x : {row.battery_current_A, row.charge_drawn_Ah, row.energy_drawn_Wh})
        appendNumber(line, x);
    }
    line += '\n';
    out << line;
  }
}

}  // namespace amr
