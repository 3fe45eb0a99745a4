// The friction law at each wheel–floor contact: the physics backend applies it
// (src/physics/friction_law.h) and the extended analytic variant models it.
//  - Circle: Coulomb's law, the default. |F| <= μN, and a sliding wheel's force opposes its slip.
//  - Ellipse: a tyre that grips differently along (μ_long) and across (μ_lat) the wheel.
//  - Pyramid: the two directions clamped independently, |F_long|, |F_lat| <= μN. Not Coulomb's
//    law (a wheel transmits up to √2·μN); the first backend's law, kept to reproduce its figures.
#pragma once

namespace amr {

enum class ContactLaw { Circle, Ellipse, Pyramid };

inline const char* contactLawName(ContactLaw law) {
  return law == ContactLaw::Circle ? "circle" : law == ContactLaw::Ellipse ? "ellipse" : "pyramid";
}

}  // namespace amr
