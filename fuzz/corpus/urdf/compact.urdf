<?xml version="1.0"?>
<!-- A second planar five-link biped, of other proportions than RABBIT (models/rabbit.urdf): a 20 kg torso on
     short legs with a femur shorter than the tibia, 34.8 kg in all. It is written in other URDF conventions than
     rabbit.urdf, to exercise the reader (docs/model.md "URDF"): legs along -z of their frames, hips offset
     sideways (+-0.12 m in y, projected away), knees about 0 -1 0 with limits, the foot and the torso top as
     fixed massless frames, the femur's inertial frame yawed by 90 degrees (its inertia about the plane's normal
     is the frame's ixx), transmissions in the actuator-nested form. -->
<robot name="compact">
  <gravity value="9.81"/>
  <link name="pelvis_torso">
    <inertial>
      <origin xyz="0 0 0.18" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.9" ixy="0" ixz="0" iyy="1.6" iyz="0" izz="0.4"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.5"/></geometry>
    </collision>
  </link>
  <link name="head"/>
  <joint name="head_mount" type="fixed">
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <parent link="pelvis_torso"/>
    <child link="head"/>
  </joint>

  <link name="thigh_a">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 1.5707963267948966"/>
      <mass value="5"/>
      <inertia ixx="0.12" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="shank_a">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <link name="sole_a"/>
  <link name="thigh_b">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 1.5707963267948966"/>
      <mass value="5"/>
      <inertia ixx="0.12" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="shank_b">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <link name="sole_b"/>

  <joint name="hip_a" type="continuous">
    <origin xyz="0 0.12 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="pelvis_torso"/>
    <child link="thigh_a"/>
  </joint>
  <joint name="knee_a" type="revolute">
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="0.05" effort="100" velocity="10"/>
    <parent link="thigh_a"/>
    <child link="shank_a"/>
  </joint>
  <joint name="ankle_a" type="fixed">
    <origin xyz="0 0 -0.36" rpy="0 0 0"/>
    <parent link="shank_a"/>
    <child link="sole_a"/>
  </joint>
  <joint name="hip_b" type="continuous">
    <origin xyz="0 -0.12 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="pelvis_torso"/>
    <child link="thigh_b"/>
  </joint>
  <joint name="knee_b" type="revolute">
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="0.05" effort="100" velocity="10"/>
    <parent link="thigh_b"/>
    <child link="shank_b"/>
  </joint>
  <joint name="ankle_b" type="fixed">
    <origin xyz="0 0 -0.36" rpy="0 0 0"/>
    <parent link="shank_b"/>
    <child link="sole_b"/>
  </joint>

  <transmission name="hip_a_tr">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="hip_a"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="hip_a_motor"><mechanicalReduction>80</mechanicalReduction><motorInertia>1.5e-4</motorInertia></actuator>
  </transmission>
  <transmission name="hip_b_tr">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="hip_b"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="hip_b_motor"><mechanicalReduction>80</mechanicalReduction><motorInertia>1.5e-4</motorInertia></actuator>
  </transmission>
  <transmission name="knee_a_tr">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="knee_a"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="knee_a_motor"><mechanicalReduction>80</mechanicalReduction><motorInertia>1.5e-4</motorInertia></actuator>
  </transmission>
  <transmission name="knee_b_tr">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="knee_b"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="knee_b_motor"><mechanicalReduction>80</mechanicalReduction><motorInertia>1.5e-4</motorInertia></actuator>
  </transmission>
</robot>
