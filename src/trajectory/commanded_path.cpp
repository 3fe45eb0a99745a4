#include "trajectory/commanded_path.h"

#include <cmath>
#include <limits>

namespace amr {

std::vector<Pose2> commandedPath(const Profile& profile, const Pose2& start, double dt,
                                 long every) {
  ProfileCursor cursor(profile);
  PoseIntegrator p(start);
  std::vector<Pose2> out{start};
  const long n = std::lround(profile.duration() / dt);
  for (long s = 0; s < n; ++s) {
    const Command c = cursor.at((static_cast<double>(s) + 0.5) * dt);
    p.step(c.v_m_s, c.w_rad_s, dt, c.vy_m_s);
    if ((s + 1) % every == 0 || s + 1 == n) out.push_back(p.pose());
  }
  return out;
}

Pose2 integrateCommand(const Profile& profile, const Pose2& start, double dt) {
  return commandedPath(profile, start, dt, std::numeric_limits<long>::max()).back();
}

}  // namespace amr
