// A commanded motion profile v(t), ω(t): pieces of constant linear and angular acceleration, so
// the command and its derivatives are exact at any time (no finite differences in the inverse).
#pragma once

#include <string>
#include <vector>

namespace amr {

struct ProfilePiece {
  double t0_s = 0;  // start time
  double duration_s = 0;
  double v0_m_s = 0;        // v at t0
  double a_m_s2 = 0;        // dv/dt over the piece
  double w0_rad_s = 0;      // ω at t0
  double alpha_rad_s2 = 0;  // dω/dt over the piece
};

struct Command {
  double v_m_s = 0, w_rad_s = 0, dv_m_s2 = 0, dw_rad_s2 = 0;
  // The lateral velocity [m/s, +left] the plan expects of the base frame (Profile::lateral): not a
  // command (a skid-steer cannot drive sideways) but where the plan expects the robot to be.
  double vy_m_s = 0;
};

// An instant worth a picture or a report line: a corner begins, the route ends.
struct ProfileEvent {
  double t_s = 0;
  std::string label;
  int actions_at = -1;  // the waypoint whose robot-holding actions begin here (route.h), or -1
};

class Profile {
 public:
  void append(double duration_s, double v0, double a, double w0, double alpha);
  void addEvent(const std::string& label, int actions_at = -1);  // at the current end time
  double duration() const { return end_s_; }
  const std::vector<ProfilePiece>& pieces() const { return pieces_; }
  const std::vector<ProfileEvent>& events() const { return events_; }
  // The command at time t; before 0 and after the end the robot is commanded to rest.
  Command sample(double t) const;
  // The base frame's lateral velocity the plan expects (trajectory/route_plan.h: a pivot off the
  // base frame, the model's predicted slide), sampled every step_s [s] from t = 0 and linear
  // between samples; none (the unicycle (1)-(3)) until set.
  void setLateral(double step_s, std::vector<double> vy_m_s);
  double lateral(double t) const;  // [m/s]; 0 outside the samples

 private:
  std::vector<ProfilePiece> pieces_;
  std::vector<ProfileEvent> events_;
  double end_s_ = 0;
  double lateral_step_s_ = 0;
  std::vector<double> lateral_m_s_;
};

// [m] ∫|v| dt of the commanded profile, exact for its constant-acceleration pieces: the path
// length a run reports and a sweep's table shows.
double commandedDistance_m(const Profile& profile);

// Walks a profile forward in time in O(1) per call: for the simulation loop.
class ProfileCursor {
 public:
  explicit ProfileCursor(const Profile& p) : p_(&p) {}
  Command at(double t);

 private:
  const Profile* p_;
  size_t k_ = 0;
};

}  // namespace amr
