// The floor the robot drives on, in Bullet's contact convention (combined with the wheels').
#pragma once

namespace amr {

struct FloorParams {
  double lateral_friction = 1.0;    // [-] multiplies the wheels' (Bullet: μ = μ_wheel·μ_floor)
  double rolling_friction_m = 0.0;  // [m] rolling friction length (Bullet: rf_w·μ_f + rf_f·μ_w)
  double grade_rad = 0.0;           // slope angle θ of the floor plane (gravity stays vertical)
  double grade_heading_rad = 0.0;   // the uphill direction, about +z from +x
};

}  // namespace amr
