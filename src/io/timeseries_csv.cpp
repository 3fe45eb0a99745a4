#include "io/timeseries_csv.h"

#include <algorithm>
#include <stdexcept>

#include "io/csv_format.h"

namespace amr {

void writeTimeseriesCsv(std::ostream& out, const std::vector<BackendResult>& results) {
  static const char* kWheel[kWheels] = {"fl", "rl", "fr", "rr"};
  std::string s = "t_s,cmd_v_m_s,cmd_w_rad_s";
  size_t rows = results.empty() ? 0 : results[0].log.size();
  for (const auto& r : results) {
    rows = std::min(rows, r.log.size());
    std::string p = r.backend;
    std::replace(p.begin(), p.end(), ':', '_');
    for (const char* c : {"x_m", "y_m", "theta_rad", "v_m_s", "w_rad_s"}) s += "," + p + "." + c;
    for (const char* q : {"wheel_speed_rad_s", "torque_Nm", "current_A", "voltage_V"})
      for (const char* w : kWheel) s += "," + p + "." + q + "_" + w;
    s += "," + p + ".battery_current_A," + p + ".charge_drawn_Ah," + p + ".energy_drawn_Wh";
  }
  out << s << "\n";
  std::string line;
  for (size_t k = 0; k < rows; ++k) {
    const LogRow& head = results[0].log[k];
    line.clear();
    for (double x : {head.t_s, head.cmd_v_m_s, head.cmd_w_rad_s}) appendNumber(line, x);
    for (const auto& r : results) {
      const LogRow& row = r.log[k];
      if (row.t_s != head.t_s) throw std::logic_error("backend logs are not on one time axis");
      for (double x : {row.pose.x_m, row.pose.y_m, row.pose.theta_rad, row.v_m_s, row.w_rad_s})
        appendNumber(line, x);
      for (const auto* arr : {&row.wheel_speed_rad_s, &row.torque_Nm, &row.current_A, &row.voltage_V})
        for (double x : *arr) appendNumber(line, x);
      for (double x : {row.battery_current_A, row.charge_drawn_Ah, row.energy_drawn_Wh}) appendNumber(line, x);
    }
    line += '\n';
    out << line;
  }
}

}  // namespace amr
