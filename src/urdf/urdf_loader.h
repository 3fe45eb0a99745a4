// URDF -> RobotDescription. The only file that includes urdfdom (and tinyxml, for line numbers).
#pragma once

#include <string>

#include "model/robot_description.h"

namespace amr {

// Parses `xml` (the text of a URDF); `source` names it in errors. Throws InputError with the line
// and field of malformed XML, non-numeric or non-finite values, negative mass or inertia, and
// what urdfdom rejects. Friction comes from Bullet's <contact> convention inside each <link>.
RobotDescription loadUrdf(const std::string& xml, const std::string& source);

}  // namespace amr
