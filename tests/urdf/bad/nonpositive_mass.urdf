<?xml version="1.0"?>
<!-- a link of negative mass -->
<robot name="nonpositive_mass">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0.1 0 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="87" velocity="2"/></joint>
  <link name="l1"><inertial><origin xyz="0.05 0.02 0.1"/><mass value="2.0"/><inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.025"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.05 -0.1 0.4" rpy="-0.4 0.1 0.2"/><axis xyz="0 1 0"/><limit lower="-2.9" upper="2.9" effort="87" velocity="2"/></joint>
  <link name="l2"><inertial><origin xyz="0.05 0.02 0.1"/><mass value="-1.0"/><inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.025"/></inertial></link>
</robot>
