// The box drawn in place of a visual whose mesh file is missing (a warning, never an error): the
// bounding box of the link's collision geometry when it has one, else the solid box with the
// link's mass and principal moments of inertia.
#pragma once

#include <optional>
#include <string>

#include "model/robot_description.h"

namespace amr {

struct StandInBox {
  Shape box;         // a Box in the link frame
  std::string what;  // which box, with its size, for the warning
};

// None for a link with neither collision geometry nor a mass.
std::optional<StandInBox> standInBox(const LinkDesc& link);

}  // namespace amr
