<?xml version="1.0"?>
<!-- spindle's symmetric 6-UPS Stewart-Gough platform, written by generate_stewart_6ups.py.
     Spanning tree: the platform hangs from the base through six passive virtual joints
     (x, y, z, then roll, pitch, yaw about the moving axes); each leg is a U (two revolutes
     at the base point), an actuated prismatic rod, and a spherical cut joint (not in the
     tree) from the rod end (origin of leg<i>_rod) to the platform. See README.md. -->
<robot name="stewart_6ups">
  <link name="base">
    <inertial>
      <origin xyz="0.0 0.0 -0.01" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.017" iyz="0" izz="0.034"/>
    </inertial>
  </link>
  <joint name="platform_x" type="prismatic">
    <origin xyz="0.0 0.0 0.25" rpy="0.0 0.0 0.0"/>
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
  <joint name="leg1_u1" type="revolute">
    <origin xyz="0.147721162951831 -0.02604722665004 0.0" rpy="0.372077058664134 0.0 -1.026054559586769"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg1_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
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
    <child link="leg1_cylinder"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
  </joint>
  <link name="leg1_cylinder">
    <inertial>
      <origin xyz="0.0 0.0 0.08" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00078" ixy="0" ixz="0" iyy="0.00078" iyz="0" izz="7e-05"/>
    </inertial>
  </link>
  <joint name="leg1_act" type="prismatic">
    <origin xyz="0.0 0.0 0.268362938399531" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <parent link="leg1_cylinder"/>
    <child link="leg1_rod"/>
    <limit lower="-0.08" upper="0.08" effort="400" velocity="0.2"/>
  </joint>
  <link name="leg1_rod">
    <inertial>
      <origin xyz="0.0 0.0 -0.06" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.000184" ixy="0" ixz="0" iyy="0.000184" iyz="0" izz="7.5e-06"/>
    </inertial>
  </link>
  <joint name="leg2_u1" type="revolute">
    <origin xyz="0.147721162951831 0.02604722665004 0.0" rpy="0.372077058664134 0.0 -2.115538094003024"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg2_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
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
    <child link="leg2_cylinder"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
  </joint>
  <link name="leg2_cylinder">
    <inertial>
      <origin xyz="0.0 0.0 0.08" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00078" ixy="0" ixz="0" iyy="0.00078" iyz="0" izz="7e-05"/>
    </inertial>
  </link>
  <joint name="leg2_act" type="prismatic">
    <origin xyz="0.0 0.0 0.268362938399531" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <parent link="leg2_cylinder"/>
    <child link="leg2_rod"/>
    <limit lower="-0.08" upper="0.08" effort="400" velocity="0.2"/>
  </joint>
  <link name="leg2_rod">
    <inertial>
      <origin xyz="0.0 0.0 -0.06" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.000184" ixy="0" ixz="0" iyy="0.000184" iyz="0" izz="7.5e-06"/>
    </inertial>
  </link>
  <joint name="leg3_u1" type="revolute">
    <origin xyz="-0.05130302149885 0.140953893117886 0.0" rpy="0.372077058664134 0.0 1.068340542806426"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg3_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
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
    <child link="leg3_cylinder"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
  </joint>
  <link name="leg3_cylinder">
    <inertial>
      <origin xyz="0.0 0.0 0.08" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00078" ixy="0" ixz="0" iyy="0.00078" iyz="0" izz="7e-05"/>
    </inertial>
  </link>
  <joint name="leg3_act" type="prismatic">
    <origin xyz="0.0 0.0 0.268362938399531" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <parent link="leg3_cylinder"/>
    <child link="leg3_rod"/>
    <limit lower="-0.08" upper="0.08" effort="400" velocity="0.2"/>
  </joint>
  <link name="leg3_rod">
    <inertial>
      <origin xyz="0.0 0.0 -0.06" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.000184" ixy="0" ixz="0" iyy="0.000184" iyz="0" izz="7.5e-06"/>
    </inertial>
  </link>
  <joint name="leg4_u1" type="revolute">
    <origin xyz="-0.096418141452981 0.114906666467847 0.0" rpy="0.372077058664134 0.0 -0.021142991609828"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg4_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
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
    <child link="leg4_cylinder"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
  </joint>
  <link name="leg4_cylinder">
    <inertial>
      <origin xyz="0.0 0.0 0.08" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00078" ixy="0" ixz="0" iyy="0.00078" iyz="0" izz="7e-05"/>
    </inertial>
  </link>
  <joint name="leg4_act" type="prismatic">
    <origin xyz="0.0 0.0 0.268362938399531" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <parent link="leg4_cylinder"/>
    <child link="leg4_rod"/>
    <limit lower="-0.08" upper="0.08" effort="400" velocity="0.2"/>
  </joint>
  <link name="leg4_rod">
    <inertial>
      <origin xyz="0.0 0.0 -0.06" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.000184" ixy="0" ixz="0" iyy="0.000184" iyz="0" izz="7.5e-06"/>
    </inertial>
  </link>
  <joint name="leg5_u1" type="revolute">
    <origin xyz="-0.096418141452981 -0.114906666467847 0.0" rpy="0.372077058664134 0.0 -3.120449661979965"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg5_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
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
    <child link="leg5_cylinder"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
  </joint>
  <link name="leg5_cylinder">
    <inertial>
      <origin xyz="0.0 0.0 0.08" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00078" ixy="0" ixz="0" iyy="0.00078" iyz="0" izz="7e-05"/>
    </inertial>
  </link>
  <joint name="leg5_act" type="prismatic">
    <origin xyz="0.0 0.0 0.268362938399531" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <parent link="leg5_cylinder"/>
    <child link="leg5_rod"/>
    <limit lower="-0.08" upper="0.08" effort="400" velocity="0.2"/>
  </joint>
  <link name="leg5_rod">
    <inertial>
      <origin xyz="0.0 0.0 -0.06" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.000184" ixy="0" ixz="0" iyy="0.000184" iyz="0" izz="7.5e-06"/>
    </inertial>
  </link>
  <joint name="leg6_u1" type="revolute">
    <origin xyz="-0.05130302149885 -0.140953893117886 0.0" rpy="0.372077058664134 0.0 2.073252110783367"/>
    <axis xyz="1 0 0"/>
    <parent link="base"/>
    <child link="leg6_cross"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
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
    <child link="leg6_cylinder"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="3"/>
  </joint>
  <link name="leg6_cylinder">
    <inertial>
      <origin xyz="0.0 0.0 0.08" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00078" ixy="0" ixz="0" iyy="0.00078" iyz="0" izz="7e-05"/>
    </inertial>
  </link>
  <joint name="leg6_act" type="prismatic">
    <origin xyz="0.0 0.0 0.268362938399531" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <parent link="leg6_cylinder"/>
    <child link="leg6_rod"/>
    <limit lower="-0.08" upper="0.08" effort="400" velocity="0.2"/>
  </joint>
  <link name="leg6_rod">
    <inertial>
      <origin xyz="0.0 0.0 -0.06" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.000184" ixy="0" ixz="0" iyy="0.000184" iyz="0" izz="7.5e-06"/>
    </inertial>
  </link>
</robot>
