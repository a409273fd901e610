<?xml version="1.0"?>
<!-- The 2-DOF planar arm of Tran et al. (Actuators 2024, 13, 207), Table 1, as a URDF: links
     along x, joints about -y, so that q = 0 is horizontal and a positive q lifts the arm against
     gravity (-z in the URDF convention). A fixed base and a massless tool frame at the tip. -->
<robot name="paper_arm">
  <link name="base"/>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.5 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="150" velocity="10"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.4 0 0" rpy="0.3 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.8" ixy="0" ixz="0" iyy="0.8" iyz="0" izz="0.8"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link2"/>
    <child link="tool"/>
    <origin xyz="0.8 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
