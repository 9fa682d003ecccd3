<?xml version="1.0"?>
<!-- spindle's 3D slider-crank (book section 7.1.5), SS (ball ZYX at the pin, spherical cut at the slider); written by
     generate_slider_crank.py (edit the script, not this file). Dimensions are spindle's, see
     README.md. The rod end (origin of the slider link) is pinned to the rod by a spherical cut
     joint that is not in the tree. -->
<robot name="slider_crank_ss">
  <link name="ground">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="crank" type="revolute">
    <origin xyz="0.0 0.03 0.04" rpy="0 0 0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="ground"/>
    <child link="crank_link"/>
    <limit lower="-100" upper="100" effort="10" velocity="20"/>
  </joint>
  <link name="crank_link">
    <inertial>
      <origin xyz="0.0 0.0 0.025" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="5e-05"/>
    </inertial>
  </link>
  <joint name="rod_b1" type="revolute">
    <origin xyz="0.0 0.0 0.05" rpy="0 0 0"/>
    <axis xyz="0.0 0.9486832980505139 -0.31622776601683794"/>
    <parent link="crank_link"/>
    <child link="rod_b1_link"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="20"/>
  </joint>
  <link name="rod_b1_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <joint name="rod_b2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="-0.4743416490252569 -0.2783882181415011 -0.8351646544245034"/>
    <parent link="rod_b1_link"/>
    <child link="rod_b2_link"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="20"/>
  </joint>
  <link name="rod_b2_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <joint name="rod_spin" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="0.8803408430829505 -0.15 -0.44999999999999996"/>
    <parent link="rod_b2_link"/>
    <child link="rod_link"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="20"/>
  </joint>
  <link name="rod_link">
    <inertial>
      <origin xyz="0.08803408430829505 -0.015 -0.045" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000225775" ixy="0.00013191907533598014" ixz="0.00039575722600794033" iyy="0.0009775225000000002" iyz="-6.743249999999998e-05" izz="0.0007977025000000001"/>
    </inertial>
  </link>
  <joint name="slider" type="prismatic">
    <origin xyz="0.1760681686165901 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="ground"/>
    <child link="slider_link"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="20"/>
  </joint>
  <link name="slider_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
</robot>
