<?xml version="1.0"?>
<!-- passid's TALOS model: free-floating base (root base_link), 32 revolute joints.
     Masses, inertial frames, inertias, joint frames, axes and limits are copied verbatim
     from talos-data's talos_reduced.urdf (stack-of-tasks/talos-data dc636c94); collision
     geometry (primitives only) and the left tool are passid's own. No visuals, no meshes.
     See README.md beside this file. -->
<robot name="talos">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.08222 0.00838 -0.07261" rpy="0.00000 0.00000 0.00000"/>
      <mass value="13.53810"/>
      <inertia ixx="0.06989000000" ixy="-0.00011700000" ixz="0.00023000000" iyy="0.03998200000" iyz="-0.00132500000" izz="0.08234500000"/>
    </inertial>
    <collision>
      <origin xyz="-0.07 0 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.26 0.26 0.22"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_1_joint" type="revolute">
    <parent link="base_link"/>
    <child link="leg_left_1_link"/>
    <origin xyz="-0.02 0.085 -0.27105" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.349065850399" upper="1.57079632679" velocity="3.87" effort="100"/>
  </joint>
  <link name="leg_left_1_link">
    <inertial>
      <origin xyz="0.02320 -0.00009 0.04949" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.88569"/>
      <inertia ixx="0.00384800000" ixy="0.00003200000" ixz="-0.00082600000" iyy="0.00599400000" iyz="0.00007800000" izz="0.00322200000"/>
    </inertial>
    <collision>
      <origin xyz="0.02 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_2_joint" type="revolute">
    <parent link="leg_left_1_link"/>
    <child link="leg_left_2_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5236" upper="0.5236" velocity="5.8" effort="160"/>
  </joint>
  <link name="leg_left_2_link">
    <inertial>
      <origin xyz="0.01583 -0.00021 0.00619" rpy="0.00000 0.00000 0.00000"/>
      <mass value="2.37607"/>
      <inertia ixx="0.00342100000" ixy="-0.00011300000" ixz="-0.00022500000" iyy="0.00402400000" iyz="-0.00003100000" izz="0.00416400000"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_3_joint" type="revolute">
    <parent link="leg_left_2_link"/>
    <child link="leg_left_3_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.095" upper="0.7" velocity="5.8" effort="160"/>
  </joint>
  <link name="leg_left_3_link">
    <inertial>
      <origin xyz="0.00658 0.06563 -0.17278" rpy="0.00000 0.00000 0.00000"/>
      <mass value="6.82734"/>
      <inertia ixx="0.12390600000" ixy="-0.000412" ixz="-0.00205900000" iyy="0.10844700000" iyz="0.016725" izz="0.02781200000"/>
    </inertial>
    <collision>
      <origin xyz="0.005 0.02 -0.19" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_4_joint" type="revolute">
    <parent link="leg_left_3_link"/>
    <child link="leg_left_4_link"/>
    <origin xyz="0.00000 0.00000 -0.38000" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.618" velocity="7" effort="300"/>
  </joint>
  <link name="leg_left_4_link">
    <inertial>
      <origin xyz="0.01520 0.02331 -0.12063" rpy="0.00000 0.00000 0.00000"/>
      <mass value="3.63668"/>
      <inertia ixx="0.03531500000" ixy="2.9e-05" ixz="-0.00016600000" iyy="0.02933600000" iyz="-0.001305" izz="0.01174000000"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0.01 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.24"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_5_joint" type="revolute">
    <parent link="leg_left_4_link"/>
    <child link="leg_left_5_link"/>
    <origin xyz="0.00000 0.00000 -0.32500" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.309" upper="0.768" velocity="5.8" effort="160"/>
  </joint>
  <link name="leg_left_5_link">
    <inertial>
      <origin xyz="-0.01106 0.04708 0.05271" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.24433"/>
      <inertia ixx="0.01148700000" ixy="-0.000686" ixz="-0.00052600000" iyy="0.00952600000" iyz="0.002633" izz="0.00390800000"/>
    </inertial>
    <collision>
      <origin xyz="0 0.01 0.03" rpy="0 0 0"/>
      <geometry><box size="0.09 0.09 0.06"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_6_joint" type="revolute">
    <parent link="leg_left_5_link"/>
    <child link="leg_left_6_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5236" upper="0.5236" velocity="4.8" effort="100"/>
  </joint>
  <link name="leg_left_6_link">
    <inertial>
      <origin xyz="-0.02087 -0.00019 -0.06059" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.59457"/>
      <inertia ixx="0.00383800000" ixy="0.00001600000" ixz="-0.00104100000" iyy="0.00657200000" iyz="-0.00001700000" izz="0.00504400000"/>
    </inertial>
    <collision>
      <origin xyz="-0.01 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.12 0.09 0.07"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_sole_fix_joint" type="fixed">
    <parent link="leg_left_6_link"/>
    <child link="left_sole_link"/>
    <origin xyz="0.00 0.00 -0.107" rpy="0 0 0"/>
  </joint>
  <link name="left_sole_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0001"/>
    </inertial>
    <collision name="left_sole">
      <origin xyz="-0.005 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.21 0.138 0.02"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_1_joint" type="revolute">
    <parent link="base_link"/>
    <child link="leg_right_1_link"/>
    <origin xyz="-0.02 -0.085 -0.27105" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="0.349065850399" velocity="3.87" effort="100"/>
  </joint>
  <link name="leg_right_1_link">
    <inertial>
      <origin xyz="0.02320 -0.00009 0.04949" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.88569"/>
      <inertia ixx="0.00384800000" ixy="0.00003200000" ixz="-0.00082600000" iyy="0.00599400000" iyz="0.00007800000" izz="0.00322200000"/>
    </inertial>
    <collision>
      <origin xyz="0.02 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_2_joint" type="revolute">
    <parent link="leg_right_1_link"/>
    <child link="leg_right_2_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5236" upper="0.5236" velocity="5.8" effort="160"/>
  </joint>
  <link name="leg_right_2_link">
    <inertial>
      <origin xyz="0.01583 -0.00021 0.00619" rpy="0.00000 0.00000 0.00000"/>
      <mass value="2.37607"/>
      <inertia ixx="0.00342100000" ixy="-0.00011300000" ixz="-0.00022500000" iyy="0.00402400000" iyz="-0.00003100000" izz="0.00416400000"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_3_joint" type="revolute">
    <parent link="leg_right_2_link"/>
    <child link="leg_right_3_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.095" upper="0.7" velocity="5.8" effort="160"/>
  </joint>
  <link name="leg_right_3_link">
    <inertial>
      <origin xyz="0.00658 -0.06563 -0.17278" rpy="0.00000 0.00000 0.00000"/>
      <mass value="6.82734"/>
      <inertia ixx="0.12390600000" ixy="0.000412" ixz="-0.00205900000" iyy="0.10844700000" iyz="-0.016725" izz="0.02781200000"/>
    </inertial>
    <collision>
      <origin xyz="0.005 -0.02 -0.19" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_4_joint" type="revolute">
    <parent link="leg_right_3_link"/>
    <child link="leg_right_4_link"/>
    <origin xyz="0.00000 0.00000 -0.38000" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.618" velocity="7" effort="300"/>
  </joint>
  <link name="leg_right_4_link">
    <inertial>
      <origin xyz="0.01520 -0.02331 -0.12063" rpy="0.00000 0.00000 0.00000"/>
      <mass value="3.63668"/>
      <inertia ixx="0.03531500000" ixy="-2.9e-05" ixz="-0.00016600000" iyy="0.02933600000" iyz="0.001305" izz="0.01174000000"/>
    </inertial>
    <collision>
      <origin xyz="0.01 -0.01 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.24"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_5_joint" type="revolute">
    <parent link="leg_right_4_link"/>
    <child link="leg_right_5_link"/>
    <origin xyz="0.00000 0.00000 -0.32500" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.309" upper="0.768" velocity="5.8" effort="160"/>
  </joint>
  <link name="leg_right_5_link">
    <inertial>
      <origin xyz="-0.01106 -0.04708 0.05271" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.24433"/>
      <inertia ixx="0.01148700000" ixy="0.000686" ixz="-0.00052600000" iyy="0.00952600000" iyz="-0.002633" izz="0.00390800000"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.01 0.03" rpy="0 0 0"/>
      <geometry><box size="0.09 0.09 0.06"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_6_joint" type="revolute">
    <parent link="leg_right_5_link"/>
    <child link="leg_right_6_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5236" upper="0.5236" velocity="4.8" effort="100"/>
  </joint>
  <link name="leg_right_6_link">
    <inertial>
      <origin xyz="-0.02087 -0.00019 -0.06059" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.59457"/>
      <inertia ixx="0.00383800000" ixy="0.00001600000" ixz="-0.00104100000" iyy="0.00657200000" iyz="-0.00001700000" izz="0.00504400000"/>
    </inertial>
    <collision>
      <origin xyz="-0.01 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.12 0.09 0.07"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_sole_fix_joint" type="fixed">
    <parent link="leg_right_6_link"/>
    <child link="right_sole_link"/>
    <origin xyz="0.00 0.00 -0.107" rpy="0 0 0"/>
  </joint>
  <link name="right_sole_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0001"/>
    </inertial>
    <collision name="right_sole">
      <origin xyz="-0.005 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.21 0.138 0.02"/></geometry>
    </collision>
  </link>
  <joint name="torso_1_joint" type="revolute">
    <parent link="base_link"/>
    <child link="torso_1_link"/>
    <origin xyz="0.0 0.0 0.0722" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.308996939" upper="1.308996939" velocity="5.4" effort="78.0"/>
  </joint>
  <link name="torso_1_link">
    <inertial>
      <origin xyz="0.00013 -0.00001 -0.01306" rpy="0.00000 0.00000 0.00000"/>
      <mass value="3.02433"/>
      <inertia ixx="0.00759400000" ixy="0.00000100000" ixz="-0.00004800000" iyy="0.00429200000" iyz="-0.00000100000" izz="0.00749700000"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="torso_2_joint" type="revolute">
    <parent link="torso_1_link"/>
    <child link="torso_2_link"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.261799387799" upper="0.785398163397" velocity="5.4" effort="78.0"/>
  </joint>
  <link name="torso_2_link">
    <inertial>
      <origin xyz="-0.04551 -0.00053 0.16386" rpy="0.00000 0.00000 0.00000"/>
      <mass value="17.55011"/>
      <inertia ixx="0.37376900000" ixy="0.00063900000" ixz="0.01219600000" iyy="0.24790200000" iyz="0.00000700000" izz="0.28140400000"/>
    </inertial>
    <collision>
      <origin xyz="-0.05 0 0.14" rpy="0 0 0"/>
      <geometry><box size="0.28 0.30 0.32"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_1_joint" type="revolute">
    <parent link="torso_2_link"/>
    <child link="arm_left_1_link"/>
    <origin xyz="0.00000 0.1575 0.23200" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="0.523598775598" velocity="2.7" effort="44.64"/>
  </joint>
  <link name="arm_left_1_link">
    <inertial>
      <origin xyz="-0.01346 0.0913 0.04812" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.42896"/>
      <inertia ixx="0.00555100000" ixy="-0.00073100000" ixz="0.00000800000" iyy="0.00167300000" iyz="-0.00006000000" izz="0.00582200000"/>
    </inertial>
    <collision>
      <origin xyz="0 0.075 0.047" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_2_joint" type="revolute">
    <parent link="arm_left_1_link"/>
    <child link="arm_left_2_link"/>
    <origin xyz="0.00493 0.1365 0.04673" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="2.87979326579" velocity="3.66" effort="22.32"/>
  </joint>
  <link name="arm_left_2_link">
    <inertial>
      <origin xyz="0.02607 0.00049 -0.05209" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.67729"/>
      <inertia ixx="0.00708700000" ixy="-0.00001400000" ixz="0.00214200000" iyy="0.00793600000" iyz="0.00003000000" izz="0.00378800000"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_3_joint" type="revolute">
    <parent link="arm_left_2_link"/>
    <child link="arm_left_3_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.44346095279" upper="2.44346095279" velocity="4.58" effort="17.86"/>
  </joint>
  <link name="arm_left_3_link">
    <inertial>
      <origin xyz="0.00841 0.01428 -0.22291" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.47029"/>
      <inertia ixx="0.00433200000" ixy="0.00015300000" ixz="-0.00049600000" iyy="0.00434000000" iyz="-0.00060900000" izz="0.00254300000"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0 -0.18" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_4_joint" type="revolute">
    <parent link="arm_left_3_link"/>
    <child link="arm_left_4_link"/>
    <origin xyz="0.02000 0.00000 -0.27300" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.35619449019" upper="0.0" velocity="4.58" effort="17.86"/>
  </joint>
  <link name="arm_left_4_link">
    <inertial>
      <origin xyz="-0.00655 -0.02107 -0.02612" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.10216"/>
      <inertia ixx="0.00221700000" ixy="-0.00010100000" ixz="0.00028800000" iyy="0.00241800000" iyz="-0.00039300000" izz="0.00111500000"/>
    </inertial>
    <collision>
      <origin xyz="-0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_5_joint" type="revolute">
    <parent link="arm_left_4_link"/>
    <child link="arm_left_5_link"/>
    <origin xyz="-0.02000 0.00000 -0.26430" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.53072741539" upper="2.53072741539" velocity="1.95" effort="3"/>
  </joint>
  <link name="arm_left_5_link">
    <inertial>
      <origin xyz="-0.00006 0.00326 0.07963" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.77792"/>
      <inertia ixx="0.00349500000" ixy="-0.00001300000" ixz="-0.00001000000" iyy="0.00436800000" iyz="0.00009700000" izz="0.00228300000"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_6_joint" type="revolute">
    <parent link="arm_left_5_link"/>
    <child link="arm_left_6_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.3962634016" upper="1.3962634016" velocity="1.76" effort="6.6"/>
  </joint>
  <link name="arm_left_6_link">
    <inertial>
      <origin xyz="0.00002 -0.00197 -0.00059" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.30931"/>
      <inertia ixx="0.00010700000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00014100000" iyz="-0.00000000000" izz="0.00015400000"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_7_joint" type="revolute">
    <parent link="arm_left_6_link"/>
    <child link="arm_left_7_link"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.698131700798" upper="0.698131700798" velocity="1.76" effort="6.6"/>
  </joint>
  <link name="arm_left_7_link">
    <inertial>
      <origin xyz="0.007525 0.001378 -0.024630" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.308441"/>
      <inertia ixx="0.000309" ixy="0.000002" ixz="-0.000002" iyy="0.000219" iyz="0.000012" izz="0.000176"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="wrist_left_ft_joint" type="fixed">
    <parent link="arm_left_7_link"/>
    <child link="wrist_left_ft_link"/>
    <origin xyz="0 0 -0.051" rpy="0.0 0 -4.71238898038"/>
  </joint>
  <link name="wrist_left_ft_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0225" length="0.0157"/></geometry>
    </collision>
  </link>
  <joint name="wrist_left_tool_joint" type="fixed">
    <parent link="wrist_left_ft_link"/>
    <child link="wrist_left_ft_tool_link"/>
    <origin xyz="0 0 -0.012725" rpy="0 0 4.71238898038"/>
  </joint>
  <link name="wrist_left_ft_tool_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.00975"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_base_link_joint" type="fixed">
    <parent link="wrist_left_ft_tool_link"/>
    <child link="gripper_left_base_link"/>
    <origin xyz="0.00000 0.00000 -0.02875" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_left_base_link">
    <inertial>
      <origin xyz="-0.00534 0.00362 -0.02357" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.61585"/>
      <inertia ixx="0.00047200000" ixy="-0.00000800000" ixz="0.00003500000" iyy="0.00052100000" iyz="0.00000000000" izz="0.00069000000"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="0.09 0.08 0.05"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_inner_double_joint" type="fixed">
    <parent link="gripper_left_base_link"/>
    <child link="gripper_left_inner_double_link"/>
    <origin xyz="0.00000 0.00525 -0.05598" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_left_inner_double_link">
    <inertial>
      <origin xyz="-0.00056 0.03358 -0.01741" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.11922"/>
      <inertia ixx="0.00009100000" ixy="0.00000100000" ixz="-0.00000100000" iyy="0.00015600000" iyz="-0.00003200000" izz="0.00012600000"/>
    </inertial>
    <collision>
      <origin xyz="0 0.022945 -0.032765" rpy="-2.530672122728 0 0"/>
      <geometry><box size="0.08 0.02 0.08"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_fingertip_1_joint" type="fixed">
    <parent link="gripper_left_inner_double_link"/>
    <child link="gripper_left_fingertip_1_link"/>
    <origin xyz="0.03200 0.04589 -0.06553" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_left_fingertip_1_link">
    <inertial>
      <origin xyz="0.00000 0.00460 -0.00254" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.02630"/>
      <inertia ixx="0.00000800000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00000900000" iyz="0.00000100000" izz="0.00000200000"/>
    </inertial>
    <collision>
      <origin xyz="0 0.004 -0.012" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.03"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_fingertip_2_joint" type="fixed">
    <parent link="gripper_left_inner_double_link"/>
    <child link="gripper_left_fingertip_2_link"/>
    <origin xyz="-0.03200 0.04589 -0.06553" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_left_fingertip_2_link">
    <inertial>
      <origin xyz="0.00000 0.00460 -0.00254" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.02630"/>
      <inertia ixx="0.00000800000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00000900000" iyz="0.00000100000" izz="0.00000200000"/>
    </inertial>
    <collision>
      <origin xyz="0 0.004 -0.012" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.03"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_inner_single_joint" type="fixed">
    <parent link="gripper_left_base_link"/>
    <child link="gripper_left_inner_single_link"/>
    <origin xyz="0.00000 -0.00525 -0.05598" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_left_inner_single_link">
    <inertial>
      <origin xyz="0.00000 -0.03253 -0.01883" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.05356"/>
      <inertia ixx="0.00004700000" ixy="-0.00000000000" ixz="-0.00000000000" iyy="0.00003500000" iyz="0.00001700000" izz="0.00002400000"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.022945 -0.032765" rpy="2.530672122728 0 0"/>
      <geometry><box size="0.03 0.02 0.08"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_fingertip_3_joint" type="fixed">
    <parent link="gripper_left_inner_single_link"/>
    <child link="gripper_left_fingertip_3_link"/>
    <origin xyz="0.00000 -0.04589 -0.06553" rpy="0.0 0.0 3.14159265359"/>
  </joint>
  <link name="gripper_left_fingertip_3_link">
    <inertial>
      <origin xyz="0.00000 0.00460 -0.00254" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.02630"/>
      <inertia ixx="0.00000800000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00000900000" iyz="0.00000100000" izz="0.00000200000"/>
    </inertial>
    <collision>
      <origin xyz="0 0.004 -0.012" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.03"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_joint" type="revolute">
    <parent link="gripper_left_base_link"/>
    <child link="gripper_left_motor_double_link"/>
    <origin xyz="0.0 0.02025 -0.03" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0471975512" upper="0.0" velocity="1.0" effort="1.0"/>
  </joint>
  <link name="gripper_left_motor_double_link">
    <inertial>
      <origin xyz="0.02270 0.01781 -0.00977" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.16889"/>
      <inertia ixx="0.001159" ixy="-0.00007000000" ixz="0.00003800000" iyy="0.001221" iyz="-0.00005300000" izz="0.001268"/>
    </inertial>
    <collision>
      <origin xyz="0.0227 0.0178 -0.0098" rpy="0 0 0"/>
      <geometry><box size="0.05 0.015 0.04"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_motor_single_joint" type="fixed">
    <parent link="gripper_left_base_link"/>
    <child link="gripper_left_motor_single_link"/>
    <origin xyz="0.00000 -0.02025 -0.03000" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_left_motor_single_link">
    <inertial>
      <origin xyz="0.02589 -0.01284 -0.00640" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.14765"/>
      <inertia ixx="0.00011500000" ixy="0.00005200000" ixz="0.00002500000" iyy="0.00015300000" iyz="0.00003400000" izz="0.00019000000"/>
    </inertial>
    <collision>
      <origin xyz="0.0259 -0.0128 -0.0064" rpy="0 0 0"/>
      <geometry><box size="0.05 0.015 0.04"/></geometry>
    </collision>
  </link>
  <joint name="left_tool_joint" type="fixed">
    <parent link="gripper_left_base_link"/>
    <child link="left_tool_link"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
  </joint>
  <!-- The force-contact tool held in the left gripper: massless frame links (no inertial,
       so the total mass stays the reference's), a cylinder of radius 0.02 m and length
       0.2 m along -z of left_tool_link, and its tip frame left_tool_tip_link at the far end. -->
  <link name="left_tool_link">
    <collision name="left_tool">
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="left_tool_tip_joint" type="fixed">
    <parent link="left_tool_link"/>
    <child link="left_tool_tip_link"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="left_tool_tip_link"/>
  <joint name="arm_right_1_joint" type="revolute">
    <parent link="torso_2_link"/>
    <child link="arm_right_1_link"/>
    <origin xyz="0.00000 -0.1575 0.23200" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523598775598" upper="1.57079632679" velocity="2.7" effort="44.64"/>
  </joint>
  <link name="arm_right_1_link">
    <inertial>
      <origin xyz="-0.01346 -0.0913 0.04812" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.42896"/>
      <inertia ixx="0.00555100000" ixy="-0.00073100000" ixz="0.00000800000" iyy="0.00167300000" iyz="-0.00006000000" izz="0.00582200000"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.075 0.047" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_2_joint" type="revolute">
    <parent link="arm_right_1_link"/>
    <child link="arm_right_2_link"/>
    <origin xyz="0.00493 -0.1365 0.04673" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.87979326579" upper="0.0" velocity="3.66" effort="22.32"/>
  </joint>
  <link name="arm_right_2_link">
    <inertial>
      <origin xyz="0.02607 0.00049 -0.05209" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.67729"/>
      <inertia ixx="0.00708700000" ixy="-0.00001400000" ixz="0.00214200000" iyy="0.00793600000" iyz="0.00003000000" izz="0.00378800000"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_3_joint" type="revolute">
    <parent link="arm_right_2_link"/>
    <child link="arm_right_3_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.44346095279" upper="2.44346095279" velocity="4.58" effort="17.86"/>
  </joint>
  <link name="arm_right_3_link">
    <inertial>
      <origin xyz="0.00841 0.01428 -0.22291" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.47029"/>
      <inertia ixx="0.00433200000" ixy="0.00015300000" ixz="-0.00049600000" iyy="0.00434000000" iyz="-0.00060900000" izz="0.00254300000"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0 -0.18" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_4_joint" type="revolute">
    <parent link="arm_right_3_link"/>
    <child link="arm_right_4_link"/>
    <origin xyz="0.02000 0.00000 -0.27300" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.35619449019" upper="0.0" velocity="4.58" effort="17.86"/>
  </joint>
  <link name="arm_right_4_link">
    <inertial>
      <origin xyz="-0.00655 -0.02107 -0.02612" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.10216"/>
      <inertia ixx="0.00221700000" ixy="-0.00010100000" ixz="0.00028800000" iyy="0.00241800000" iyz="-0.00039300000" izz="0.00111500000"/>
    </inertial>
    <collision>
      <origin xyz="-0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_5_joint" type="revolute">
    <parent link="arm_right_4_link"/>
    <child link="arm_right_5_link"/>
    <origin xyz="-0.02000 0.00000 -0.26430" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.53072741539" upper="2.53072741539" velocity="1.95" effort="3"/>
  </joint>
  <link name="arm_right_5_link">
    <inertial>
      <origin xyz="-0.00006 0.00326 0.07963" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.77792"/>
      <inertia ixx="0.00349500000" ixy="-0.00001300000" ixz="-0.00001000000" iyy="0.00436800000" iyz="0.00009700000" izz="0.00228300000"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_6_joint" type="revolute">
    <parent link="arm_right_5_link"/>
    <child link="arm_right_6_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.3962634016" upper="1.3962634016" velocity="1.76" effort="6.6"/>
  </joint>
  <link name="arm_right_6_link">
    <inertial>
      <origin xyz="0.00002 -0.00197 -0.00059" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.30931"/>
      <inertia ixx="0.00010700000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00014100000" iyz="-0.00000000000" izz="0.00015400000"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_7_joint" type="revolute">
    <parent link="arm_right_6_link"/>
    <child link="arm_right_7_link"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.698131700798" upper="0.698131700798" velocity="1.76" effort="6.6"/>
  </joint>
  <link name="arm_right_7_link">
    <inertial>
      <origin xyz="0.007525 0.001378 -0.024630" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.308441"/>
      <inertia ixx="0.000309" ixy="0.000002" ixz="-0.000002" iyy="0.000219" iyz="0.000012" izz="0.000176"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="wrist_right_ft_joint" type="fixed">
    <parent link="arm_right_7_link"/>
    <child link="wrist_right_ft_link"/>
    <origin xyz="0 0 -0.051" rpy="0.0 0 -1.57079632679"/>
  </joint>
  <link name="wrist_right_ft_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0225" length="0.0157"/></geometry>
    </collision>
  </link>
  <joint name="wrist_right_tool_joint" type="fixed">
    <parent link="wrist_right_ft_link"/>
    <child link="wrist_right_ft_tool_link"/>
    <origin xyz="0 0 -0.012725" rpy="0 0 -1.57079632679"/>
  </joint>
  <link name="wrist_right_ft_tool_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.00975"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_base_link_joint" type="fixed">
    <parent link="wrist_right_ft_tool_link"/>
    <child link="gripper_right_base_link"/>
    <origin xyz="0.00000 0.00000 -0.02875" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_right_base_link">
    <inertial>
      <origin xyz="-0.00534 0.00362 -0.02357" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.61585"/>
      <inertia ixx="0.00047200000" ixy="-0.00000800000" ixz="0.00003500000" iyy="0.00052100000" iyz="0.00000000000" izz="0.00069000000"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="0.09 0.08 0.05"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_inner_double_joint" type="fixed">
    <parent link="gripper_right_base_link"/>
    <child link="gripper_right_inner_double_link"/>
    <origin xyz="0.00000 0.00525 -0.05598" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_right_inner_double_link">
    <inertial>
      <origin xyz="-0.00056 0.03358 -0.01741" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.11922"/>
      <inertia ixx="0.00009100000" ixy="0.00000100000" ixz="-0.00000100000" iyy="0.00015600000" iyz="-0.00003200000" izz="0.00012600000"/>
    </inertial>
    <collision>
      <origin xyz="0 0.022945 -0.032765" rpy="-2.530672122728 0 0"/>
      <geometry><box size="0.08 0.02 0.08"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_fingertip_1_joint" type="fixed">
    <parent link="gripper_right_inner_double_link"/>
    <child link="gripper_right_fingertip_1_link"/>
    <origin xyz="0.03200 0.04589 -0.06553" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_right_fingertip_1_link">
    <inertial>
      <origin xyz="0.00000 0.00460 -0.00254" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.02630"/>
      <inertia ixx="0.00000800000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00000900000" iyz="0.00000100000" izz="0.00000200000"/>
    </inertial>
    <collision>
      <origin xyz="0 0.004 -0.012" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.03"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_fingertip_2_joint" type="fixed">
    <parent link="gripper_right_inner_double_link"/>
    <child link="gripper_right_fingertip_2_link"/>
    <origin xyz="-0.03200 0.04589 -0.06553" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_right_fingertip_2_link">
    <inertial>
      <origin xyz="0.00000 0.00460 -0.00254" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.02630"/>
      <inertia ixx="0.00000800000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00000900000" iyz="0.00000100000" izz="0.00000200000"/>
    </inertial>
    <collision>
      <origin xyz="0 0.004 -0.012" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.03"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_inner_single_joint" type="fixed">
    <parent link="gripper_right_base_link"/>
    <child link="gripper_right_inner_single_link"/>
    <origin xyz="0.00000 -0.00525 -0.05598" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_right_inner_single_link">
    <inertial>
      <origin xyz="0.00000 -0.03253 -0.01883" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.05356"/>
      <inertia ixx="0.00004700000" ixy="-0.00000000000" ixz="-0.00000000000" iyy="0.00003500000" iyz="0.00001700000" izz="0.00002400000"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.022945 -0.032765" rpy="2.530672122728 0 0"/>
      <geometry><box size="0.03 0.02 0.08"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_fingertip_3_joint" type="fixed">
    <parent link="gripper_right_inner_single_link"/>
    <child link="gripper_right_fingertip_3_link"/>
    <origin xyz="0.00000 -0.04589 -0.06553" rpy="0.0 0.0 3.14159265359"/>
  </joint>
  <link name="gripper_right_fingertip_3_link">
    <inertial>
      <origin xyz="0.00000 0.00460 -0.00254" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.02630"/>
      <inertia ixx="0.00000800000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00000900000" iyz="0.00000100000" izz="0.00000200000"/>
    </inertial>
    <collision>
      <origin xyz="0 0.004 -0.012" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.03"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_joint" type="revolute">
    <parent link="gripper_right_base_link"/>
    <child link="gripper_right_motor_double_link"/>
    <origin xyz="0.0 0.02025 -0.03" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0471975512" upper="0.0" velocity="1.0" effort="1.0"/>
  </joint>
  <link name="gripper_right_motor_double_link">
    <inertial>
      <origin xyz="0.02270 0.01781 -0.00977" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.16889"/>
      <inertia ixx="0.001159" ixy="-0.00007000000" ixz="0.00003800000" iyy="0.001221" iyz="-0.00005300000" izz="0.001268"/>
    </inertial>
    <collision>
      <origin xyz="0.0227 0.0178 -0.0098" rpy="0 0 0"/>
      <geometry><box size="0.05 0.015 0.04"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_motor_single_joint" type="fixed">
    <parent link="gripper_right_base_link"/>
    <child link="gripper_right_motor_single_link"/>
    <origin xyz="0.00000 -0.02025 -0.03000" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="gripper_right_motor_single_link">
    <inertial>
      <origin xyz="0.02589 -0.01284 -0.00640" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.14765"/>
      <inertia ixx="0.00011500000" ixy="0.00005200000" ixz="0.00002500000" iyy="0.00015300000" iyz="0.00003400000" izz="0.00019000000"/>
    </inertial>
    <collision>
      <origin xyz="0.0259 -0.0128 -0.0064" rpy="0 0 0"/>
      <geometry><box size="0.05 0.015 0.04"/></geometry>
    </collision>
  </link>
  <joint name="head_1_joint" type="revolute">
    <parent link="torso_2_link"/>
    <child link="head_1_link"/>
    <origin xyz="0.00000 0.00000 0.31600" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.261799387799" upper="0.785398163397" velocity="1.0" effort="8.0"/>
  </joint>
  <link name="head_1_link">
    <inertial>
      <origin xyz="0.00120 0.00145 0.02165" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.65988"/>
      <inertia ixx="0.00122100000" ixy="-0.00000400000" ixz="0.00007000000" iyy="0.00092400000" iyz="-0.00004100000" izz="0.00103300000"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link"/>
    <child link="head_2_link"/>
    <origin xyz="0.00000 0.00000 0.00000" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.308996939" upper="1.308996939" velocity="1.0" effort="4.0"/>
  </joint>
  <link name="head_2_link">
    <inertial>
      <origin xyz="-0.01036 -0.00037 0.13778" rpy="0.00000 0.00000 0.00000"/>
      <mass value="1.40353"/>
      <inertia ixx="0.00722500000" ixy="-0.00002500000" ixz="0.00032900000" iyy="0.00687300000" iyz="0.00004400000" izz="0.00437300000"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><sphere radius="0.11"/></geometry>
    </collision>
  </link>
  <joint name="rgbd_joint" type="fixed">
    <parent link="head_2_link"/>
    <child link="rgbd_link"/>
    <origin xyz="0.066 0.0 0.1982" rpy="0 0 0"/>
  </joint>
  <link name="rgbd_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.000030" ixy="0.0" ixz="0.0" iyy="0.000030" iyz="0.0" izz="0.000002"/>
    </inertial>
  </link>
  <joint name="rgbd_depth_joint" type="fixed">
    <parent link="rgbd_link"/>
    <child link="rgbd_depth_frame"/>
    <origin xyz="0.0 0.03751 0.0" rpy="0 0 0"/>
  </joint>
  <link name="rgbd_depth_frame"/>
  <joint name="rgbd_depth_optical_joint" type="fixed">
    <parent link="rgbd_depth_frame"/>
    <child link="rgbd_depth_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.57079632679 0.0 -1.57079632679"/>
  </joint>
  <link name="rgbd_depth_optical_frame"/>
  <joint name="rgbd_optical_joint" type="fixed">
    <parent link="rgbd_link"/>
    <child link="rgbd_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.57079632679 0 -1.57079632679"/>
  </joint>
  <link name="rgbd_optical_frame">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <joint name="rgbd_rgb_joint" type="fixed">
    <parent link="rgbd_link"/>
    <child link="rgbd_rgb_frame"/>
    <origin xyz="0.0 0.01251 0.0" rpy="0 0 0"/>
  </joint>
  <link name="rgbd_rgb_frame"/>
  <joint name="rgbd_rgb_optical_joint" type="fixed">
    <parent link="rgbd_rgb_frame"/>
    <child link="rgbd_rgb_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.57079632679 0.0 -1.57079632679"/>
  </joint>
  <link name="rgbd_rgb_optical_frame"/>
  <joint name="imu_joint" type="fixed">
    <parent link="torso_2_link"/>
    <child link="imu_link"/>
    <origin xyz="0.04925 0 0.078" rpy="3.14159265359 0 1.57079632679"/>
  </joint>
  <link name="imu_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.000001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.000001"/>
    </inertial>
  </link>
</robot>
