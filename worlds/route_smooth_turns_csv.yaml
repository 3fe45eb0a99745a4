# route_smooth_turns.yaml with its waypoints in a plain CSV (routes/route_serpentine.csv, header
# x,y). The commanded profile is the YAML route's, bit for bit (tests/trajectory/test_route_files.cpp).
name: route_smooth_turns_csv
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
  allow_for_slide: true     # as route_smooth_turns.yaml
  waypoints_csv: routes/route_serpentine.csv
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
