#include "trajectory/profile.h"

#include <algorithm>
#include <cmath>

namespace amr {
namespace {
Command evaluate(const ProfilePiece& p, double t) {
  const double tau = t - p.t0_s;
  return {p.v0_m_s + p.a_m_s2 * tau, p.w0_rad_s + p.alpha_rad_s2 * tau, p.a_m_s2, p.alpha_rad_s2};
}
}  // namespace

void Profile::append(double duration, double v0, double a, double w0, double alpha) {
  if (duration <= 0) return;
  pieces_.push_back({end_s_, duration, v0, a, w0, alpha});
  end_s_ += duration;
}

void Profile::addEvent(const std::string& label, int actions_at) {
  events_.push_back({end_s_, label, actions_at});
}

Command Profile::sample(double t) const {
  if (pieces_.empty() || t < 0 || t >= end_s_) return {};
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double x, const ProfilePiece& p) { return x < p.t0_s; });
  Command c = evaluate(*(it - 1), t);
  c.vy_m_s = lateral(t);
  return c;
}

void Profile::setLateral(double step_s, std::vector<double> vy_m_s) {
  lateral_step_s_ = step_s;
  lateral_m_s_ = std::move(vy_m_s);
}

double Profile::lateral(double t) const {
  if (lateral_m_s_.empty() || t < 0) return 0.0;
  const double u = t / lateral_step_s_;
  const size_t k = static_cast<size_t>(u);
  if (k + 1 >= lateral_m_s_.size()) return k + 1 == lateral_m_s_.size() ? lateral_m_s_[k] : 0.0;
  const double f = u - static_cast<double>(k);
  return lateral_m_s_[k] + f * (lateral_m_s_[k + 1] - lateral_m_s_[k]);
}

Command ProfileCursor::at(double t) {
  const auto& ps = p_->pieces();
  if (ps.empty() || t < 0 || t >= p_->duration()) return {};
  while (k_ + 1 < ps.size() && t >= ps[k_ + 1].t0_s) ++k_;
  while (k_ > 0 && t < ps[k_].t0_s) --k_;
  Command c = evaluate(ps[k_], t);
  c.vy_m_s = p_->lateral(t);
  return c;
}

double commandedDistance_m(const Profile& profile) {
  double d = 0;
  for (const ProfilePiece& p : profile.pieces()) {
    const double v1 = p.v0_m_s + p.a_m_s2 * p.duration_s;
    if (p.v0_m_s * v1 >= 0)
      d += 0.5 * std::abs(p.v0_m_s + v1) * p.duration_s;
    else  // v changes sign inside the piece: two triangles
      d += 0.5 * (p.v0_m_s * p.v0_m_s + v1 * v1) / std::abs(p.a_m_s2);
  }
  return d;
}

}  // namespace amr
