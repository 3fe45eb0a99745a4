# A heavy robot whose CoM sits behind its wheel centres, driven as `amrtwin init` drives bullet3's
# Husky (issue 31): urdf/husky_like.urdf (50 kg, R = 0.165 m, wheelbase 0.512 m, track 0.55 m)
# with its chassis CoM moved 0.066 m rearward (the Husky's 6.6 cm), one 48 V maxon a wheel, no
# gains given (derived, control/derived_gains.h), on the paper's 1 m square with turns in place
# at 2.7 rad/s and 6 rad/s². The speed-loop and saturation-verdict tests run it.
name: heavy_pivot_square
robot:
  urdf: ../../urdf/husky_like.urdf
  motor: ../../urdf/motors/maxon_re40_48v_gp52c_53to1.yaml
  drive: per_wheel
  com_offset_x_m: -0.066
  viscous_N_s_per_m: 2.0
floor:
  lateral_friction: 1.0
  rolling_friction_m: 0.0
route:
  strategy: sharp
  waypoints_m: [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]
limits:
  v_max_m_s: 0.3
  a_max_m_s2: 0.5
  w_max_rad_s: 2.7
  alpha_max_rad_s2: 6.0
battery:
  accepts_regeneration: true
controller:
  feedforward: extended
sim:
  dt_s: 0.001
  log_interval_s: 0.001
