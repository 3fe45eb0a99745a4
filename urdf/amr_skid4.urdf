<?xml version="1.0"?>
<!-- amrtwin default robot: a small four-wheel skid-steer AMR (8.0 kg) with four Pololu 37D
     12 V 50:1 gearmotors, one per wheel.
     Base frame: +x forward, +y left, +z up; origin at axle height, centred between the wheels.
     Geometry: wheel radius R = 0.06 m; track L = 2b = 0.28 m; wheelbase 2a = 0.20 m.
     Masses: chassis 6.4 kg (frame, battery, electronics, the four 0.19 kg motors), wheels 0.4 kg.
     Friction, Bullet's <contact> convention, against a floor of friction 1 and rolling 0:
       lateral_friction 0.5  (polyurethane tread on sealed concrete, low-grip end)
       rolling_friction 0.0009 m = mu_r * R with mu_r = 0.015 (Bullet's rolling friction is a length)
     Wheel collision is a sphere of the wheel radius: Bullet's cylinder contacts migrate and jitter. -->
<robot name="amr_skid4">
  <material name="chassis_grey"><color rgba="0.55 0.6 0.68 1"/></material>
  <material name="tyre_black"><color rgba="0.12 0.12 0.12 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="6.4"/>
      <!-- solid box 0.36 x 0.20 x 0.10 m -->
      <inertia ixx="0.0266667" ixy="0" ixz="0" iyy="0.0744533" iyz="0" izz="0.0904533"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.36 0.20 0.10"/></geometry>
      <material name="chassis_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.36 0.20 0.10"/></geometry>
    </collision>
  </link>

  <link name="wheel_fl">
    <inertial>
      <mass value="0.4"/>
      <!-- solid disc r = 0.06 m, width 0.04 m; axle along y -->
      <inertia ixx="0.000413333" ixy="0" ixz="0" iyy="0.00072" iyz="0" izz="0.000413333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <collision><geometry><sphere radius="0.06"/></geometry></collision>
    <contact>
      <lateral_friction value="0.5"/>
      <rolling_friction value="0.0009"/>
      <spinning_friction value="0"/>
    </contact>
  </link>
  <link name="wheel_rl">
    <inertial>
      <mass value="0.4"/>
      <inertia ixx="0.000413333" ixy="0" ixz="0" iyy="0.00072" iyz="0" izz="0.000413333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <collision><geometry><sphere radius="0.06"/></geometry></collision>
    <contact>
      <lateral_friction value="0.5"/>
      <rolling_friction value="0.0009"/>
      <spinning_friction value="0"/>
    </contact>
  </link>
  <link name="wheel_fr">
    <inertial>
      <mass value="0.4"/>
      <inertia ixx="0.000413333" ixy="0" ixz="0" iyy="0.00072" iyz="0" izz="0.000413333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <collision><geometry><sphere radius="0.06"/></geometry></collision>
    <contact>
      <lateral_friction value="0.5"/>
      <rolling_friction value="0.0009"/>
      <spinning_friction value="0"/>
    </contact>
  </link>
  <link name="wheel_rr">
    <inertial>
      <mass value="0.4"/>
      <inertia ixx="0.000413333" ixy="0" ixz="0" iyy="0.00072" iyz="0" izz="0.000413333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <collision><geometry><sphere radius="0.06"/></geometry></collision>
    <contact>
      <lateral_friction value="0.5"/>
      <rolling_friction value="0.0009"/>
      <spinning_friction value="0"/>
    </contact>
  </link>

  <!-- Continuous wheel joints, axle +y: a positive joint speed rolls the robot forward. -->
  <joint name="wheel_fl_joint" type="continuous">
    <parent link="base_link"/><child link="wheel_fl"/>
    <origin xyz="0.10 0.14 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_rl_joint" type="continuous">
    <parent link="base_link"/><child link="wheel_rl"/>
    <origin xyz="-0.10 0.14 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_fr_joint" type="continuous">
    <parent link="base_link"/><child link="wheel_fr"/>
    <origin xyz="0.10 -0.14 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_rr_joint" type="continuous">
    <parent link="base_link"/><child link="wheel_rr"/>
    <origin xyz="-0.10 -0.14 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
</robot>
