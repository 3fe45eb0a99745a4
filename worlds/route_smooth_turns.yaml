# The paper's second experiment, smooth variant (its Fig. 6): the same waypoint route driven
# without stopping, each turn a tight curve, at the paper's v = 0.3 m/s and w = 2.7 rad/s.
# The paper does not give its route. amrtwin's is a factory-floor serpentine through four rack
# aisles of a 4.5 m x 4.8 m cell (20.1 m, 8 turns of 90 degrees), from a dock at (0, 0) to a
# pick station at (4.5, 4.8). Accelerations suit a loaded tote carrier: 0.3 m/s^2, 4 rad/s^2.
name: route_smooth_turns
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
  # The chassis slides ~80 mm out of each of these tight corners (0.8 m/s^2 sideways): the plan
  # moves the waypoints inward by the slide the model predicts, so that the open-loop robot ends
  # on the goal (docs/routes.md).
  allow_for_slide: true
  waypoints_m: [[0, 0], [3.5, 0], [3.5, 1.2], [0.8, 1.2], [0.8, 2.4], [3.5, 2.4], [3.5, 3.6],
                [0.8, 3.6], [0.8, 4.8], [4.5, 4.8]]
limits:
  v_max_m_s: 0.3
  a_max_m_s2: 0.3
  w_max_rad_s: 2.7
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
