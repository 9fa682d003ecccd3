<?xml version="1.0"?>
<!-- Hip3 lambda with the three pivot distances of ../arc-opt-wbc/models/rh5/hyrodyn/LLHip3.urdf
     (HyRoDyn's rrPr reads only these distances from its module URDF; that file's own crank axis
     (-1, 0, 0) is 15 deg off its cylinder axis, so it is not a planar lambda as written).
     A planar lambda mechanism (1-RRPR) written for spindle's tests: crank pivot O at the base
     origin, cylinder pivot B at (l1, 0, 0), crank point P (origin of the piston link at q = 0) at
     distance l2 from O and d from B, both revolute axes +z. Only the geometry matters (the
     spanning tree's own URDF carries the dynamics):
       l1 = |OB| = 0.11401760352682387 m, l2 = |OP| = 0.36496885747190355 m, d = |BP| = 0.29740000000000005 m,
     P on the negative side of OB (crank angle at q = 0: -0.8038188454997294 rad). -->
<robot name="LLHip3_module_distances">
  <link name="LLHip2_Link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="LLHip3_Link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="LLHip3_B11_Link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="LLHip3_Act1_Link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="LLHip3" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="LLHip2_Link"/>
    <child link="LLHip3_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="0" velocity="0"/>
  </joint>
  <joint name="LLHip3_B11" type="revolute">
    <origin xyz="0.11401760352682387 0 0" rpy="0 0 -1.0834893236969605"/>
    <parent link="LLHip2_Link"/>
    <child link="LLHip3_B11_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="0" velocity="0"/>
  </joint>
  <joint name="LLHip3_Act1" type="prismatic">
    <origin xyz="0.29740000000000005 0 0" rpy="0 0 0"/>
    <parent link="LLHip3_B11_Link"/>
    <child link="LLHip3_Act1_Link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="0" velocity="0"/>
  </joint>
</robot>
