# The paper's second experiment, sharp variant (its Fig. 5): a longer waypoint route, stopping at
# every waypoint to rotate in place, at the paper's v = 0.8 m/s and w = 5.6 rad/s.
# The paper does not give its route. amrtwin's is a factory-floor serpentine through four rack
# aisles of a 4.5 m x 4.8 m cell (20.1 m, 8 turns of 90 degrees), from a dock at (0, 0) to a
# pick station at (4.5, 4.8). Accelerations suit a loaded tote carrier: 0.3 m/s^2, 4 rad/s^2.
name: route_sharp_turns
robot:
  urdf: ../urdf/amr_skid4.urdf
  motor: ../urdf/motors/pololu_37d_12v_50to1.yaml
  viscous_N_s_per_m: 0.2
floor:
  lateral_friction: 1.0
  rolling_friction_m: 0.0
route:
  strategy: sharp
  waypoints_m: [[0, 0], [3.5, 0], [3.5, 1.2], [0.8, 1.2], [0.8, 2.4], [3.5, 2.4], [3.5, 3.6],
                [0.8, 3.6], [0.8, 4.8], [4.5, 4.8]]
limits:
  v_max_m_s: 0.8
  a_max_m_s2: 0.3
  w_max_rad_s: 5.6
  alpha_max_rad_s2: 4.0
driver:
  supply_V: 12
battery:
  accepts_regeneration: true
controller:
  Kp_V_per_rad_s: 2.0
  Ki_V_per_rad: 20.0
  feedforward: extended
sim:
  dt_s: 0.001
  log_interval_s: 0.01
