<?xml version="1.0"?>
<!-- spindle's 3-RUS orientation mechanism, written by generate_rus3.py.
     Spanning tree: the platform hangs from the base through the three revolutes of a
     passive central spherical joint (x, y, z of the moving frame, one origin); each leg is
     an actuated crank (revolute at the base), a U at the crank end, a rod of fixed length,
     and a spherical cut joint (not in the tree) from the rod end (link leg<i>_rod_end) to
     the platform. -->
<robot name="rus3_wrist">
  <link name="base">
    <inertial>
      <origin xyz="0.0 0.0 -0.01" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.011"/>
    </inertial>
  </link>
  <joint name="sphere_x" type="revolute">
    <origin xyz="0.0 0.0 0.12" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="sphere_x_link"/>
    <limit lower="-1.0" upper="1.0" effort="0" velocity="5"/>
  </joint>
  <link name="sphere_x_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <joint name="sphere_y" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <parent link="sphere_x_link"/>
    <child link="sphere_y_link"/>
    <limit lower="-1.0" upper="1.0" effort="0" velocity="5"/>
  </joint>
  <link name="sphere_y_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <joint name="sphere_z" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <parent link="sphere_y_link"/>
    <child link="platform"/>
    <limit lower="-1.0" upper="1.0" effort="0" velocity="5"/>
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0.0 0.0 0.01" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0007"/>
    </inertial>
  </link>
  <joint name="leg1_crank" type="revolute">
    <origin xyz="0.06 -0.110241427555793 0.081962812269295" rpy="-0.698131700797732 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg1_arm"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="5"/>
  </joint>
  <link name="leg1_arm">
    <inertial>
      <origin xyz="0.0 0.03 0.0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <joint name="leg1_u1" type="revolute">
    <origin xyz="0.0 0.06 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <parent link="leg1_arm"/>
    <child link="leg1_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg1_cross">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="leg1_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <parent link="leg1_cross"/>
    <child link="leg1_rod"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg1_rod">
    <inertial>
      <origin xyz="0.0 0.0 0.05" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="2.5e-05" ixy="0" ixz="0" iyy="2.5e-05" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="leg1_rod_end_joint" type="fixed">
    <origin xyz="0.0 0.0 0.1" rpy="0.0 0.0 0.0"/>
    <parent link="leg1_rod"/>
    <child link="leg1_rod_end"/>
  </joint>
  <link name="leg1_rod_end">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <joint name="leg2_crank" type="revolute">
    <origin xyz="0.049567697657879 0.115629321307861 0.068896619687681" rpy="-0.603691484339788 0.099765919584145 2.325108109868365"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg2_arm"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="5"/>
  </joint>
  <link name="leg2_arm">
    <inertial>
      <origin xyz="0.0 0.0325 0.0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <joint name="leg2_u1" type="revolute">
    <origin xyz="0.0 0.065 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <parent link="leg2_arm"/>
    <child link="leg2_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg2_cross">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="leg2_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <parent link="leg2_cross"/>
    <child link="leg2_rod"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg2_rod">
    <inertial>
      <origin xyz="0.0 0.0 0.0475" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="2.5e-05" ixy="0" ixz="0" iyy="2.5e-05" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="leg2_rod_end_joint" type="fixed">
    <origin xyz="0.0 0.0 0.095" rpy="0.0 0.0 0.0"/>
    <parent link="leg2_rod"/>
    <child link="leg2_rod_end"/>
  </joint>
  <link name="leg2_rod_end">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <joint name="leg3_crank" type="revolute">
    <origin xyz="-0.125258454825706 0.01770101020398 0.092266177638394" rpy="-0.780508443339267 -0.098569783294965 -2.280713721391113"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg3_arm"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="5"/>
  </joint>
  <link name="leg3_arm">
    <inertial>
      <origin xyz="0.0 0.0275 0.0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <joint name="leg3_u1" type="revolute">
    <origin xyz="0.0 0.055 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <parent link="leg3_arm"/>
    <child link="leg3_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg3_cross">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="leg3_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <parent link="leg3_cross"/>
    <child link="leg3_rod"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg3_rod">
    <inertial>
      <origin xyz="0.0 0.0 0.0525" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="2.5e-05" ixy="0" ixz="0" iyy="2.5e-05" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="leg3_rod_end_joint" type="fixed">
    <origin xyz="0.0 0.0 0.105" rpy="0.0 0.0 0.0"/>
    <parent link="leg3_rod"/>
    <child link="leg3_rod_end"/>
  </joint>
  <link name="leg3_rod_end">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
</robot>
