<?xml version="1.0"?>
<!-- A planar double parallelogram (spindle's own dimensions, see README.md): two four-bar loops in
     series, all axes along y, moving in the x-z plane. Each loop closes where two massless "tip"
     links coincide at q = 0 (the PARALLELOGRAMCHAIN convention of parallelogram_chain.hpp). -->
<robot name="double_parallelogram">
  <link name="base">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0095" iyz="0" izz="0.0095"/>
    </inertial>
  </link>
  <link name="rod">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="0.00225" iyz="0" izz="0.00225"/>
    </inertial>
  </link>
  <link name="rod_tip"/>
  <link name="elbow_plate">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="5e-05"/>
    </inertial>
  </link>
  <link name="plate_lower"/>
  <link name="forearm_bar">
    <inertial>
      <origin xyz="-0.075 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="0.00075" iyz="0" izz="0.00075"/>
    </inertial>
  </link>
  <link name="forearm_bar_tip"/>
  <link name="short_rod">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="5e-05" iyz="0" izz="1e-05"/>
    </inertial>
  </link>
  <link name="short_rod_tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="80" velocity="4"/>
  </joint>
  <joint name="shoulder_rod" type="revolute">
    <parent link="base"/>
    <child link="rod"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="80" velocity="4"/>
  </joint>
  <joint name="rod_tip_joint" type="fixed">
    <parent link="rod"/>
    <child link="rod_tip"/>
    <origin xyz="0.30 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="elbow_plate"/>
    <origin xyz="0.30 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="80" velocity="4"/>
  </joint>
  <joint name="plate_lower_joint" type="fixed">
    <parent link="elbow_plate"/>
    <child link="plate_lower"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
  </joint>
  <joint name="plate_pivot" type="revolute">
    <parent link="elbow_plate"/>
    <child link="forearm_bar"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="80" velocity="4"/>
  </joint>
  <joint name="forearm_bar_tip_joint" type="fixed">
    <parent link="forearm_bar"/>
    <child link="forearm_bar_tip"/>
    <origin xyz="-0.15 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="arm_pivot" type="revolute">
    <parent link="upper_arm"/>
    <child link="short_rod"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="80" velocity="4"/>
  </joint>
  <joint name="short_rod_tip_joint" type="fixed">
    <parent link="short_rod"/>
    <child link="short_rod_tip"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
</robot>
