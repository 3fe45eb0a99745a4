# The paper's first experiment, rounded variant (its Fig. 3): the same 1 m x 1 m square driven
# without stopping, each corner a tight curve turned at full speed. The paper gives no speeds for
# the square: amrtwin uses its smooth-turn figures, v = 0.3 m/s and w = 2.7 rad/s, for both variants.
name: square_rounded_corners
robot:
  urdf: ../urdf/amr_skid4.urdf
  motor: ../urdf/motors/pololu_37d_12v_50to1.yaml
  viscous_N_s_per_m: 0.2      # mu_v: bearing and drivetrain drag, small
floor:
  lateral_friction: 1.0       # multiplies the wheels' 0.5
  rolling_friction_m: 0.0
route:
  strategy: smooth
  corner_radius_m: 0.111    # = v/w = 0.3/2.7: the tightest corner at full speed
  waypoints_m: [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]
limits:
  v_max_m_s: 0.3
  a_max_m_s2: 0.5
  w_max_rad_s: 2.7
  alpha_max_rad_s2: 6.0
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
