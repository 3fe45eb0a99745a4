// URDF -> RobotDescription. The only file that includes urdfdom (and tinyxml, for line numbers).
#pragma once

#include <string>

#include "common/input_error.h"
#include "model/robot_description.h"

namespace amr {

// Parses `xml` (the text of a URDF); `source` names it in errors. Throws InputError with the line
// and field of malformed XML, non-numeric or non-finite values, negative mass or inertia, and
// what urdfdom rejects. Friction comes from Bullet's <contact> convention inside each <link>.
RobotDescription loadUrdf(const std::string& xml, const std::string& source);

// `e`, an error about the URDF `xml` that names a link or joint the way buildRobotModel does
// ("link 'name'.collision", "joint 'name'.axis"), with the line of that element (or of its child
// the field names) filled in; the <robot> line for whole-robot errors.
InputError withUrdfLine(const InputError& e, const std::string& xml);

}  // namespace amr
