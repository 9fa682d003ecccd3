<robot name="rcm_2ups1u_table_20_4">
  <link name="Base"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.00016" iyz="0" izz="0.00016"/></inertial></link>
  <link name="Cross"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/></inertial></link>
  <link name="Platform"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.00016" iyz="0" izz="0.00016"/></inertial></link>
  <joint name="Roll" type="revolute"><parent link="Base"/><child link="Cross"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="1.0 0.0 0.0"/><limit lower="-1.047197551" upper="1.047197551" effort="0" velocity="0"/></joint>
  <joint name="Pitch" type="revolute"><parent link="Cross"/><child link="Platform"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-1.047197551" upper="1.047197551" effort="0" velocity="0"/></joint>
  <link name="Ball1"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="3.2e-06" ixy="0" ixz="0" iyy="3.2e-06" iyz="0" izz="3.2e-06"/></inertial></link>
  <link name="Cylinder1"><inertial><origin xyz="0.0 0.0 0.122756774859008" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="4.8e-05" ixy="0" ixz="0" iyy="4.8e-05" iyz="0" izz="4.8e-05"/></inertial></link>
  <link name="Rod1"><inertial><origin xyz="0.0 0.0 -0.092067581144256" rpy="0 0 0"/><mass value="0.14"/><inertia ixx="2.24e-05" ixy="0" ixz="0" iyy="2.24e-05" iyz="0" izz="2.24e-05"/></inertial></link>
  <joint name="S11" type="revolute"><parent link="Base"/><child link="Ball1"/><origin xyz="0.059140352491436 -0.096288206480278 -0.31" rpy="0.092005983277186 0.062355690897159 0.0"/><axis xyz="1.0 0.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="S12" type="revolute"><parent link="Ball1"/><child link="Cylinder1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="Act1" type="prismatic"><parent link="Cylinder1"/><child link="Rod1"/><origin xyz="0.0 0.0 0.30689193714752" rpy="0.0 0.0 0.0"/><axis xyz="0.0 0.0 1.0"/><limit lower="-0.1268919371" upper="0.1331080629" effort="1000" velocity="0.1"/></joint>
  <link name="Ball2"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="3.2e-06" ixy="0" ixz="0" iyy="3.2e-06" iyz="0" izz="3.2e-06"/></inertial></link>
  <link name="Cylinder2"><inertial><origin xyz="0.0 0.0 0.127356726610192" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="4.8e-05" ixy="0" ixz="0" iyy="4.8e-05" iyz="0" izz="4.8e-05"/></inertial></link>
  <link name="Rod2"><inertial><origin xyz="0.0 0.0 -0.095517544957644" rpy="0 0 0"/><mass value="0.14"/><inertia ixx="2.24e-05" ixy="0" ixz="0" iyy="2.24e-05" iyz="0" izz="2.24e-05"/></inertial></link>
  <joint name="S21" type="revolute"><parent link="Base"/><child link="Ball2"/><origin xyz="0.065142119751837 0.030667641484752 -0.306" rpy="-0.149686017636764 0.208700625455938 0.0"/><axis xyz="1.0 0.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="S22" type="revolute"><parent link="Ball2"/><child link="Cylinder2"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="Act2" type="prismatic"><parent link="Cylinder2"/><child link="Rod2"/><origin xyz="0.0 0.0 0.318391816525479" rpy="0.0 0.0 0.0"/><axis xyz="0.0 0.0 1.0"/><limit lower="-0.1383918165" upper="0.1216081835" effort="1000" velocity="0.1"/></joint>
</robot>
