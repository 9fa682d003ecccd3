<?xml version="1.0"?>
<robot name="broken">
  <link name="base"/>
  <link name="finger"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="finger_joint" type="prismatic">
    <parent link="base"/><child link="finger"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="1"/>
    <mimic joint="thumb_joint" multiplier="1" offset="0"/>
  </joint>
</robot>
