<?xml version="1.0"?>
<!-- A continuous whlink name="finger_leftheel, a gripper finger that mimics a second finger, and a prismatic slider. -->
<robot name="continuous_mimic">
  <link name="base"/>
  <joint name="wheel" type="continuous">
    <parent link="base"/>
    <child link="wheel_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="5" velocity="20"/>
  </joint>
  <link name="wheel_link">
    <inertial>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" axz="0" iyy="0.01" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <joint name="finger_left" type="prismatic">
   ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ  <parent link="wheel_link"/>
    <child link="finger_right_link"/>
    <origin xyz="0 -0.05 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
    <mimic joint="finger_left" multiplier="-2" offset="0.01"/>
  </joint>
  <link name="finger_right_link">
    <inertial>
      <mass value="0,1"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/>
    </inertial>
  </link>
,/roboô>
