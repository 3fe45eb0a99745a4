# The vehicle of `amrtwin vehicle` (VDA 5050 over MQTT, src/vehicle/): the robot of
# route_sharp_turns_vda5050.yaml on the 4S2P LiFePO4 pack (urdf/batteries/lifepo4_4s2p_a123.yaml),
# so that batteryState is the battery model's. It stands at the first node of the shipped order
# (orders/route_serpentine.json, its route here); a fleet manager sends that order, or others,
# over MQTT. `amrtwin run worlds/vehicle_serpentine.yaml --backend analytic` drives the same order
# offline: the vehicle's last batteryCharge equals its final SoC.
name: vehicle_serpentine
robot:
  urdf: ../urdf/amr_skid4.urdf
  motor: ../urdf/motors/pololu_37d_12v_50to1.yaml
  viscous_N_s_per_m: 0.2
floor:
  lateral_friction: 1.0
  rolling_friction_m: 0.0
route:
  strategy: sharp
  vda5050_order: orders/route_serpentine.json
limits:
  v_max_m_s: 0.8
  a_max_m_s2: 0.3
  w_max_rad_s: 5.6
  alpha_max_rad_s2: 4.0
battery:
  preset: lifepo4_4s2p_a123
  initial_soc: 0.9
  accepts_regeneration: true
controller:
  Kp_V_per_rad_s: 2.0
  Ki_V_per_rad: 20.0
  feedforward: extended
sim:
  dt_s: 0.001
  log_interval_s: 0.01
