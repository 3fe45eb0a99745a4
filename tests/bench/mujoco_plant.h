// The same robot in MuJoCo, behind amrtwin's Plant seam (loop/plant.h), for the benchmark against
// MuJoCo only (tests/bench/bench_mujoco.cpp; built with -DAMRTWIN_BENCH_MUJOCO=ON, never needed to
// build or test amrtwin). The closed loop, motors, controllers and accounting are amrtwin's own,
// so two runs differ by the engine alone.
#pragma once

#include <memory>
#include <string>

#include "config/run_config.h"
#include "loop/plant.h"

namespace amr {

// The robot of cfg as MJCF: the root link's mass, CoM and inertia as the URDF gives them, four
// wheel bodies on hinges about the base's y axis at the wheels' centres, each a sphere of the
// wheel radius (as amrtwin's Bullet world has them), the floor a plane; 1 kHz (cfg.dt_s), the
// elliptic friction cone (Coulomb's circle, as physics.contact_law: circle), the wheels' friction
// the pair's μ (MuJoCo takes the larger of two geoms', so the plane's is 0). Rolling resistance
// is a joint torque μr·N from the contact's normal force (condim 3 has no rolling friction).
std::string mujocoModelXml(const RunConfig& cfg);

// A plant on that model. Throws std::runtime_error when MuJoCo refuses the model.
std::unique_ptr<Plant> makeMujocoPlant(const RunConfig& cfg);

}  // namespace amr
