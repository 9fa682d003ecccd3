<robot name="ankle_2sprr1u_table_4_1">
  <link name="Base"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.00016" iyz="0" izz="0.00016"/></inertial></link>
  <link name="Cross"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/></inertial></link>
  <link name="Platform"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.6"/><inertia ixx="9.6e-05" ixy="0" ixz="0" iyy="9.6e-05" iyz="0" izz="9.6e-05"/></inertial></link>
  <joint name="Roll" type="revolute"><parent link="Base"/><child link="Cross"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="1.0 0.0 0.0"/><limit lower="-0.9948376736" upper="0.9948376736" effort="0" velocity="0"/></joint>
  <joint name="Pitch" type="revolute"><parent link="Cross"/><child link="Platform"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-0.8988445648" upper="0.7853981634" effort="0" velocity="0"/></joint>
  <link name="Link1"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="3.2e-06" ixy="0" ixz="0" iyy="3.2e-06" iyz="0" izz="3.2e-06"/></inertial></link>
  <joint name="E1" type="revolute"><parent link="Platform"/><child link="Link1"/><origin xyz="-0.07 0.04 0.0" rpy="0.0 0.0 0.0"/><axis xyz="1.0 0.0 0.0"/><limit lower="-3.141592654" upper="3.141592654" effort="0" velocity="0"/></joint>
  <link name="Ball1"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="3.2e-06" ixy="0" ixz="0" iyy="3.2e-06" iyz="0" izz="3.2e-06"/></inertial></link>
  <link name="Cylinder1"><inertial><origin xyz="0.0 0.0 0.106387325463587" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="4.8e-05" ixy="0" ixz="0" iyy="4.8e-05" iyz="0" izz="4.8e-05"/></inertial></link>
  <link name="Rod1"><inertial><origin xyz="0.0 0.0 -0.079790494097691" rpy="0 0 0"/><mass value="0.14"/><inertia ixx="2.24e-05" ixy="0" ixz="0" iyy="2.24e-05" iyz="0" izz="2.24e-05"/></inertial></link>
  <joint name="S11" type="revolute"><parent link="Base"/><child link="Ball1"/><origin xyz="-0.0223 0.025 0.29127" rpy="3.090974463380766 -0.18055408220557 3.141592653589793"/><axis xyz="1.0 0.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="S12" type="revolute"><parent link="Ball1"/><child link="Cylinder1"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="Act1" type="prismatic"><parent link="Cylinder1"/><child link="Rod1"/><origin xyz="0.0 0.0 0.265968313658969" rpy="0.0 0.0 0.0"/><axis xyz="0.0 0.0 1.0"/><limit lower="-0.04496831366" upper="0.06503168634" effort="754" velocity="0.081"/></joint>
  <link name="Link2"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="3.2e-06" ixy="0" ixz="0" iyy="3.2e-06" iyz="0" izz="3.2e-06"/></inertial></link>
  <joint name="E2" type="revolute"><parent link="Platform"/><child link="Link2"/><origin xyz="-0.07 -0.04 0.0" rpy="0.0 0.0 0.0"/><axis xyz="1.0 0.0 0.0"/><limit lower="-3.141592654" upper="3.141592654" effort="0" velocity="0"/></joint>
  <link name="Ball2"><inertial><origin xyz="0.0 0.0 0.0" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="3.2e-06" ixy="0" ixz="0" iyy="3.2e-06" iyz="0" izz="3.2e-06"/></inertial></link>
  <link name="Cylinder2"><inertial><origin xyz="0.0 0.0 0.106387325463587" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="4.8e-05" ixy="0" ixz="0" iyy="4.8e-05" iyz="0" izz="4.8e-05"/></inertial></link>
  <link name="Rod2"><inertial><origin xyz="0.0 0.0 -0.079790494097691" rpy="0 0 0"/><mass value="0.14"/><inertia ixx="2.24e-05" ixy="0" ixz="0" iyy="2.24e-05" iyz="0" izz="2.24e-05"/></inertial></link>
  <joint name="S21" type="revolute"><parent link="Base"/><child link="Ball2"/><origin xyz="-0.0223 -0.025 0.29127" rpy="-3.090974463380766 -0.18055408220557 3.141592653589793"/><axis xyz="1.0 0.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="S22" type="revolute"><parent link="Ball2"/><child link="Cylinder2"/><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-1.2" upper="1.2" effort="0" velocity="0"/></joint>
  <joint name="Act2" type="prismatic"><parent link="Cylinder2"/><child link="Rod2"/><origin xyz="0.0 0.0 0.265968313658969" rpy="0.0 0.0 0.0"/><axis xyz="0.0 0.0 1.0"/><limit lower="-0.04496831366" upper="0.06503168634" effort="754" velocity="0.081"/></joint>
</robot>
