<?xml version="1.0"?>
<!-- fixed joints merged into the parent link (parallel axis theorem): a fixed link between the two movable joints, a sensor hanging off l1, a tool past the tip -->
<robot name="fixed_merge">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0.1 0 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="87" velocity="2"/></joint>
  <link name="l1"><inertial><origin xyz="0.05 0.02 0.1"/><mass value="2.0"/><inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.025"/></inertial></link>
  <joint name="mid" type="fixed"><parent link="l1"/><child link="l1b"/><origin xyz="0 0.1 0.2" rpy="0.3 -0.2 0.5"/></joint>
  <link name="l1b"><inertial><origin xyz="0.03 0 0.05" rpy="0.2 0.4 -0.1"/><mass value="0.7"/><inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.025"/></inertial></link>
  <joint name="sensor" type="fixed"><parent link="l1"/><child link="cam"/><origin xyz="0.1 0.1 0" rpy="1.0 0 0"/></joint>
  <link name="cam"><inertial><origin xyz="0.01 0.02 0.03"/><mass value="0.3"/><inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.025"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="l1b"/><child link="l2"/><origin xyz="0.05 -0.1 0.4" rpy="-0.4 0.1 0.2"/><axis xyz="0 1 0"/><limit lower="-2.9" upper="2.9" effort="87" velocity="2"/></joint>
  <link name="l2"><inertial><origin xyz="0.2 0.03 -0.05"/><mass value="1.5"/><inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.025"/></inertial></link>
  <joint name="tool" type="fixed"><parent link="l2"/><child link="tool"/><origin xyz="0.3 0 0" rpy="0 1.2 0"/></joint>
  <link name="tool"><inertial><origin xyz="0 0 0.05" rpy="0.5 0.5 0.5"/><mass value="0.4"/><inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.025"/></inertial></link>
</robot>
