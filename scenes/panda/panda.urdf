<?xml version="1.0"?>
<!--
  Franka Emika Panda with the Franka Hand, written from Franka's published kinematics
  (franka_description joint origins, Craig DH a/d/alpha), joint limits and datasheet figures.

  Units SI, angles in radians. All joint axes are local z, except the fingers (local +/-y).
  Masses and inertias approximate Franka's published dynamic parameters (rounded, diagonal).

  Conventions used by this project's code:
  - <motion_limits acceleration jerk/> inside a joint carries the acceleration and jerk limits that URDF
    has no field for (read by controller/kinematics/urdf_chain.cc; ignored by other URDF parsers).
  - Collision <cylinder>s become MuJoCo capsules of the same radius and length (sim/urdf_to_mjcf.cc): the
    hemispherical caps make each collision volume a little larger than the cylinder, never smaller.
  - panda_hand_tcp is the tool centre point between the finger pads, 0.1034 m along the hand's z axis.
-->
<robot name="panda">
  <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="dark"><color rgba="0.25 0.25 0.27 1"/></material>

  <link name="panda_link0">
    <inertial><origin xyz="-0.041 0 0.05"/><mass value="0.63"/>
      <inertia ixx="0.0032" iyy="0.0044" izz="0.0049" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.07"/><geometry><cylinder radius="0.065" length="0.14"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.07"/><geometry><cylinder radius="0.065" length="0.14"/></geometry></collision>
    <visual><origin xyz="-0.07 0 0.04"/><geometry><box size="0.12 0.16 0.08"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="-0.07 0 0.04"/><geometry><box size="0.12 0.16 0.08"/></geometry></collision>
  </link>

  <joint name="panda_joint1" type="revolute">
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <parent link="panda_link0"/><child link="panda_link1"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.1750" effort="87"/>
    <motion_limits acceleration="15" jerk="7500"/>
  </joint>
  <link name="panda_link1">
    <inertial><origin xyz="0.0039 0.0021 -0.0475"/><mass value="4.970"/>
      <inertia ixx="0.7034" iyy="0.7066" izz="0.0091" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.125"/><geometry><cylinder radius="0.06" length="0.13"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.125"/><geometry><cylinder radius="0.06" length="0.13"/></geometry></collision>
    <visual><origin xyz="0 -0.04 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.08"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 -0.04 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.08"/></geometry></collision>
  </link>

  <joint name="panda_joint2" type="revolute">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="panda_link1"/><child link="panda_link2"/><axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.1750" effort="87"/>
    <motion_limits acceleration="7.5" jerk="3750"/>
  </joint>
  <link name="panda_link2">
    <inertial><origin xyz="-0.0031 -0.0287 0.0035"/><mass value="0.646"/>
      <inertia ixx="0.0080" iyy="0.0281" izz="0.0260" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.06" length="0.08"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.06" length="0.08"/></geometry></collision>
    <visual><origin xyz="0 -0.12 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.10"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 -0.12 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.10"/></geometry></collision>
  </link>

  <joint name="panda_joint3" type="revolute">
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link2"/><child link="panda_link3"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.1750" effort="87"/>
    <motion_limits acceleration="10" jerk="5000"/>
  </joint>
  <link name="panda_link3">
    <inertial><origin xyz="0.0274 0.0392 -0.0665"/><mass value="3.229"/>
      <inertia ixx="0.0372" iyy="0.0362" izz="0.0108" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.07"/><geometry><cylinder radius="0.06" length="0.06"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.07"/><geometry><cylinder radius="0.06" length="0.06"/></geometry></collision>
    <visual><origin xyz="0.08 0.04 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.055" length="0.04"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.08 0.04 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.055" length="0.04"/></geometry></collision>
  </link>

  <joint name="panda_joint4" type="revolute">
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link3"/><child link="panda_link4"/><axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.1750" effort="87"/>
    <motion_limits acceleration="12.5" jerk="6250"/>
  </joint>
  <link name="panda_link4">
    <inertial><origin xyz="-0.0530 0.1045 0.0274"/><mass value="3.588"/>
      <inertia ixx="0.0259" iyy="0.0196" izz="0.0283" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.055" length="0.04"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.055" length="0.04"/></geometry></collision>
    <visual><origin xyz="-0.08 0.0775 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.058" length="0.035"/></geometry><material name="white"/></visual>
    <collision><origin xyz="-0.08 0.0775 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.058" length="0.035"/></geometry></collision>
  </link>

  <joint name="panda_joint5" type="revolute">
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="panda_link4"/><child link="panda_link5"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.6100" effort="12"/>
    <motion_limits acceleration="15" jerk="7500"/>
  </joint>
  <link name="panda_link5">
    <inertial><origin xyz="-0.0120 0.0410 -0.0384"/><mass value="1.226"/>
      <inertia ixx="0.0356" iyy="0.0294" izz="0.0086" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0.065 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.02"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0.065 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.02"/></geometry></collision>
    <visual><origin xyz="0 0.02 -0.20"/><geometry><cylinder radius="0.06" length="0.04"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0.02 -0.20"/><geometry><cylinder radius="0.06" length="0.04"/></geometry></collision>
    <visual><origin xyz="0 0.085 -0.095"/><geometry><box size="0.045 0.04 0.12"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0.085 -0.095"/><geometry><box size="0.045 0.04 0.12"/></geometry></collision>
  </link>

  <joint name="panda_joint6" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link5"/><child link="panda_link6"/><axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.6100" effort="12"/>
    <motion_limits acceleration="20" jerk="10000"/>
  </joint>
  <link name="panda_link6">
    <inertial><origin xyz="0.0601 -0.0141 -0.0105"/><mass value="1.666"/>
      <inertia ixx="0.0020" iyy="0.0043" izz="0.0054" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.04 0.012 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.08"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.04 0.012 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.08"/></geometry></collision>
  </link>

  <joint name="panda_joint7" type="revolute">
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="panda_link6"/><child link="panda_link7"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.6100" effort="12"/>
    <motion_limits acceleration="20" jerk="10000"/>
  </joint>
  <link name="panda_link7">
    <inertial><origin xyz="0.0105 -0.0043 0.0617"/><mass value="0.735"/>
      <inertia ixx="0.0125" iyy="0.0101" izz="0.0048" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.065"/><geometry><cylinder radius="0.05" length="0.03"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.065"/><geometry><cylinder radius="0.05" length="0.03"/></geometry></collision>
  </link>

  <!-- Flange: 0.107 m along link7 z. -->
  <joint name="panda_joint8" type="fixed">
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
    <parent link="panda_link7"/><child link="panda_link8"/>
  </joint>
  <link name="panda_link8"/>

  <!-- Franka Hand: on the flange, rotated -45 degrees about z. -->
  <joint name="panda_hand_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
    <parent link="panda_link8"/><child link="panda_hand"/>
  </joint>
  <link name="panda_hand">
    <inertial><origin xyz="-0.01 0 0.03"/><mass value="0.73"/>
      <inertia ixx="0.0010" iyy="0.0025" izz="0.0017" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.03" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.03" length="0.15"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.03" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.03" length="0.15"/></geometry></collision>
  </link>

  <joint name="panda_hand_tcp_joint" type="fixed">
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
    <parent link="panda_hand"/><child link="panda_hand_tcp"/>
  </joint>
  <link name="panda_hand_tcp"/>

  <!-- Fingers: prismatic, 0 to 0.04 m each (gripper width 0 to 0.08 m); inner pad faces at +/- q. -->
  <joint name="panda_finger_joint1" type="prismatic">
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <parent link="panda_hand"/><child link="panda_leftfinger"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="100"/>
  </joint>
  <link name="panda_leftfinger">
    <inertial><origin xyz="0 0.007 0.027"/><mass value="0.015"/>
      <inertia ixx="2.4e-06" iyy="2.4e-06" izz="7.5e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0.007 0.027"/><geometry><box size="0.02 0.014 0.054"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0.007 0.027"/><geometry><box size="0.02 0.014 0.054"/></geometry></collision>
  </link>

  <joint name="panda_finger_joint2" type="prismatic">
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <parent link="panda_hand"/><child link="panda_rightfinger"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="100"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>
  <link name="panda_rightfinger">
    <inertial><origin xyz="0 -0.007 0.027"/><mass value="0.015"/>
      <inertia ixx="2.4e-06" iyy="2.4e-06" izz="7.5e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 -0.007 0.027"/><geometry><box size="0.02 0.014 0.054"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 -0.007 0.027"/><geometry><box size="0.02 0.014 0.054"/></geometry></collision>
  </link>
</robot>
