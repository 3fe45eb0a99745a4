# Pololu 37D metal gearmotor, 12 V, 50:1 (the paper's Table 1). Figures at the output shaft,
# in the datasheet's own units; amrtwin converts them to SI once, when it reads this file.
name: Pololu 37D 12V 50:1
nominal_voltage_V: 12
no_load_speed_rpm: 200
no_load_current_A: 0.2
stall_torque_kgcm: 21          # 2.06 N·m
stall_current_A: 5.5
max_efficiency_speed_rpm: 180
max_efficiency_torque_Nm: 0.216
max_efficiency_current_A: 0.66
max_output_power_W: 10
quoted_torque_constant_Nm_per_A: 0.32   # the paper's estimate
gear_ratio: 50
# Not on the datasheet; stated assumptions:
assumed_inductance_mH: 1.0      # La/Ra = 0.46 ms: current settles within a 1 ms step
assumed_rotor_inertia_gcm2: 3.0 # at the motor shaft; x 50^2 = 7.5e-4 kg·m² at the wheel
