// Parameters chosen so that eqs (16)-(21) can be worked out by hand in a test's comment.
#pragma once

#include "analytic/dynamics.h"

namespace amr::test {

inline AnalyticParams easy(Variant v) {
  AnalyticParams p;
  p.variant = v;
  p.m_kg = 10;
  p.Iz_kgm2 = 0.2;
  p.R_m = 0.1;
  p.L_m = 0.5;
  p.a_m = 0.2;
  p.mu_r = 0.01;
  p.mu_s = 0.1;
  p.mu_v = 0.5;
  p.g_m_s2 = 10;
  p.wheel_inertia_kgm2 = 0.001;
  return p;
}

}  // namespace amr::test
