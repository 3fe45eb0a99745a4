<?xml version="1.0"?>
<!-- Test robot for the contact-law tests: the default robot's wheels, motors and masses on a
     longer, narrower frame, so that a/b differs from the default's 0.10/0.14:
     half-wheelbase a = 0.15 m, half-track b = 0.12 m (effective track ratio (a^2+b^2)/b^2 = 2.5625
     under Coulomb friction, against 1.5102 for the default robot).
     Chassis: solid box 0.40 x 0.16 x 0.10 m, 6.4 kg. -->
<robot name="amr_skid4_long">
  <material name="chassis_grey"><color rgba="0.55 0.6 0.68 1"/></material>
  <material name="tyre_black"><color rgba="0.12 0.12 0.12 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="6.4"/>
      <!-- solid box 0.40 x 0.16 x 0.10 m -->
      <inertia ixx="0.0189867" ixy="0" ixz="0" iyy="0.0906667" iyz="0" izz="0.0989867"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.40 0.16 0.10"/></geometry>
      <material name="chassis_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.40 0.16 0.10"/></geometry>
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
    <origin xyz="0.15 0.12 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_rl_joint" type="continuous">
    <parent link="base_link"/><child link="wheel_rl"/>
    <origin xyz="-0.15 0.12 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_fr_joint" type="continuous">
    <parent link="base_link"/><child link="wheel_fr"/>
    <origin xyz="0.15 -0.12 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="wheel_rr_joint" type="continuous">
    <parent link="base_link"/><child link="wheel_rr"/>
    <origin xyz="-0.15 -0.12 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
</robot>
