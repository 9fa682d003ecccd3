<?xml version="1.0"?>
<!-- spindle's symmetric 6-RUS Stewart-Gough platform, written by generate_stewart_6rus.py.
     Spanning tree: the platform hangs from the base through six passive virtual joints
     (x, y, z, then roll, pitch, yaw about the moving axes); each leg is an actuated crank
     (revolute at the base), a U at the crank end, a rod of fixed length, and a spherical
     cut joint (not in the tree) from the rod end (link leg<i>_rod_end) to the platform. -->
<robot name="stewart_6rus">
  <link name="base">
    <inertial>
      <origin xyz="0.0 0.0 -0.01" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.017" iyz="0" izz="0.034"/>
    </inertial>
  </link>
  <joint name="platform_x" type="prismatic">
    <origin xyz="0.0 0.0 0.2" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="platform_x_link"/>
    <limit lower="-0.1" upper="0.1" effort="0" velocity="1"/>
  </joint>
  <link name="platform_x_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <joint name="platform_y" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <parent link="platform_x_link"/>
    <child link="platform_y_link"/>
    <limit lower="-0.1" upper="0.1" effort="0" velocity="1"/>
  </joint>
  <link name="platform_y_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <joint name="platform_z" type="prismatic">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <parent link="platform_y_link"/>
    <child link="platform_z_link"/>
    <limit lower="-0.1" upper="0.1" effort="0" velocity="1"/>
  </joint>
  <link name="platform_z_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <joint name="platform_roll" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <parent link="platform_z_link"/>
    <child link="platform_roll_link"/>
    <limit lower="-0.6" upper="0.6" effort="0" velocity="1"/>
  </joint>
  <link name="platform_roll_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <joint name="platform_pitch" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <parent link="platform_roll_link"/>
    <child link="platform_pitch_link"/>
    <limit lower="-0.6" upper="0.6" effort="0" velocity="1"/>
  </joint>
  <link name="platform_pitch_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <joint name="platform_yaw" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <parent link="platform_pitch_link"/>
    <child link="platform"/>
    <limit lower="-0.6" upper="0.6" effort="0" velocity="1"/>
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0.0 0.0 0.005" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00541" ixy="0" ixz="0" iyy="0.00541" iyz="0" izz="0.0108"/>
    </inertial>
  </link>
  <joint name="leg1_crank" type="revolute">
    <origin xyz="0.140953893117886 -0.05130302149885 0.0" rpy="3.141592653589793 0.0 -0.349065850398866"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg1_arm"/>
    <limit lower="-1.0" upper="1.0" effort="20" velocity="5"/>
  </joint>
  <link name="leg1_arm">
    <inertial>
      <origin xyz="0.0 0.06 0.0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="leg1_u1" type="revolute">
    <origin xyz="0.0 0.12 0.0" rpy="2.932363237970951 -0.601828227133799 -1.570796326794897"/>
    <axis xyz="1 0 0"/>
    <parent link="leg1_arm"/>
    <child link="leg1_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg1_cross">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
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
      <origin xyz="0.0 0.0 0.124019477979913" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00062" ixy="0" ixz="0" iyy="0.00062" iyz="0" izz="6e-06"/>
    </inertial>
  </link>
  <joint name="leg1_rod_end_joint" type="fixed">
    <origin xyz="0.0 0.0 0.248038955959825" rpy="0.0 0.0 0.0"/>
    <parent link="leg1_rod"/>
    <child link="leg1_rod_end"/>
  </joint>
  <link name="leg1_rod_end">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <joint name="leg2_crank" type="revolute">
    <origin xyz="0.140953893117886 0.05130302149885 0.0" rpy="0.0 0.0 0.349065850398866"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg2_arm"/>
    <limit lower="-1.0" upper="1.0" effort="20" velocity="5"/>
  </joint>
  <link name="leg2_arm">
    <inertial>
      <origin xyz="0.0 0.06 0.0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="leg2_u1" type="revolute">
    <origin xyz="0.0 0.12 0.0" rpy="-0.209229415618842 -0.601828227133799 1.570796326794897"/>
    <axis xyz="1 0 0"/>
    <parent link="leg2_arm"/>
    <child link="leg2_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg2_cross">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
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
      <origin xyz="0.0 0.0 0.124019477979913" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00062" ixy="0" ixz="0" iyy="0.00062" iyz="0" izz="6e-06"/>
    </inertial>
  </link>
  <joint name="leg2_rod_end_joint" type="fixed">
    <origin xyz="0.0 0.0 0.248038955959825" rpy="0.0 0.0 0.0"/>
    <parent link="leg2_rod"/>
    <child link="leg2_rod_end"/>
  </joint>
  <link name="leg2_rod_end">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <joint name="leg3_crank" type="revolute">
    <origin xyz="-0.02604722665004 0.147721162951831 0.0" rpy="3.141592653589793 0.0 1.74532925199433"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg3_arm"/>
    <limit lower="-1.0" upper="1.0" effort="20" velocity="5"/>
  </joint>
  <link name="leg3_arm">
    <inertial>
      <origin xyz="0.0 0.06 0.0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="leg3_u1" type="revolute">
    <origin xyz="0.0 0.12 0.0" rpy="2.932363237970951 -0.601828227133799 -1.570796326794897"/>
    <axis xyz="1 0 0"/>
    <parent link="leg3_arm"/>
    <child link="leg3_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg3_cross">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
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
      <origin xyz="0.0 0.0 0.124019477979913" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00062" ixy="0" ixz="0" iyy="0.00062" iyz="0" izz="6e-06"/>
    </inertial>
  </link>
  <joint name="leg3_rod_end_joint" type="fixed">
    <origin xyz="0.0 0.0 0.248038955959825" rpy="0.0 0.0 0.0"/>
    <parent link="leg3_rod"/>
    <child link="leg3_rod_end"/>
  </joint>
  <link name="leg3_rod_end">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <joint name="leg4_crank" type="revolute">
    <origin xyz="-0.114906666467847 0.096418141452981 0.0" rpy="0.0 0.0 2.443460952792061"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg4_arm"/>
    <limit lower="-1.0" upper="1.0" effort="20" velocity="5"/>
  </joint>
  <link name="leg4_arm">
    <inertial>
      <origin xyz="0.0 0.06 0.0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="leg4_u1" type="revolute">
    <origin xyz="0.0 0.12 0.0" rpy="-0.209229415618842 -0.601828227133799 1.570796326794897"/>
    <axis xyz="1 0 0"/>
    <parent link="leg4_arm"/>
    <child link="leg4_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg4_cross">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="leg4_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <parent link="leg4_cross"/>
    <child link="leg4_rod"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg4_rod">
    <inertial>
      <origin xyz="0.0 0.0 0.124019477979913" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00062" ixy="0" ixz="0" iyy="0.00062" iyz="0" izz="6e-06"/>
    </inertial>
  </link>
  <joint name="leg4_rod_end_joint" type="fixed">
    <origin xyz="0.0 0.0 0.248038955959825" rpy="0.0 0.0 0.0"/>
    <parent link="leg4_rod"/>
    <child link="leg4_rod_end"/>
  </joint>
  <link name="leg4_rod_end">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <joint name="leg5_crank" type="revolute">
    <origin xyz="-0.114906666467847 -0.096418141452981 0.0" rpy="3.141592653589793 0.0 -2.443460952792062"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg5_arm"/>
    <limit lower="-1.0" upper="1.0" effort="20" velocity="5"/>
  </joint>
  <link name="leg5_arm">
    <inertial>
      <origin xyz="0.0 0.06 0.0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="leg5_u1" type="revolute">
    <origin xyz="0.0 0.12 0.0" rpy="2.932363237970951 -0.601828227133799 -1.570796326794897"/>
    <axis xyz="1 0 0"/>
    <parent link="leg5_arm"/>
    <child link="leg5_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg5_cross">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="leg5_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <parent link="leg5_cross"/>
    <child link="leg5_rod"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg5_rod">
    <inertial>
      <origin xyz="0.0 0.0 0.124019477979913" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00062" ixy="0" ixz="0" iyy="0.00062" iyz="0" izz="6e-06"/>
    </inertial>
  </link>
  <joint name="leg5_rod_end_joint" type="fixed">
    <origin xyz="0.0 0.0 0.248038955959825" rpy="0.0 0.0 0.0"/>
    <parent link="leg5_rod"/>
    <child link="leg5_rod_end"/>
  </joint>
  <link name="leg5_rod_end">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <joint name="leg6_crank" type="revolute">
    <origin xyz="-0.02604722665004 -0.147721162951831 0.0" rpy="0.0 0.0 -1.74532925199433"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg6_arm"/>
    <limit lower="-1.0" upper="1.0" effort="20" velocity="5"/>
  </joint>
  <link name="leg6_arm">
    <inertial>
      <origin xyz="0.0 0.06 0.0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="leg6_u1" type="revolute">
    <origin xyz="0.0 0.12 0.0" rpy="-0.209229415618842 -0.601828227133799 1.570796326794897"/>
    <axis xyz="1 0 0"/>
    <parent link="leg6_arm"/>
    <child link="leg6_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg6_cross">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="leg6_u2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
    <parent link="leg6_cross"/>
    <child link="leg6_rod"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="5"/>
  </joint>
  <link name="leg6_rod">
    <inertial>
      <origin xyz="0.0 0.0 0.124019477979913" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00062" ixy="0" ixz="0" iyy="0.00062" iyz="0" izz="6e-06"/>
    </inertial>
  </link>
  <joint name="leg6_rod_end_joint" type="fixed">
    <origin xyz="0.0 0.0 0.248038955959825" rpy="0.0 0.0 0.0"/>
    <parent link="leg6_rod"/>
    <child link="leg6_rod_end"/>
  </joint>
  <link name="leg6_rod_end">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
</robot>
