<?xml version="1.0"?>
<!-- Knee lambda with the RH5 design dimensions l1 = 340.82 mm, l2 = 85.00 mm, d = 273.41 mm (the
     values in the comments of HyRoDyn's src/RRPR.cpp). The published LLKnee.urdf and leg.urdf place
     the knee pivot 1.5 mm out of the lambda plane, which gives |OB| = 340.8238 mm, |OP| = 85.0179 mm.
     A planar lambda mechanism (1-RRPR) written for spindle's tests: crank pivot O at the base
     origin, cylinder pivot B at (l1, 0, 0), crank point P (origin of the piston link at q = 0) at
     distance l2 from O and d from B, both revolute axes +z. Only the geometry matters (the
     spanning tree's own URDF carries the dynamics):
       l1 = |OB| = 0.34082 m, l2 = |OP| = 0.085 m, d = |BP| = 0.27341 m,
     P on the positive side of OB (crank angle at q = 0: 0.5747477786223304 rad). -->
<robot name="LLKnee_design">
  <link name="LLHip3_Link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="LLKnee_Link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="LLKnee_B11_Link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="LLKnee_Act1_Link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="LLKnee" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="LLHip3_Link"/>
    <child link="LLKnee_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="0" velocity="0"/>
  </joint>
  <joint name="LLKnee_B11" type="revolute">
    <origin xyz="0.34082 0 0" rpy="0 0 2.9717714530794686"/>
    <parent link="LLHip3_Link"/>
    <child link="LLKnee_B11_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="0" velocity="0"/>
  </joint>
  <joint name="LLKnee_Act1" type="prismatic">
    <origin xyz="0.27341 0 0" rpy="0 0 0"/>
    <parent link="LLKnee_B11_Link"/>
    <child link="LLKnee_Act1_Link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="0" velocity="0"/>
  </joint>
</robot>
