// The floor the robot drives on; its friction pairs with each body's (model/floor_contact.h).
#pragma once

namespace amr {

struct FloorParams {
  double lateral_friction = 1.0;    // [-] Coulomb coefficient, a factor of each link's pair
  double rolling_friction_m = 0.0;  // [m] rolling friction length, scaled by the link's μ
  // [m/s] v_s: the friction grows with the slip speed over it and saturates at the Coulomb
  // bound (analytic/slip_law.h); 0: Coulomb's law.
  double slip_velocity_m_s = 0.0;
  double grade_rad = 0.0;          // slope angle θ of the floor plane (gravity stays vertical)
  double grade_heading_rad = 0.0;  // the uphill direction, about +z from +x
};

}  // namespace amr
