# A shift on one charge, the smooth way: the route of worlds/shift_route_sharp.yaml (the dock to
# the pick station and back, 30 s at the dock after each, the electronics drawing 5 W all the
# time) driven without stopping, each turn a tight curve, as worlds/route_smooth_turns.yaml does:
# at the paper's smooth figures, v = 0.3 m/s and w = 2.7 rad/s (corner radius v/w = 0.111 m).
# Not at the sharp twin's 0.8 m/s: motor sizing refuses that (`amrtwin run` before any work): in
# a corner at 0.8 m/s (w 2.5 rad/s) the outer wheels would turn at 22.2 rad/s (212 rpm), past
# the bundled motor's 200 rpm no-load speed at 12 V. So sharp against smooth here is also
# 0.8 m/s against 0.3 m/s, as in the paper's two route experiments.
# Battery: the 4S2P LiFePO4 pack of A123 26650 cells (urdf/batteries/lifepo4_4s2p_a123.yaml).
name: shift_route_smooth
robot:
  urdf: ../urdf/amr_skid4.urdf
  motor: ../urdf/motors/pololu_37d_12v_50to1.yaml
  viscous_N_s_per_m: 0.2
floor:
  lateral_friction: 1.0
  rolling_friction_m: 0.0
route:
  strategy: smooth
  corner_radius_m: 0.111    # = v/w = 0.3/2.7
  waypoints_m: [[0, 0], [3.5, 0], [3.5, 1.2], [0.8, 1.2], [0.8, 2.4], [3.5, 2.4], [3.5, 3.6],
                [0.8, 3.6], [0.8, 4.8], [4.5, 4.8]]
limits:
  v_max_m_s: 0.3
  a_max_m_s2: 0.3
  w_max_rad_s: 2.7
  alpha_max_rad_s2: 4.0
battery:
  preset: lifepo4_4s2p_a123
  initial_soc: 1.0
  accepts_regeneration: true
mission:
  repeat: until_empty
  dwell_s: 30
  standby_W: 5
  max_duration_s: 28800     # an 8 h shift
controller:
  Kp_V_per_rad_s: 2.0
  Ki_V_per_rad: 20.0
  feedforward: extended
pictures:
  times_s: [60]
sim:
  dt_s: 0.001
  log_interval_s: 0.1
