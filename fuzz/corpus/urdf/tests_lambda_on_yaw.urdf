<?xml version="1.0"?>
<!-- spindle test model (tests/data/hybrid): a yaw joint carrying a planar lambda mechanism (1-RRPR)
     in its x-z plane, assembled at q = 0. Crank pivot O at the platform origin, cylinder pivot B
     at (l1, 0, 0) with l1 = 0.3 m, crank length l2 = |OP| = 0.1 m at 60 degrees below the x axis,
     so the piston (cylinder pivot to crank point P) is d0 = 0.264575131106 m long. Revolute axes +y.
     The crank reaches the dead centre (O, P, B collinear, P between them) at crank = -pi/3. -->
<robot name="lambda_on_yaw">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="platform">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="crank_link">
    <inertial>
      <origin xyz="0.05 0 -0.02" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="cylinder_link">
    <inertial>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="rod_link">
    <inertial>
      <origin xyz="-0.04 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="yaw" type="revolute">
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="platform"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <joint name="crank" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="platform"/>
    <child link="crank_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/>
  </joint>
  <joint name="cylinder" type="revolute">
    <origin xyz="0.3 0 0" rpy="0 2.8081194813379611 0"/>
    <parent link="platform"/>
    <child link="cylinder_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="0" velocity="5"/>
  </joint>
  <joint name="piston" type="prismatic">
    <origin xyz="0.26457513110645903 0 0" rpy="0 0 0"/>
    <parent link="cylinder_link"/>
    <child link="rod_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="0.2" effort="1000" velocity="1"/>
  </joint>
</robot>
