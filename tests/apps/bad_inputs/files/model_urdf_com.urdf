<?xml version="1.0"?>
<!-- A planar five-link biped written by rcbf (docs/model.md "URDF"): links along their lines (torso +z,
     legs -z), joints about 0 1 0 whose angles are the model's coordinates q31 q32 (hips), q41 q42 (knees). -->
<robot name="rabbit">
  <!-- rcbf's gravity (m/s^2 along -z); other URDF tools ignore it -->
  <gravity value="9.81"/>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="1.33" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="torso_top"/>
  <joint name="torso_top_frame" type="fixed">
    <origin xyz="0 0 0.63" rpy="0 0 0"/>
    <parent link="torso"/>
    <child link="torso_top"/>
  </joint>
  <link name="femur_1">
    <inertial>
      <origin xyz="0.03 0 -0.11" rpy="0 0 0"/>
      <mass value="6.8"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.47" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="hip_1" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="torso"/>
    <child link="femur_1"/>
  </joint>
  <link name="tibia_1">
    <inertial>
      <origin xyz="0 0 -0.24" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="knee_1" type="continuous">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="femur_1"/>
    <child link="tibia_1"/>
  </joint>
  <link name="foot_1"/>
  <joint name="foot_1_frame" type="fixed">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <parent link="tibia_1"/>
    <child link="foot_1"/>
  </joint>
  <link name="femur_2">
    <inertial>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <mass value="6.8"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.47" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="hip_2" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="torso"/>
    <child link="femur_2"/>
  </joint>
  <link name="tibia_2">
    <inertial>
      <origin xyz="0 0 -0.24" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="knee_2" type="continuous">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="femur_2"/>
    <child link="tibia_2"/>
  </joint>
  <link name="foot_2"/>
  <joint name="foot_2_frame" type="fixed">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <parent link="tibia_2"/>
    <child link="foot_2"/>
  </joint>
  <transmission name="hip_1_transmission" type="SimpleTransmission">
    <joint name="hip_1"/>
    <actuator name="hip_1_motor"/>
    <mechanicalReduction>50</mechanicalReduction>
    <motorInertia>0.000332</motorInertia>
  </transmission>
  <transmission name="hip_2_transmission" type="SimpleTransmission">
    <joint name="hip_2"/>
    <actuator name="hip_2_motor"/>
    <mechanicalReduction>50</mechanicalReduction>
    <motorInertia>0.000332</motorInertia>
  </transmission>
  <transmission name="knee_1_transmission" type="SimpleTransmission">
    <joint name="knee_1"/>
    <actuator name="knee_1_motor"/>
    <mechanicalReduction>50</mechanicalReduction>
    <motorInertia>0.000332</motorInertia>
  </transmission>
  <transmission name="knee_2_transmission" type="SimpleTransmission">
    <joint name="knee_2"/>
    <actuator name="knee_2_motor"/>
    <mechanicalReduction>50</mechanicalReduction>
    <motorInertia>0.000332</motorInertia>
  </transmission>
</robot>
