<robot name="torso_2spu1u_table_4_4">
  <link name="Base"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="2.0"/><inertia ixx="0.00032" ixy="0" ixz="0" iyy="0.00032" iyz="0" izz="0.00032"/></inertial></link>
  <link name="Cross"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/></inertial></link>
  <link name="Platform"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="8.0"/><inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00128" iyz="0" izz="0.00128"/></inertial></link>
  <joint name="Roll" type="revolute"><parent link="Base"/><child link="Cross"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="1.0 0.0 0.0"/><limit lower="-0.6283185307" upper="0.6283185307" effort="0" velocity="0"/></joint>
  <joint name="Pitch" type="revolute"><parent link="Cross"/><child link="Platform"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-0.436332313" upper="0.5061454831" effort="0" velocity="0"/></joint>
  <link name="Ball1"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="3.2e-06" ixy="0" ixz="0" iyy="3.2e-06" iyz="0" izz="3.2e-06"/></inertial></link>
  <link name="Cylinder1"><inertial><origin xyz="0.0 0.0 0.096026253910064" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="8e-05"/></inertial></link>
  <link name="Rod1"><inertial><origin xyz="0.0 0.0 -0.072019690432548" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="3.2e-05" ixy="0" ixz="0" iyy="3.2e-05" iyz="0" izz="3.2e-05"/></inertial></link>
  <joint name="S11" type="revolute"><parent link="Base"/><child link="Ball1"/><origin xyz="-0.08049 0.02 -0.21" rpy="-0.238909886186333 -0.046018989073054 0.0"/><axis xyz="1.0 0.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="S12" type="revolute"><parent link="Ball1"/><child link="Cylinder1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="Act1" type="prismatic"><parent link="Cylinder1"/><child link="Rod1"/><origin xyz="0.0 0.0 0.240065634775159" rpy="0.0 0.0 0.0"/><axis xyz="0.0 0.0 1.0"/><limit lower="-0.04506563478" upper="0.04393436522" effort="2716" velocity="0.291"/></joint>
  <link name="Ball2"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="3.2e-06" ixy="0" ixz="0" iyy="3.2e-06" iyz="0" izz="3.2e-06"/></inertial></link>
  <link name="Cylinder2"><inertial><origin xyz="0.0 0.0 0.096026253910064" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="8e-05"/></inertial></link>
  <link name="Rod2"><inertial><origin xyz="0.0 0.0 -0.072019690432548" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="3.2e-05" ixy="0" ixz="0" iyy="3.2e-05" iyz="0" izz="3.2e-05"/></inertial></link>
  <joint name="S21" type="revolute"><parent link="Base"/><child link="Ball2"/><origin xyz="-0.08049 -0.02 -0.21" rpy="0.238909886186333 -0.046018989073054 0.0"/><axis xyz="1.0 0.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="S22" type="revolute"><parent link="Ball2"/><child link="Cylinder2"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="Act2" type="prismatic"><parent link="Cylinder2"/><child link="Rod2"/><origin xyz="0.0 0.0 0.240065634775159" rpy="0.0 0.0 0.0"/><axis xyz="0.0 0.0 1.0"/><limit lower="-0.04506563478" upper="0.04393436522" effort="2716" velocity="0.291"/></joint>
</robot>
