// How the motors drive the four wheels: one motor per wheel, or one motor per side driving both of
// its wheels through a chain or belt (both wheels of a side then turn at one speed). The one place
// that says how many motors there are and which wheel's figures each motor is filed under; every
// run loop, the run's bookkeeping and the motor sizing read it from here.
#pragma once

#include "model/robot_model.h"

namespace amr {

enum class DriveTopology { PerWheel, PerSide };

inline const char* driveName(DriveTopology d) {
  return d == DriveTopology::PerSide ? "per_side" : "per_wheel";
}

// Motors on each side [-]: 2 (one a wheel) or 1 (one through the side's chain).
inline int motorsPerSide(DriveTopology d) { return d == DriveTopology::PerSide ? 1 : 2; }
inline int motorCount(DriveTopology d) { return 2 * motorsPerSide(d); }
inline int wheelsPerMotor(DriveTopology d) { return 2 / motorsPerSide(d); }

// The wheel whose WheelStep carries the motor that drives wheel k: k itself, or per side the side's
// front wheel (the rear wheel's WheelStep then repeats that motor's figures). Wheel order puts a
// side's front wheel before its rear one (model/robot_model.h).
inline int motorWheel(DriveTopology d, int k) {
  if (d == DriveTopology::PerWheel) return k;
  return isLeft(k) ? kFrontLeft : kFrontRight;
}
inline bool carriesMotor(DriveTopology d, int k) { return motorWheel(d, k) == k; }

}  // namespace amr
