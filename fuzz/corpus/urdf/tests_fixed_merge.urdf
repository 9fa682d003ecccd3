<?xml version="1.0"?>
<!-- One revolute joint; fixed joints weld a pedestal to the root and a tool and a massless tip to
     the arm. Expected composite inertia of the arm body: see tests/io/test_urdf.cpp. -->
<robot name="fixed_merge">
  <link name="base"/>
  <joint name="base_to_pedestal" type="fixed">
    <parent link="base"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="pedestal"/>
    <child link="arm"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1.5" effort="10" velocity="2"/>
  </joint>
  <link name="arm">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="arm_to_tool" type="fixed">
    <parent link="arm"/>
    <child link="tool"/>
    <origin xyz="0.4 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0 0.05 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0.0002" ixz="0" iyy="0.002" iyz="0" izz="0.003"/>
    </inertial>
  </link>
  <joint name="tool_to_tip" type="fixed">
    <parent link="tool"/>
    <child link="tip"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
