<?xml version="1.0"?>
<!-- The arm of three_joint_arm.urdf with heavy joint friction in its <dynamics>: the base yaw
     (M^-1 b of order 1e3 1/s), the shoulder, and a prismatic forearm (b = 150 N.s/m on 0.8 kg:
     about 190 1/s), each with Coulomb friction. The paper's controller, which models none of it,
     lags it by more than 1e-3; a controller with the URDF's friction in its model does not. -->
<robot name="friction_heavy_arm">
  <link name="base"/>
  <link name="turret">
    <inertial><origin xyz="0 0.01 0.05" rpy="0 0 0.3"/><mass value="2.0"/>
      <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.025" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.2 0 0.02" rpy="0.1 0.2 0"/><mass value="1.5"/>
      <inertia ixx="0.003" ixy="0" ixz="0.0005" iyy="0.04" iyz="0" izz="0.04"/></inertial>
  </link>
  <link name="forearm">
    <inertial><origin xyz="0.1 0.005 0" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/></inertial>
  </link>
  <link name="tool">
    <inertial><origin xyz="0.02 0 0"/><mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="base_yaw" type="revolute">
    <parent link="base"/><child link="turret"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="40" velocity="2"/><dynamics damping="40" friction="5"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/><child link="upper_arm"/><origin xyz="0 0 0.12" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="2"/><dynamics damping="15" friction="4"/>
  </joint>
  <joint name="extension" type="prismatic">
    <parent link="upper_arm"/><child link="forearm"/><origin xyz="0.4 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.3" effort="100" velocity="0.5"/><dynamics damping="150" friction="10"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="forearm"/><child link="tool"/><origin xyz="0.25 0 0"/>
  </joint>
</robot>
