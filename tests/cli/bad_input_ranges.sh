#!/usr/bin/env bash
# Issue 9: values out of their physical range, misread input and unsafe names are refused at load
# time: exit 2, a message naming file:line:field (or the flag), before any work ("running ..." is
# never printed) and with no output file or folder.
set -u
amrtwin=$1 src=$2
source "$(dirname "$0")/refusal_lib.sh"

n=0
scenario() {  # sed expression -> a scenario file, run: expect_refusal name want
  n=$((n + 1))
  sed "$1" "$work/good.yaml" >"$work/s$n.yaml"
  expect_refusal "$2" "$(expand_lines "$work/s$n.yaml" "$3")" "$work/out$n" "$amrtwin" run "$work/s$n.yaml" --out "$work/out$n"
}

scenario 's/dt_s: 0.001/dt_s: 0.5/' dt-range "s1.yaml:{line:dt_s: 0.5}: 'sim.dt_s': expected a value in [1e-06, 0.1] s"
scenario 's/dt_s: 0.001/dt_s: 0.005/' dt-contact "s2.yaml:{line:dt_s: 0.005}: 'sim.dt_s': expected a time step <= 0.001256637061 s, set by the contact stiffness"
scenario 's/dt_s: 0.001/dt_s: 1e-9/' dt-tiny "s3.yaml:{line:dt_s: 1e-9}: 'sim.dt_s'"
scenario 's/^sim:/physics:\n  solver_iterations: 0.5\nsim:/' iterations-half "s4.yaml:{line:solver_iterations: 0.5}: 'physics.solver_iterations': expected an integer in [1, 1000]"
scenario 's/^sim:/physics:\n  solver_iterations: 1e10\nsim:/' iterations-huge "s5.yaml:{line:solver_iterations: 1e10}: 'physics.solver_iterations'"
scenario 's/^sim:/physics:\n  settle_s: 1e6\nsim:/' settle-huge "s6.yaml:{line:settle_s: 1e6}: 'physics.settle_s': expected a value in [0, 10] s"
scenario 's/w_max_rad_s: 2.7/w_max_rad_s: 1e6/' yaw-rate "s7.yaml:{line:w_max_rad_s: 1e6}: 'limits.w_max_rad_s'"
scenario 's/viscous_N_s_per_m: 0.2 /viscous_N_s_per_m: 1e6/' viscous "s8.yaml:{line:viscous_N_s_per_m: 1e6}: 'robot.viscous_N_s_per_m'"
scenario 's/^sim:/sim:\n  gravity_m_s2: 1e4/' gravity "s9.yaml:{line:gravity_m_s2: 1e4}: 'sim.gravity_m_s2'"
scenario 's/supply_V: 12/supply_V: 1e-300/' supply "s10.yaml:{line:supply_V: 1e-300}: 'driver.supply_V': expected a value in [1, 1000] V"
scenario 's/rolling_friction_m: 0.0/rolling_friction_m: 1/' rolling "s11.yaml:{line:rolling_friction_m: 1}: 'floor.rolling_friction_m'"
scenario 's/\[0, 1\], \[0, 0\]\]/[0, 1], [0, 1e6]]/' far-waypoint "s12.yaml:{line:[0, 1e6]]}: 'route.waypoints_m[4]'"
scenario 's/v_max_m_s: 0.3/v_max_m_s: 1e-6/' crawl "s13.yaml:{line:v_max_m_s: 1e-6}: 'limits.v_max_m_s'"
scenario 's/^sim:/pictures:\n  width_px: 1e10\nsim:/' width-huge "s14.yaml:{line:width_px: 1e10}: 'pictures.width_px'"
scenario 's/^sim:/pictures:\n  width_px: 0.5\nsim:/' width-half "s15.yaml:{line:width_px: 0.5}: 'pictures.width_px'"
scenario 's/^sim:/pictures:\n  fov_deg: 1e-300\nsim:/' fov-tiny "s16.yaml:{line:fov_deg: 1e-300}: 'pictures.fov_deg'"
scenario 's/  v_max_m_s: 0.3/  v_max_m_s: 0.3\n  v_max_m_s: 3/' duplicate-key "s17.yaml:{line:v_max_m_s: 3}: 'limits.v_max_m_s': expected each key once (first given on line {line:v_max_m_s: 0.3})"
scenario 's/^sim:/floor:\n  lateral_friction: 2\nsim:/' duplicate-section "s18.yaml:{last:floor:}: 'floor': expected each key once"
scenario 's/^name: .*/name: ..\/escaped/' name-escape "s19.yaml:{line:name: ../escaped}: 'name'"
scenario 's/^name: .*/name: \/tmp\/abs/' name-absolute "s20.yaml:{line:name: /tmp/abs}: 'name'"
scenario 's/^name: .*/name: ""/' name-empty "s21.yaml:{line:name: ""}: 'name'"
scenario 's#urdf: robot.urdf#urdf: /dev/zero#' urdf-device "s22.yaml:{line:urdf: /dev/zero}: 'robot.urdf': expected a regular file"
scenario 's/dt_s: 0.001/dt_s: 0\x000.1/' nul-byte "s23.yaml:{line:dt_s: 0}: expected text without NUL bytes"
scenario 's/rolling_friction_m: 0.0/rolling_friction_m: 0.0\n  grade_percent: 80/' grade "s24.yaml:{line:grade_percent: 80}: 'floor.grade_percent': expected a value in [0, 50] %"
scenario 's/^sim:/physics:\n  contact_stiffness_N_per_m: 100\nsim:/' soft-contact "'physics.contact_stiffness_N_per_m': expected a contact stiffness >= 6540 N/m"
scenario 's/^sim:/physics:\n  contact_damping_N_s_per_m: 1e6\nsim:/' overdamped-contact "'physics.contact_damping_N_s_per_m': expected a contact damping ratio"
scenario 's/^  dt_s: 0.001/  dt_s: ~/' null-value "'sim.dt_s': expected a value (leave the key out for its default), got nothing"
scenario 's/^  dt_s: 0.001/  dt_s: !custom 0.001/' yaml-tag "expected plain values without YAML tags, got '!custom'"
scenario '$a ---\nname: second' second-document "expected one YAML document"
scenario 's/viscous_N_s_per_m: 0.2 /viscous_N_s_per_m: 0.2\n  payload_kg: -1 /' payload "s30.yaml:{line:payload_kg: -1}: 'robot.payload_kg': expected a value in [0, 10000] kg"
scenario 's/^robot:/robot:\n  wheel_radius_scale: 3/' wheel-scale "'robot.wheel_radius_scale': expected a value in [0.5, 2]"
scenario 's/^robot:/robot:\n  com_offset_x_m: 2/' com-offset "'robot.com_offset_x_m': expected a value in [-1, 1] m"
scenario 's/^robot:/robot:\n  motor_params:\n    gear_efficiency: 0/' motor-efficiency "'robot.motor_params.gear_efficiency': expected a value in (0, 1]"
scenario 's/^robot:/robot:\n  motor_params:\n    winding_ohm: 1/' motor-key "'robot.motor_params.winding_ohm'"
scenario 's/^route:/route:\n  start_heading_deg: 400/' start-heading "'route.start_heading_deg': expected a value in [-360, 360] deg"
scenario 's/^route:/route:\n  action_durations_s: {pick: 1e5}/' action-duration "'route.action_durations_s.pick': expected a value in [0, 3600] s"
scenario 's/^sim:/pictures:\n  video_speed: 0\nsim:/' video-speed "'pictures.video_speed': expected a value in [0.01, 100]"
scenario 's/^sim:/pictures:\n  video: sometimes\nsim:/' video-flag "'pictures.video'"
{ for i in $(seq 1 9); do printf 'l%d: &a%d [' "$i" "$i"; for _ in $(seq 10); do printf '*a%d,' $((i - 1)); done; printf '0]\n'; done; } |
  sed 's/\*a0,/0,/g' >"$work/bomb-head.yaml"
cat "$work/bomb-head.yaml" "$work/good.yaml" >"$work/bomb.yaml"
expect_refusal alias-bomb "expected at most 100000 YAML nodes, an alias counted each time it is used" \
  "$work/out-bomb" timeout 20 "$amrtwin" run "$work/bomb.yaml" --out "$work/out-bomb"
printf '\xef\xbb\xbf' >"$work/bom.yaml"
cat "$work/good.yaml" >>"$work/bom.yaml"
expect_refusal bom "bom.yaml:1: expected text without a UTF-8 byte-order mark" "$work/out-bom" \
  "$amrtwin" run "$work/bom.yaml" --out "$work/out-bom"

urdf_case() {  # name, python edit of the URDF text s, expected message part
  python3 -c "import sys; s=open(sys.argv[1]).read(); $2; open(sys.argv[2],'w').write(s)" "$work/robot.urdf" "$work/$1.urdf"
  sed "s#robot.urdf#$1.urdf#" "$work/good.yaml" >"$work/$1.yaml"
  expect_refusal "$1" "$(expand_lines "$work/$1.urdf" "$3")" "$work/out-$1" "$amrtwin" run "$work/$1.yaml" --out "$work/out-$1"
}
urdf_case deep-urdf "s=s.replace('</robot>', '<a>'*50000 + '</a>'*50000 + '</robot>')" \
  "deep-urdf.urdf:{line:<a>}: '<a>': expected XML elements nested at most 32 deep"
urdf_case two-inertials "s=s.replace('<inertial>', '<inertial><mass value=\"1\"/></inertial><inertial>', 1)" \
  "two-inertials.urdf:{line:<inertial>}: '<inertial>': expected one <inertial> here"
urdf_case triangle "s=s.replace('izz=\"0.0904533\"', 'izz=\"0.2\"', 1)" "triangle.urdf:{line:izz=\"0.2\"}: '<inertia>'"
urdf_case passwd-mesh "s=s.replace('<sphere radius=\"0.06\"/>', '<mesh filename=\"../../../../etc/passwd\"/>', 1)" \
  "passwd-mesh.urdf:{line:etc/passwd}: '<mesh filename=...>': expected collision mesh files that exist"
urdf_case wheel-off-rectangle "s=s.replace('<origin xyz=\"0.10 0.14 0\"', '<origin xyz=\"0.10 0.30 0\"', 1)" \
  "'joint 'wheel_fl_joint'.origin': expected four wheels at the corners of a rectangle, within 0.001 m"
urdf_case com-outside "s=s.replace('<origin xyz=\"0 0 0.03\" rpy=\"0 0 0\"/>', '<origin xyz=\"0.5 0 0.03\" rpy=\"0 0 0\"/>', 1)" \
  "expected the centre of mass inside the wheel footprint (+-0.1, +-0.14 m about the wheel centres' midpoint): outside it the robot tips over"
urdf_case wheel-axis "s=s.replace('<axis xyz=\"0 1 0\"/>', '<axis xyz=\"1 0 0\"/>', 1)" "wheel-axis.urdf:{line:<axis xyz=\"1 0 0\"/>}: 'joint 'wheel_fl_joint'.axis'"
# Each side of a friction pair within range, their product (what the contact gets) beyond it.
python3 -c "import sys; s=open(sys.argv[1]).read().replace('<lateral_friction value=\"0.5\"/>', '<lateral_friction value=\"4\"/>'); open(sys.argv[2],'w').write(s)" "$work/robot.urdf" "$work/grippy.urdf"
sed -e "s#robot.urdf#grippy.urdf#" -e "s/^  lateral_friction: 1.0/  lateral_friction: 3/" "$work/good.yaml" >"$work/grippy.yaml"
expect_refusal friction-pair "grippy.yaml:$(line_of "$work/grippy.yaml" "lateral_friction: 3"): 'floor.lateral_friction': expected a friction pair's mu_link*mu_floor in [0, 10] (rubber on concrete is about 1), got link 'wheel_fl' with lateral_friction 4, rolling 0.0009 m on floor 3, rolling 0 m: 12" \
  "$work/out-grippy" "$amrtwin" run "$work/grippy.yaml" --out "$work/out-grippy"
sed -e "s#robot.urdf#grippy.urdf#" -e "s/^  rolling_friction_m: 0.0/  rolling_friction_m: 0.05/" "$work/good.yaml" >"$work/rolling-pair.yaml"
expect_refusal rolling-pair "rolling-pair.yaml:$(line_of "$work/rolling-pair.yaml" "  lateral_friction:"): 'floor.lateral_friction': expected a friction pair's rolling length rf_link*mu_floor + rf_floor*mu_link in [0, 0.05] m" \
  "$work/out-rolling-pair" "$amrtwin" run "$work/rolling-pair.yaml" --out "$work/out-rolling-pair"

motor_case() {  # name, sed expression on the datasheet, expected message part
  sed "$2" "$work/motor.yaml" >"$work/$1-motor.yaml"
  sed "s#motor.yaml#$1-motor.yaml#" "$work/good.yaml" >"$work/$1.yaml"
  expect_refusal "$1" "$(expand_lines "$work/$1-motor.yaml" "$3")" "$work/out-$1" "$amrtwin" run "$work/$1.yaml" --out "$work/out-$1"
}
motor_case efficiency 's/stall_torque_kgcm: 21 /stall_torque_kgcm: 70 /' "efficiency-motor.yaml: 'gearbox efficiency Kt/Ke"
motor_case slow-motor 's/no_load_speed_rpm: 200/no_load_speed_rpm: 1e-300/' "slow-motor-motor.yaml:{line:no_load_speed_rpm: 1e-300}: 'no_load_speed_rpm': expected a value in [1, 100000] rpm"
motor_case motor-duplicate 's/gear_ratio: 50/gear_ratio: 50\ngear_ratio: 30/' "motor-duplicate-motor.yaml:{last:gear_ratio:}: 'gear_ratio': expected each key once"

# Command-line values through the same checks.
flag_case() {  # name, expected message part, flags...
  local name=$1 want=$2
  shift 2
  expect_refusal "$name" "$want" "$work/out-$name" "$amrtwin" run "$work/good.yaml" --out "$work/out-$name" "$@"
}
flag_case azimuth-nan "'--camera-azimuth': expected a value in [-360, 360] deg" --camera-azimuth nan
flag_case fov-tiny-flag "'--fov': expected a value in [5, 160] deg" --fov 1e-300
flag_case distance-inf "'--camera-distance'" --camera-distance inf
flag_case snapshot-inf "'--snapshot-times'" --snapshot-times inf
flag_case width-flag "'--image-width'" --image-width 100000
flag_case width-half-flag "--image-width = 0.5" --image-width 0.5
expect_refusal values-empty-item "'1,,2': '' is not a finite number (an empty item)" "$work/out-sweep" \
  "$amrtwin" sweep "$work/good.yaml" --param payload --values 1,,2 --out "$work/out-sweep"

expect_refusal values-hex "'0x1' is not a finite number" "$work/out-sweep" \
  "$amrtwin" sweep "$work/good.yaml" --param cruise_speed --values 0.2,0x1 --out "$work/out-sweep"
expect_refusal same-param-twice "--param2 'cruise_speed': a parameter other than --param" "$work/out-sweep" \
  "$amrtwin" sweep "$work/good.yaml" --param cruise_speed --values 0.2 --param2 cruise_speed \
  --values2 0.3 --out "$work/out-sweep"

expect_refusal preset-unknown "sweep values 'lifepo4_4s2p_a123,lifepo4': 'lifepo4' is not a choice of battery.preset (agm_12v5ah_np, lifepo4_4s2p_a123, nmc_3s2p_samsung25r)" \
  "$work/out-sweep" "$amrtwin" sweep "$work/good.yaml" --param battery_preset \
  --values lifepo4_4s2p_a123,lifepo4 --out "$work/out-sweep"
expect_refusal preset-index "'0' is not a choice of battery.preset" "$work/out-sweep" \
  "$amrtwin" sweep "$work/good.yaml" --param battery_preset --values 0,1 --out "$work/out-sweep"

expect_refusal jobs-zero "--jobs: Value 0 not in range 1 to 1024" "$work/out-sweep" \
  "$amrtwin" sweep "$work/good.yaml" --param payload --values 1,2 --jobs 0 --out "$work/out-sweep"

printf 't,v,w\n0,0,0\n1,1e308,0\n' >"$work/huge.csv"
expect_refusal inverse-huge "huge.csv:3: 'v': expected a value in [-20, 20] m/s" "$work/inv1.csv" \
  "$amrtwin" inverse "$work/huge.csv" --out "$work/inv1.csv"
printf 't,v,w\n0,0,0\n1,0x1,0\n' >"$work/hex.csv"
expect_refusal inverse-hex "hex.csv:3: 'v': expected a number, got '0x1'" "$work/inv3.csv" \
  "$amrtwin" inverse "$work/hex.csv" --out "$work/inv3.csv"
printf 't,v,w\n0,0,0\n1e-300,0.1,0\n' >"$work/tiny.csv"
expect_refusal inverse-tiny-step "tiny.csv:3: 't'" "$work/inv2.csv" \
  "$amrtwin" inverse "$work/tiny.csv" --out "$work/inv2.csv"
exit $fail
