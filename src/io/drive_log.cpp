#include "io/drive_log.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "analytic/kinematics.h"
#include "common/angles.h"
#include "common/input_error.h"

namespace amr {
namespace {

// The canonical columns. Per wheel: fl, fr, rl, rr.
enum Col {
  kSegment,
  kT,
  kWheelL,
  kWheelR,
  kWheelFL,
  kWheelFR,
  kWheelRL,
  kWheelRR,
  kCmdL,
  kCmdR,
  kCmdV,
  kCmdW,
  kX,
  kY,
  kYaw,
  kVx,
  kVy,
  kYawRate,
  kCurL,
  kCurR,
  kCurFL,
  kCurFR,
  kCurRL,
  kCurRR,
  kVoltL,
  kVoltR,
  kVoltFL,
  kVoltFR,
  kVoltRL,
  kVoltRR,
  kBattV,
  kBattA,
  kCols
};
const std::array<const char*, kCols> kNames = {"segment",
                                               "t_s",
                                               "wheel_left_rad_s",
                                               "wheel_right_rad_s",
                                               "wheel_fl_rad_s",
                                               "wheel_fr_rad_s",
                                               "wheel_rl_rad_s",
                                               "wheel_rr_rad_s",
                                               "cmd_left_rad_s",
                                               "cmd_right_rad_s",
                                               "cmd_v_m_s",
                                               "cmd_w_rad_s",
                                               "x_m",
                                               "y_m",
                                               "yaw_rad",
                                               "vx_m_s",
                                               "vy_m_s",
                                               "yaw_rate_rad_s",
                                               "current_left_A",
                                               "current_right_A",
                                               "current_fl_A",
                                               "current_fr_A",
                                               "current_rl_A",
                                               "current_rr_A",
                                               "voltage_left_V",
                                               "voltage_right_V",
                                               "voltage_fl_V",
                                               "voltage_fr_V",
                                               "voltage_rl_V",
                                               "voltage_rr_V",
                                               "battery_V",
                                               "battery_A"};

// Columns that come only together (a pose is x, y and yaw; a side pair both sides).
const std::vector<std::vector<Col>> kGroups = {{kWheelL, kWheelR},
                                               {kWheelFL, kWheelFR, kWheelRL, kWheelRR},
                                               {kCmdL, kCmdR},
                                               {kCmdV, kCmdW},
                                               {kX, kY, kYaw},
                                               {kCurL, kCurR},
                                               {kCurFL, kCurFR, kCurRL, kCurRR},
                                               {kVoltL, kVoltR},
                                               {kVoltFL, kVoltFR, kVoltRL, kVoltRR}};

// [rad/s] a wheel speed beyond this was not measured on a robot: 9500 rpm at the wheel, a motor's
// speed before its gearbox.
constexpr double kMaxWheelSpeed_rad_s = 1000;
// A measured current beyond this many stall currents is a unit or a sensor error.
constexpr double kMaxCurrentPerStall = 10;
// Any value beyond this is no measurement in SI units (a Unix time in s is 2e9, a UTM coordinate
// in m 1e7): its differences would lose every digit.
constexpr double kMaxMagnitude = 1e12;
// A segment number is held as a whole number (long).
constexpr double kMaxSegment = 1e15;
// A step in t_s over this many median steps starts a segment (the log's recording paused).
constexpr double kGapPerMedianStep = 5;

std::optional<int> canonical(const std::string& name) {
  for (int c = 0; c < kCols; ++c)
    if (name == kNames[c]) return c;
  return std::nullopt;
}

std::string canonicalList() {
  std::string s;
  for (const char* n : kNames) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

// A run's timeseries.csv (io/timeseries_csv.h) holds each backend's columns as
// "<backend>.<canonical name>" beside t_s and the commands. With one backend it is a drive log:
// the prefix is taken off the names (true), and the columns a log does not have (the motors'
// torques, the charge and energy drawn, the state of charge) are ignored. Several backends are
// refused: which one is the robot is the user's choice (`amrtwin run --backend`, or --columns).
const std::array<const char*, 4> kRunOnlyColumns = {"torque_", "charge_drawn_Ah", "energy_drawn_Wh",
                                                    "soc"};
bool isRunOnlyColumn(const std::string& name) {
  for (const char* c : kRunOnlyColumns)
    if (name.rfind(c, 0) == 0) return true;
  return false;
}
bool takeRunPrefix(std::vector<std::string>& names, const std::string& path) {
  std::string prefix;
  for (const std::string& n : names) {
    const size_t dot = n.find('.');
    if (dot == std::string::npos) continue;
    const std::string p = n.substr(0, dot + 1);
    if (prefix.empty()) prefix = p;
    if (p != prefix)
      throw InputError({path, 1, n},
                       "one backend's columns (a run of one backend: `amrtwin run --backend "
                       "physics --tracking off`; or --columns NAME=HEADER)",
                       "columns of " + prefix.substr(0, prefix.size() - 1) + " and " +
                           p.substr(0, p.size() - 1));
  }
  if (prefix.empty()) return false;
  for (std::string& n : names)
    if (n.rfind(prefix, 0) == 0) n.erase(0, prefix.size());
  return true;
}

bool isWheelSpeed(int c) { return c >= kWheelL && c <= kCmdR; }
bool isCurrent(int c) { return (c >= kCurL && c <= kCurRR) || c == kBattA; }

// A cell as a number: decimal in its whole (no "nan", "inf", "0x1"), else nullopt.
std::optional<double> parseCell(const char* b, const char* e) {
  while (b < e && (*b == ' ' || *b == '\t')) ++b;
  while (e > b && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r')) --e;
  if (b == e) return std::nullopt;
  for (const char* p = b; p < e; ++p)
    if (!((*p >= '0' && *p <= '9') || *p == '+' || *p == '-' || *p == '.' || *p == 'e' ||
          *p == 'E'))
      return std::nullopt;
  char buf[64];
  const size_t n = static_cast<size_t>(e - b);
  if (n >= sizeof buf) return std::nullopt;
  std::copy(b, e, buf);
  buf[n] = '\0';
  char* end = nullptr;
  const double x = std::strtod(buf, &end);
  if (end != buf + n || !std::isfinite(x)) return std::nullopt;
  return x;
}

// Every series of a segment, by column (the fields of LogSegment the file fills).
std::vector<double>* series(LogSegment& s, int c) {
  switch (c) {
    case kT:
      return &s.t_s;
    case kWheelL:
      return &s.wheel_left_rad_s;
    case kWheelR:
      return &s.wheel_right_rad_s;
    case kWheelFL:
      return &s.wheel_fl_rad_s;
    case kWheelFR:
      return &s.wheel_fr_rad_s;
    case kWheelRL:
      return &s.wheel_rl_rad_s;
    case kWheelRR:
      return &s.wheel_rr_rad_s;
    case kCmdL:
      return &s.cmd_left_rad_s;
    case kCmdR:
      return &s.cmd_right_rad_s;
    case kX:
      return &s.x_m;
    case kY:
      return &s.y_m;
    case kYaw:
      return &s.yaw_rad;
    case kVx:
      return &s.vx_m_s;
    case kVy:
      return &s.vy_m_s;
    case kYawRate:
      return &s.yaw_rate_rad_s;
    case kCurL:
      return &s.current_left_A;
    case kCurR:
      return &s.current_right_A;
    case kVoltL:
      return &s.voltage_left_V;
    case kVoltR:
      return &s.voltage_right_V;
    case kBattV:
      return &s.battery_V;
    case kBattA:
      return &s.battery_A;
    default:
      return nullptr;  // segment, body commands and per-wheel currents: derived below
  }
}

std::vector<std::vector<double>*> allSeries(LogSegment& s) {
  std::vector<std::vector<double>*> v;
  for (int c = 0; c < kCols; ++c)
    if (std::vector<double>* p = series(s, c)) v.push_back(p);
  return v;
}

// The sensors whose rows can repeat (DriveLog::repeats), each by the series it writes. The wheel
// speeds are the replay's input; the others are what a twin is compared with. Commands are not a
// sensor: a command holds its value by nature.
struct Sensor {
  const char* name;
  std::vector<std::vector<double> LogSegment::*> series;
  bool input;
};
const std::vector<Sensor> kSensors = {
    {"wheel speeds",
     {&LogSegment::wheel_left_rad_s, &LogSegment::wheel_right_rad_s, &LogSegment::wheel_fl_rad_s,
      &LogSegment::wheel_fr_rad_s, &LogSegment::wheel_rl_rad_s, &LogSegment::wheel_rr_rad_s},
     true},
    {"pose", {&LogSegment::x_m, &LogSegment::y_m, &LogSegment::yaw_rad}, false},
    {"body velocity", {&LogSegment::vx_m_s, &LogSegment::vy_m_s}, false},
    {"yaw rate", {&LogSegment::yaw_rate_rad_s}, false},
    {"motor currents", {&LogSegment::current_left_A, &LogSegment::current_right_A}, false},
    {"motor voltages", {&LogSegment::voltage_left_V, &LogSegment::voltage_right_V}, false},
    {"battery voltage", {&LogSegment::battery_V}, false},
    {"battery current", {&LogSegment::battery_A}, false},
};

// Row i (i >= 1) of a sensor repeats when every series it has in s equals row i - 1 bit for bit,
// and not all are zero (a wheel at rest reads 0 from any encoder, a current at rest 0 too).
std::vector<bool> repeatedRows(const LogSegment& s, const Sensor& sensor) {
  std::vector<const std::vector<double>*> v;
  for (auto m : sensor.series)
    if ((s.*m).size() == s.size()) v.push_back(&(s.*m));
  std::vector<bool> rep(s.size(), false);
  if (v.empty()) return rep;
  for (size_t i = 1; i < s.size(); ++i) {
    bool same = true, zero = true;
    for (const std::vector<double>* x : v) {
      same = same && (*x)[i] == (*x)[i - 1];
      zero = zero && (*x)[i] == 0;
    }
    rep[i] = same && !zero;
  }
  return rep;
}

bool measures(const LogSegment& s, const Sensor& sensor) {
  for (auto m : sensor.series)
    if ((s.*m).size() == s.size() && s.size() > 0) return true;
  return false;
}

// A sensor slower than the rows (kSlowSensorRepeatFraction), by its repeats.
bool slower(const std::vector<bool>& rep) {
  const long repeated = std::count(rep.begin(), rep.end(), true);
  const long fresh = long(rep.size()) - 1 - repeated;  // new values after the first
  return fresh >= 2 && double(repeated) >= kSlowSensorRepeatFraction * double(rep.size() - 1);
}

// The repeated values of x (rep[i]: a copy of the row before) replaced by the straight line in t
// between the new samples on either side; those after the last new sample are left. Returns how
// many were replaced.
long interpolateRepeats(std::vector<double>& x, const std::vector<double>& t,
                        const std::vector<bool>& rep) {
  long n = 0;
  size_t last = 0;  // the last new sample
  for (size_t i = 1; i < x.size(); ++i) {
    if (rep[i]) continue;
    for (size_t k = last + 1; k < i; ++k) {
      const double f = (t[k] - t[last]) / (t[i] - t[last]);
      x[k] = x[last] + f * (x[i] - x[last]);
      ++n;
    }
    last = i;
  }
  return n;
}

class Reader {
 public:
  Reader(const LogReadOptions& o, DriveLog& log, const std::function<void(LogSegment&&)>& take)
      : o_(o), log_(log), take_(take) {
    for (const auto& [name, header] : o.columns)
      if (!canonical(name))
        throw InputError({"command line", 0, "--columns"},
                         "a canonical column name (" + canonicalList() + ")", "'" + name + "'");
    for (const auto& [name, factor] : o.scale) {
      if (!canonical(name))
        throw InputError({"command line", 0, "--column-scale"},
                         "a canonical column name (" + canonicalList() + ")", "'" + name + "'");
      if (!std::isfinite(factor) || factor == 0)
        throw InputError({"command line", 0, "--column-scale"},
                         "a finite non-zero factor for " + name, showNumber(factor));
    }
  }

  void file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in || std::filesystem::is_directory(path))
      throw InputError({path, 0, ""}, "a readable drive-log CSV file", "cannot open it");
    log_.sources.push_back(path);
    path_ = path;
    std::string line;
    if (!std::getline(in, line))
      throw InputError({path, 1, "header"}, "a header line of column names", "an empty file");
    header(line);
    const bool progress = o_.show_progress && ::isatty(2);
    const double size = progress ? static_cast<double>(std::filesystem::file_size(path)) : 0;
    auto shown = std::chrono::steady_clock::now();
    line_ = 1;
    have_seg_ = false;
    while (std::getline(in, line)) {
      ++line_;
      if ((line_ & 0xffff) == 0 && progress &&
          std::chrono::steady_clock::now() - shown > std::chrono::milliseconds(500)) {
        shown = std::chrono::steady_clock::now();
        std::fprintf(stderr, "\rreading %s: %ld lines, %.0f %%", path.c_str(), line_,
                     100.0 * static_cast<double>(in.tellg()) / std::max(size, 1.0));
      }
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      try {
        row(line);
      } catch (const InputError&) {
        if (!o_.skip_bad_rows) throw;
        ++log_.rows_skipped;
      }
    }
    if (progress) std::fprintf(stderr, "\rreading %s: %ld lines, done\n", path.c_str(), line_);
    finish();
  }

 private:
  const LogReadOptions& o_;
  DriveLog& log_;
  const std::function<void(LogSegment&&)>& take_;
  std::string path_;
  long line_ = 0;
  std::vector<int> col_of_cell_;  // canonical column of each cell, or -1 (ignored)
  std::array<bool, kCols> has_{};
  size_t cells_ = 0;
  LogSegment seg_;
  bool have_seg_ = false;
  double seg_value_ = 0;
  long next_id_ = 0;
  std::array<double, kCols> x_{};
  bool segment_column_ = false;
  bool cut_ = false;  // the segment under way has been cut into pieces
  double last_t_ = 0;
  bool have_last_t_ = false;

  InputLocation at(const char* field) const { return {path_, static_cast<int>(line_), field}; }

  void header(const std::string& line) {
    std::map<std::string, std::string> by_header;  // header -> canonical (mapped)
    for (const auto& [name, h] : o_.columns) by_header[h] = name;
    col_of_cell_.clear();
    has_.fill(false);
    std::vector<std::string> names;
    size_t b = 0;
    while (true) {
      const size_t e = line.find(',', b);
      std::string cell = line.substr(b, e == std::string::npos ? std::string::npos : e - b);
      const auto l = cell.find_first_not_of(" \t\r"), r = cell.find_last_not_of(" \t\r");
      names.push_back(l == std::string::npos ? "" : cell.substr(l, r - l + 1));
      if (e == std::string::npos) break;
      b = e + 1;
    }
    const bool run_log = o_.columns.empty() && takeRunPrefix(names, path_);
    for (const std::string& h : names) {
      const InputLocation where{path_, 1, h};
      std::optional<int> c;
      if (auto m = by_header.find(h); m != by_header.end())
        c = canonical(m->second);
      else if (!o_.columns.count(h))  // a canonical name another header was mapped onto is not
        c = canonical(h);             // taken twice
      if (!c && o_.columns.empty() && !(run_log && isRunOnlyColumn(h)))
        throw InputError(where,
                         "a canonical column name (" + canonicalList() +
                             "), or --columns NAME=HEADER to map another log's headers",
                         "an unknown column");
      if (c && has_[*c])
        throw InputError(where, "each column once", std::string("a second ") + kNames[*c]);
      if (c) {
        has_[*c] = true;
        log_.columns_used.push_back(kNames[*c]);
      } else {
        log_.columns_ignored.push_back(h);
      }
      col_of_cell_.push_back(c ? *c : -1);
    }
    cells_ = names.size();
    for (const auto& [name, h] : o_.columns)
      if (std::find(names.begin(), names.end(), h) == names.end())
        throw InputError({path_, 1, h}, "the header --columns maps " + name + " onto",
                         "no such column");
    if (!has_[kT]) throw InputError({path_, 1, "t_s"}, "a time column t_s [s]", "none");
    for (const auto& g : kGroups) {
      const long n = std::count_if(g.begin(), g.end(), [&](Col c) { return has_[c]; });
      if (n == 0 || n == static_cast<long>(g.size())) continue;
      std::string all;
      for (Col c : g) all += (all.empty() ? "" : ", ") + std::string(kNames[c]);
      for (Col c : g)
        if (!has_[c])
          throw InputError({path_, 1, kNames[c]}, "the columns " + all + " together", "it missing");
    }
    if (has_[kCmdV] && !(o_.wheel_radius_m > 0 && o_.track_m > 0))
      throw InputError({path_, 1, "cmd_v_m_s"},
                       "wheel-speed commands, or a robot whose wheel radius and track turn body "
                       "commands into them");
    if (has_[kCmdV] && has_[kCmdL])
      throw InputError({path_, 1, "cmd_v_m_s"},
                       "one kind of command: per side (cmd_left_rad_s) or body (cmd_v_m_s)",
                       "both");
    segment_column_ = has_[kSegment];
  }

  void row(const std::string& line) {
    size_t n = 0;
    const char* p = line.data();
    const char* end = p + line.size();
    while (true) {
      const char* e = std::find(p, end, ',');
      if (n < cells_) {
        const int c = col_of_cell_[n];
        if (c >= 0) {
          const std::optional<double> x = parseCell(p, e);
          if (!x) throw InputError(at(kNames[c]), "a number", "'" + std::string(p, e) + "'");
          const auto f = o_.scale.find(kNames[c]);
          x_[c] = f == o_.scale.end() ? *x : *x * f->second;
          check(c, x_[c]);
        }
      }
      ++n;
      if (e == end) break;
      p = e + 1;
    }
    if (n != cells_)
      throw InputError(at(""), std::to_string(cells_) + " values, as the header has",
                       std::to_string(n));
    if (segment_column_ && (!have_seg_ || x_[kSegment] != seg_value_)) {
      finish();
      cut_ = false;
    }
    if (have_seg_ && have_last_t_ && !(x_[kT] > last_t_))
      throw InputError(at("t_s"),
                       "time strictly increasing within a segment (previous t_s = " +
                           showNumber(last_t_) + " s)",
                       showNumber(x_[kT]));
    if (have_seg_ && seg_.t_s.size() >= o_.max_segment_rows) {  // a piece is full
      finish();
      log_.pieces += cut_ ? 1 : 2;
      if (!cut_) ++log_.segments_cut;
      cut_ = true;
      start();
    }
    if (!have_seg_) {
      start();
      have_last_t_ = false;
    }
    append();
    last_t_ = x_[kT];
    have_last_t_ = true;
  }

  void check(int c, double x) const {
    if (isWheelSpeed(c) && std::abs(x) > kMaxWheelSpeed_rad_s)
      throw InputError(at(kNames[c]),
                       "a wheel speed within ±" + showNumber(kMaxWheelSpeed_rad_s) +
                           " rad/s (a unit: --column-scale " + kNames[c] +
                           "=0.10471975512 converts rpm)",
                       showNumber(x));
    if (isCurrent(c) && o_.stall_current_A > 0 &&
        std::abs(x) > kMaxCurrentPerStall * o_.stall_current_A)
      throw InputError(at(kNames[c]),
                       "a current within " + showNumber(kMaxCurrentPerStall) +
                           "x the motor's stall current (" +
                           showNumber(kMaxCurrentPerStall * o_.stall_current_A) +
                           " A; mA: --column-scale " + kNames[c] + "=0.001)",
                       showNumber(x));
    if (c == kSegment && (x != std::floor(x) || std::abs(x) > kMaxSegment))
      throw InputError(at(kNames[c]), "a whole segment number within ±" + showNumber(kMaxSegment),
                       showNumber(x));
    if (std::abs(x) > kMaxMagnitude)
      throw InputError(at(kNames[c]), "a value within ±" + showNumber(kMaxMagnitude) + " (SI)",
                       showNumber(x));
  }

  void start() {
    have_seg_ = true;
    seg_value_ = x_[kSegment];
    seg_ = LogSegment{};
    seg_.id = segment_column_ ? static_cast<long>(seg_value_) : next_id_++;
    seg_.source = path_;
    seg_.first_line = line_;
  }

  void append() {
    for (int c = 0; c < kCols; ++c)
      if (has_[c])
        if (std::vector<double>* v = series(seg_, c)) v->push_back(x_[c]);
    if (has_[kWheelFL] && !has_[kWheelL]) {
      seg_.wheel_left_rad_s.push_back(0.5 * (x_[kWheelFL] + x_[kWheelRL]));
      seg_.wheel_right_rad_s.push_back(0.5 * (x_[kWheelFR] + x_[kWheelRR]));
    }
    if (has_[kCmdV]) {
      const SideSpeeds w = wheelSpeedsFor(x_[kCmdV], x_[kCmdW], o_.wheel_radius_m, o_.track_m);
      seg_.cmd_left_rad_s.push_back(w.left_rad_s);
      seg_.cmd_right_rad_s.push_back(w.right_rad_s);
    }
    if (has_[kCurFL] && !has_[kCurL]) {  // a side's motors' currents add
      seg_.current_left_A.push_back(x_[kCurFL] + x_[kCurRL]);
      seg_.current_right_A.push_back(x_[kCurFR] + x_[kCurRR]);
    }
    if (has_[kVoltFL] && !has_[kVoltL]) {
      seg_.voltage_left_V.push_back(0.5 * (x_[kVoltFL] + x_[kVoltRL]));
      seg_.voltage_right_V.push_back(0.5 * (x_[kVoltFR] + x_[kVoltRR]));
    }
  }

  // Hands over the segment under way, split at gaps in t_s, its yaw unwrapped.
  void finish() {
    if (!have_seg_) return;
    have_seg_ = false;
    LogSegment s = std::move(seg_);
    seg_ = LogSegment{};
    if (s.t_s.empty()) return;
    unwrap(s.yaw_rad);
    // The gaps at the log's own times: dropping repeated rows changes the median step.
    std::vector<size_t> cuts = gaps(s.t_s);
    std::vector<bool> starts(s.size(), false);
    for (size_t c : cuts) starts[c] = true;
    sensorRate(s, starts);
    motorRange(s);
    cuts.clear();
    for (size_t i = 0; i < starts.size(); ++i)
      if (starts[i]) cuts.push_back(i);
    if (cuts.empty()) {
      take_(std::move(s));
      return;
    }
    size_t from = 0;
    for (size_t k = 0; k <= cuts.size(); ++k) {
      const size_t to = k < cuts.size() ? cuts[k] : s.t_s.size();
      LogSegment piece;
      piece.id = k == 0 || segment_column_ ? s.id : next_id_++;
      piece.source = s.source;
      piece.first_line = s.first_line + static_cast<long>(from);  // blank lines aside
      const std::vector<std::vector<double>*> src = allSeries(s), dst = allSeries(piece);
      for (size_t i = 0; i < src.size(); ++i)
        if (!src[i]->empty()) dst[i]->assign(src[i]->begin() + from, src[i]->begin() + to);
      take_(std::move(piece));
      from = to;
    }
  }

  // Counts each sensor's repeated rows (DriveLog::repeats); unless they are to be kept, with a
  // slower sensor among them: drops the rows where no compared sensor has a new value (a twin
  // compared there would be compared with a copy, and the sample counted twice) and interpolates
  // the wheel speeds (the replay's input) of the rows kept that only repeat them.
  // `starts` marks the rows that start a piece (a gap before them): never dropped, and returned
  // at the rows' new places.
  void sensorRate(LogSegment& s, std::vector<bool>& starts) {
    const size_t n = s.size();
    std::vector<std::vector<bool>> rep;
    bool slow = false, slow_compared = false, any_compared = false;
    for (const Sensor& k : kSensors) {
      rep.push_back(repeatedRows(s, k));
      if (!measures(s, k)) continue;
      auto f = std::find_if(log_.repeats.begin(), log_.repeats.end(),
                            [&](const SensorRepeats& r) { return r.sensor == k.name; });
      if (f == log_.repeats.end()) f = log_.repeats.insert(log_.repeats.end(), {k.name});
      const long repeated = std::count(rep.back().begin(), rep.back().end(), true);
      f->rows += long(n) - 1;
      f->repeated += repeated;
      const bool is_slow = slower(rep.back());
      ++f->segments;
      f->slow_segments += is_slow;
      slow = slow || is_slow;
      slow_compared = slow_compared || (is_slow && !k.input);
      any_compared = any_compared || !k.input;
    }
    if (o_.keep_repeated_rows || !slow) return;
    const Sensor& wheels = kSensors[0];
    const std::vector<bool>& wheel_rep = rep[0];
    if (measures(s, wheels) && slower(wheel_rep))
      for (auto m : wheels.series)
        if ((s.*m).size() == n) {
          const long k = interpolateRepeats(s.*m, s.t_s, wheel_rep);
          if (m == &LogSegment::wheel_left_rad_s) log_.wheel_samples_interpolated += k;
        }
    if (!slow_compared || !any_compared) return;
    std::vector<bool> keep(n, true);
    for (size_t i = 1; i < n; ++i) {
      bool fresh = false;
      for (size_t k = 0; k < kSensors.size(); ++k)
        fresh = fresh || (!kSensors[k].input && measures(s, kSensors[k]) && !rep[k][i]);
      keep[i] = fresh || starts[i] || (i + 1 < n && starts[i + 1]);
    }
    const long dropped = std::count(keep.begin(), keep.end(), false);
    if (dropped == 0) return;
    log_.rows_repeated_dropped += dropped;
    for (std::vector<double>* v : allSeries(s)) {
      if (v->size() != n) continue;
      size_t w = 0;
      for (size_t i = 0; i < n; ++i)
        if (keep[i]) (*v)[w++] = (*v)[i];
      v->resize(w);
    }
    size_t w = 0;
    for (size_t i = 0; i < n; ++i)
      if (keep[i]) starts[w++] = starts[i];
    starts.resize(w);
  }

  void motorRange(const LogSegment& s) {
    for (const std::vector<double>* v : {&s.wheel_left_rad_s, &s.wheel_right_rad_s})
      for (double w : *v) {
        ++log_.wheel_samples;
        log_.max_wheel_speed_rad_s = std::max(log_.max_wheel_speed_rad_s, std::abs(w));
        if (o_.no_load_wheel_speed_rad_s > 0 && std::abs(w) > o_.no_load_wheel_speed_rad_s)
          ++log_.wheel_samples_beyond_motor;
      }
  }

  static void unwrap(std::vector<double>& yaw) {
    for (size_t i = 1; i < yaw.size(); ++i)
      yaw[i] = yaw[i - 1] + std::remainder(yaw[i] - yaw[i - 1], 2 * kPi);
  }

  // The samples after which a step exceeds kGapPerMedianStep median steps.
  static std::vector<size_t> gaps(const std::vector<double>& t) {
    std::vector<size_t> cuts;
    if (t.size() < 3) return cuts;
    std::vector<double> d(t.size() - 1);
    for (size_t i = 1; i < t.size(); ++i) d[i - 1] = t[i] - t[i - 1];
    std::vector<double> sorted = d;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double limit = kGapPerMedianStep * sorted[sorted.size() / 2];
    for (size_t i = 0; i < d.size(); ++i)
      if (d[i] > limit) cuts.push_back(i + 1);
    return cuts;
  }
};

}  // namespace

const std::vector<std::string>& driveLogColumns() {
  static const std::vector<std::string> names(kNames.begin(), kNames.end());
  return names;
}

void streamDriveLog(const std::vector<std::string>& paths, const LogReadOptions& options,
                    DriveLog& log, const std::function<void(LogSegment&&)>& take) {
  Reader r(options, log, take);
  for (const std::string& p : paths) r.file(p);
  std::sort(log.columns_used.begin(), log.columns_used.end());
  log.columns_used.erase(std::unique(log.columns_used.begin(), log.columns_used.end()),
                         log.columns_used.end());
  std::sort(log.columns_ignored.begin(), log.columns_ignored.end());
  log.columns_ignored.erase(std::unique(log.columns_ignored.begin(), log.columns_ignored.end()),
                            log.columns_ignored.end());
}

DriveLog readDriveLog(const std::vector<std::string>& paths, const LogReadOptions& options) {
  DriveLog log;
  streamDriveLog(paths, options, log,
                 [&](LogSegment&& s) { log.segments.push_back(std::move(s)); });
  return log;
}

}  // namespace amr
