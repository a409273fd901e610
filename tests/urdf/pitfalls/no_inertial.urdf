<?xml version="1.0"?>
<!-- a moving link without <inertial> is massless (l1), the next one carries the mass -->
<robot name="no_inertial">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0.1 0 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="87" velocity="2"/></joint>
  <link name="l1"/>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.05 -0.1 0.4" rpy="-0.4 0.1 0.2"/><axis xyz="0 1 0"/><limit lower="-2.9" upper="2.9" effort="87" velocity="2"/></joint>
  <link name="l2"><inertial><origin xyz="0.2 0.03 -0.05"/><mass value="1.5"/><inertia ixx="0.01" ixy="-0.0005" ixz="0.001" iyy="0.04" iyz="0.0002" izz="0.035"/></inertial></link>
</robot>
