# RH5v2 with a floating base: arc-opt-wbc's rh5v2_hybrid.yml (copied; only the module file paths
# are redirected to ../arc-opt-wbc/models/rh5v2/hyrodyn/) with HyRoDyn's free-flyer module (type
# 3T+3R, six joints not in the URDF: spindle adds one free-flyer joint at the root link, as
# HyRoDyn's floating-base files do), first. n/m/p = 67/26/20 (the fixed-base file: 61/20/20).
# Spanning-tree URDF: ../arc-opt-wbc/models/rh5v2/urdf/rh5v2_hybrid.urdf
submechanisms:
- contextual_name: free_flyer_joint
  jointnames_active: []
  jointnames_independent: [FreeFlyerX, FreeFlyerY, FreeFlyerZ, FreeFlyerRX, FreeFlyerRY, FreeFlyerRZ]
  jointnames_spanningtree: [FreeFlyerX, FreeFlyerY, FreeFlyerZ, FreeFlyerRX, FreeFlyerRY, FreeFlyerRZ]
  name: free_flyer_joint
  type: 3T+3R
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
  file_path: ../arc-opt-wbc/models/rh5v2/hyrodyn/left_wrist_mechanism.urdf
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
  type: 2SURRPR+1U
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
  file_path: ../arc-opt-wbc/models/rh5v2/hyrodyn/right_wrist_mechanism.urdf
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
  type: 2SURRPR+1U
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
