<?xml version="1.0"?>
<!-- cocarry model compiler test input: prismatic and continuous joints, oblique axes, rotated
     joint origins (the general path of the algorithms, which JVRC-1 and HRP-4C never take). -->
<robot name="general">
  <link name="base">
    <inertial><mass value="3.0"/><origin xyz="0.01 0.02 0.03" rpy="0.1 0.2 0.3"/><inertia ixx="0.03" ixy="0.001" ixz="0" iyy="0.04" iyz="0.002" izz="0.05"/></inertial>
  </link>
  <link name="slider">
    <inertial><mass value="1.5"/><origin xyz="0.05 0 0.1" rpy="0 0.4 0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.008"/></inertial>
  </link>
  <link name="arm">
    <inertial><mass value="1.0"/><origin xyz="0 0.1 0.2" rpy="0.3 0 0"/><inertia ixx="0.006" ixy="0" ixz="0.0005" iyy="0.007" iyz="0" izz="0.004"/></inertial>
  </link>
  <link name="forearm">
    <inertial><mass value="0.7"/><origin xyz="0.1 0 0" rpy="0 0 0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
  </link>
  <link name="tool"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="slider"/>
    <origin xyz="0.1 -0.05 0.2" rpy="0.3 -0.2 0.5"/><axis xyz="0 0.6 0.8"/>
    <limit lower="-0.3" upper="0.3" effort="100" velocity="1"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="slider"/><child link="arm"/>
    <origin xyz="0 0 0.25" rpy="-0.4 0.1 0.2"/><axis xyz="1 1 0"/>
  </joint>
  <joint name="bend" type="revolute">
    <parent link="arm"/><child link="forearm"/>
    <origin xyz="0 0.2 0.3" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="5"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="forearm"/><child link="tool"/>
    <origin xyz="0.2 0 0" rpy="0.5 0.5 0"/>
  </joint>
</robot>
