# RH5v2 with both wrists closed numerically: arc-opt-wbc's rh5v2_hybrid.yml (copied; module file
# paths redirected to ../arc-opt-wbc/models/rh5v2/hyrodyn/) with the two 2SURRPR+1U wrists as
# type NUMERICAL, closed on the spanning tree itself (no file_path: the published
# right_wrist_mechanism.urdf is a mirrored layout of the tree's right wrist). Cut joints per side
# (the cut frame is the predecessor's; derived from the tree at q = 0, as
# spindle::surrpr2u1NumericalSpec does):
#  - rod end (Act link -> crank link): a revolute about the crank axis; the two translations normal
#    to it are constrained;
#  - coupler end (BX2 link -> crank link): with the rod-end U (BX0, BX2) a spherical joint; a
#    revolute about the axis normal to both U axes (the rod), i.e. three translations and the
#    rotations about the two U axes constrained.
# Numerical twin of rh5v2_hybrid.yml; spanning-tree URDF: ../arc-opt-wbc/models/rh5v2/urdf/rh5v2_hybrid.urdf
submechanisms:
- contextual_name: torso_joint
  file_path: ../arc-opt-wbc/models/rh5v2/hyrodyn/Body.urdf
  jointnames:
  - BodyRoot
  - Connector_Body/Leg_left
  - Connector_Body/Leg_right
  - IMU_Body
  - platform
  - BodyPitch
  - BodyRoll
  - BodyBL1
  - BodyBL2
  - BodyActL
  - BodyBR1
  - BodyBR2
  - BodyActR
  jointnames_active:
  - BodyActL
  - BodyActR
  jointnames_independent:
  - BodyPitch
  - BodyRoll
  jointnames_spanningtree:
  - BodyPitch
  - BodyRoll
  - BodyBL1
  - BodyBL2
  - BodyActL
  - BodyBR1
  - BodyBR2
  - BodyActR
  name: rh5_torso
  type: 2SPU+1U
- contextual_name: torso_yaw_joint
  jointnames:
  - BodyYaw
  - Connector_Body/Torso
  - Connector_Torso/Backpack
  - IMU_Torso
  - Structure_Sensor
  jointnames_active:
  - BodyYaw
  jointnames_independent:
  - BodyYaw
  jointnames_spanningtree:
  - BodyYaw
  name: rh5_torso_yaw
  type: R
- contextual_name: left_shoulder_joint
  jointnames:
  - ALBase
  - ALShoulder1
  - ALShoulder2
  - ALShoulder3
  jointnames_active:
  - ALShoulder1
  - ALShoulder2
  - ALShoulder3
  jointnames_independent:
  - ALShoulder1
  - ALShoulder2
  - ALShoulder3
  jointnames_spanningtree:
  - ALShoulder1
  - ALShoulder2
  - ALShoulder3
  name: shoulder_mechanism
  type: 3R
- contextual_name: left_elbow_joint
  file_path: ../arc-opt-wbc/models/rh5v2/hyrodyn/ALElbow.urdf
  jointnames:
  - ALElbow
  - ALElbowB11
  - ALElbowAct
  jointnames_active:
  - ALElbowAct
  jointnames_independent:
  - ALElbow
  jointnames_spanningtree:
  - ALElbow
  - ALElbowB11
  - ALElbowAct
  name: lambda_mechanism
  type: rrPr
- contextual_name: left_wrist_roll_joint
  jointnames:
  - ALWristRoll
  - ALWristRoot
  jointnames_active:
  - ALWristRoll
  jointnames_independent:
  - ALWristRoll
  jointnames_spanningtree:
  - ALWristRoll
  name: wrist_roll_mechanism
  type: R
- contextual_name: left_wrist_joint
  jointnames:
  - ALWristPitch
  - ALWristYaw
  - ALWristFT
  - ALWristBL4
  - ALWristBL3
  - ALWristBL0
  - ALWristBL2
  - ALWristBR4
  - ALWristBR3
  - ALWristBR0
  - ALWristBR2
  - ALWristAL1
  - ALWristActL
  - ALWristAR1
  - ALWristActR
  - ALWristBL1
  - ALWristBR1
  - ALWristBase
  - GLBase
  jointnames_active:
  - ALWristActL
  - ALWristActR
  jointnames_independent:
  - ALWristPitch
  - ALWristYaw
  jointnames_spanningtree:
  - ALWristPitch
  - ALWristYaw
  - ALWristBL4
  - ALWristBL3
  - ALWristBL0
  - ALWristBL2
  - ALWristBR4
  - ALWristBR3
  - ALWristBR0
  - ALWristBR2
  - ALWristAL1
  - ALWristActL
  - ALWristAR1
  - ALWristActR
  - ALWristBL1
  - ALWristBR1
  name: rh5v2_wrist
  type: NUMERICAL
  loop_constraints:
  - cut_joint: ALWristActL_rod_end
    predecessor_body: ALWristActL_Link
    successor_body: ALWristBL1_Link
    constraint_axes:
    - {name: "in-plane translation", axis: [0, 0, 0, 0, 0, 1]}
    - {name: "in-plane translation", axis: [0, 0, 0, 0, -1, 0]}
  - cut_joint: ALWristBL2_crank
    predecessor_body: ALWristBL2_Link
    successor_body: ALWristBL1_Link
    constraint_axes:
    - {name: "translation x", axis: [0, 0, 0, 1, 0, 0]}
    - {name: "translation y", axis: [0, 0, 0, 0, 1, 0]}
    - {name: "translation z", axis: [0, 0, 0, 0, 0, 1]}
    - {name: "rotation about the rod-end U's first axis", axis: [1, 0, 0, 0, 0, 0]}
    - {name: "rotation about the rod-end U's second axis", axis: [0, 1, 0, 0, 0, 0]}
  - cut_joint: ALWristActR_rod_end
    predecessor_body: ALWristActR_Link
    successor_body: ALWristBR1_Link
    constraint_axes:
    - {name: "in-plane translation", axis: [0, 0, 0, 0, 0, 1]}
    - {name: "in-plane translation", axis: [0, 0, 0, 0, -1, 0]}
  - cut_joint: ALWristBR2_crank
    predecessor_body: ALWristBR2_Link
    successor_body: ALWristBR1_Link
    constraint_axes:
    - {name: "translation x", axis: [0, 0, 0, 1, 0, 0]}
    - {name: "translation y", axis: [0, 0, 0, 0, 1, 0]}
    - {name: "translation z", axis: [0, 0, 0, 0, 0, 1]}
    - {name: "rotation about the rod-end U's first axis", axis: [1, 0, 0, 0, 0, 0]}
    - {name: "rotation about the rod-end U's second axis", axis: [0, 1, 0, 0, 0, 0]}
- contextual_name: right_shoulder_joint
  jointnames:
  - ARBase
  - ARShoulder1
  - ARShoulder2
  - ARShoulder3
  jointnames_active:
  - ARShoulder1
  - ARShoulder2
  - ARShoulder3
  jointnames_independent:
  - ARShoulder1
  - ARShoulder2
  - ARShoulder3
  jointnames_spanningtree:
  - ARShoulder1
  - ARShoulder2
  - ARShoulder3
  name: shoulder_mechanism
  type: 3R
- contextual_name: right_elbow_joint
  file_path: ../arc-opt-wbc/models/rh5v2/hyrodyn/ARElbow.urdf
  jointnames:
  - ARElbow
  - ARElbowB11
  - ARElbowAct
  jointnames_active:
  - ARElbowAct
  jointnames_independent:
  - ARElbow
  jointnames_spanningtree:
  - ARElbow
  - ARElbowB11
  - ARElbowAct
  name: lambda_mechanism
  type: rrPr
- contextual_name: right_wrist_roll_joint
  jointnames:
  - ARWristRoll
  - ARWristRoot
  jointnames_active:
  - ARWristRoll
  jointnames_independent:
  - ARWristRoll
  jointnames_spanningtree:
  - ARWristRoll
  name: wrist_roll_mechanism
  type: R
- contextual_name: right_wrist_joint
  jointnames:
  - ARWristPitch
  - ARWristYaw
  - ARWristFT
  - ARWristBL4
  - ARWristBL3
  - ARWristBL0
  - ARWristBL2
  - ARWristBR4
  - ARWristBR3
  - ARWristBR0
  - ARWristBR2
  - ARWristAL1
  - ARWristActL
  - ARWristAR1
  - ARWristActR
  - ARWristBL1
  - ARWristBR1
  - ARWristBase
  - GRBase
  jointnames_active:
  - ARWristActL
  - ARWristActR
  jointnames_independent:
  - ARWristPitch
  - ARWristYaw
  jointnames_spanningtree:
  - ARWristPitch
  - ARWristYaw
  - ARWristBL4
  - ARWristBL3
  - ARWristBL0
  - ARWristBL2
  - ARWristBR4
  - ARWristBR3
  - ARWristBR0
  - ARWristBR2
  - ARWristAL1
  - ARWristActL
  - ARWristAR1
  - ARWristActR
  - ARWristBL1
  - ARWristBR1
  name: rh5v2_wrist
  type: NUMERICAL
  loop_constraints:
  - cut_joint: ARWristActL_rod_end
    predecessor_body: ARWristActL_Link
    successor_body: ARWristBL1_Link
    constraint_axes:
    - {name: "in-plane translation", axis: [0, 0, 0, -3.4641020653509046e-07, 0, -0.99999999999994]}
    - {name: "in-plane translation", axis: [0, 0, 0, -1.272103878609267e-12, -1, 0]}
  - cut_joint: ARWristBL2_crank
    predecessor_body: ARWristBL2_Link
    successor_body: ARWristBL1_Link
    constraint_axes:
    - {name: "translation x", axis: [0, 0, 0, 1, 0, 0]}
    - {name: "translation y", axis: [0, 0, 0, 0, 1, 0]}
    - {name: "translation z", axis: [0, 0, 0, 0, 0, 1]}
    - {name: "rotation about the rod-end U's first axis", axis: [-1, 0, 0, 0, 0, 0]}
    - {name: "rotation about the rod-end U's second axis", axis: [0, 1, 0, 0, 0, 0]}
  - cut_joint: ARWristActR_rod_end
    predecessor_body: ARWristActR_Link
    successor_body: ARWristBR1_Link
    constraint_axes:
    - {name: "in-plane translation", axis: [0, 0, 0, -3.4641020653509046e-07, 0, -0.99999999999994]}
    - {name: "in-plane translation", axis: [0, 0, 0, -1.272103878609267e-12, -1, 0]}
  - cut_joint: ARWristBR2_crank
    predecessor_body: ARWristBR2_Link
    successor_body: ARWristBR1_Link
    constraint_axes:
    - {name: "translation x", axis: [0, 0, 0, 1, 0, 0]}
    - {name: "translation y", axis: [0, 0, 0, 0, 1, 0]}
    - {name: "translation z", axis: [0, 0, 0, 0, 0, 1]}
    - {name: "rotation about the rod-end U's first axis", axis: [-1, 0, 0, 0, 0, 0]}
    - {name: "rotation about the rod-end U's second axis", axis: [0, 1, 0, 0, 0, 0]}
- contextual_name: head_joints
  file_path: ../arc-opt-wbc/models/rh5v2/hyrodyn/Head.urdf
  jointnames:
  - HeadBase
  - HeadActC
  - HeadActL
  - HeadActR
  - HeadPitch
  - HeadRoll
  - HeadYaw
  - Stereo_Camera_Head
  jointnames_active:
  - HeadActL
  - HeadActR
  - HeadActC
  jointnames_independent:
  - HeadPitch
  - HeadRoll
  - HeadYaw
  jointnames_spanningtree:
  - HeadActC
  - HeadActL
  - HeadActR
  - HeadPitch
  - HeadRoll
  - HeadYaw
  name: three_revolute_joints
  type: TRANSMISSION
