<?xml version="1.0"?>
<robot name="lwa3">
  <link name="base_link"/>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.25" upper="6.25" effort="370" velocity="0.43633231299858238"/>
    <dynamics damping="2.3999999999999999" friction="2.1000000000000001"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0 0 0.18410000000000001" rpy="0 0 0"/>
      <mass value="4.2350000000000003"/>
      <inertia ixx="0.0088935000000000004" ixy="0" ixz="0" iyy="0.0088935000000000004" iyz="0" izz="0.0076230000000000004"/>
    </inertial>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0.29999999999999999" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.97" upper="1.97" effort="370" velocity="0.43633231299858238"/>
    <dynamics damping="2.3999999999999999" friction="2.1000000000000001"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4.2359999999999998"/>
      <inertia ixx="0.0088956" ixy="0" ixz="0" iyy="0.0088956" iyz="0" izz="0.0076247999999999993"/>
    </inertial>
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.25" upper="6.25" effort="176" velocity="0.41887902047863912"/>
    <dynamics damping="0.94999999999999996" friction="0.80000000000000004"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0 0 0.161" rpy="0 0 0"/>
      <mass value="2.5760000000000001"/>
      <inertia ixx="0.0037566666666666668" ixy="0" ixz="0" iyy="0.0037566666666666668" iyz="0" izz="0.0032200000000000006"/>
    </inertial>
  </link>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.32800000000000001" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.97" upper="1.97" effort="176" velocity="0.41887902047863912"/>
    <dynamics damping="0.94999999999999996" friction="0.80000000000000004"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.4710000000000001"/>
      <inertia ixx="0.0036035416666666668" ixy="0" ixz="0" iyy="0.0036035416666666668" iyz="0" izz="0.0030887500000000008"/>
    </inertial>
  </link>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.25" upper="6.25" effort="41.600000000000001" velocity="0.43633231299858238"/>
    <dynamics damping="0.23000000000000001" friction="0.20000000000000001"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0 0.1255" rpy="0 0 0"/>
      <mass value="1.6199999999999999"/>
      <inertia ixx="0.0015120000000000001" ixy="0" ixz="0" iyy="0.0015120000000000001" iyz="0" izz="0.0012960000000000001"/>
    </inertial>
  </link>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0.27650000000000002" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.97" upper="1.97" effort="41.600000000000001" velocity="0.43633231299858238"/>
    <dynamics damping="0.23000000000000001" friction="0.20000000000000001"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.502"/>
      <inertia ixx="0.0014018666666666668" ixy="0" ixz="0" iyy="0.0014018666666666668" iyz="0" izz="0.0012016000000000002"/>
    </inertial>
  </link>
  <joint name="joint_7" type="revolute">
    <parent link="link_6"/>
    <child link="link_7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.25" upper="6.25" effort="9.5999999999999996" velocity="0.87266462599716477"/>
    <dynamics damping="0.025999999999999999" friction="0.044999999999999998"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="0 0 0.043200000000000002" rpy="0 0 0"/>
      <mass value="1.2730000000000001"/>
      <inertia ixx="0.0006683250000000001" ixy="0" ixz="0" iyy="0.0006683250000000001" iyz="0" izz="0.00057285000000000007"/>
    </inertial>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link_7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.38569999999999999" rpy="0 0 0"/>
  </joint>
  <link name="flange"/>
</robot>
