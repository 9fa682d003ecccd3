# The RH5 legs with a floating base (Table 18.1: n = 42, m = 18, p = 12, 8 loops), every parallel
# module closed numerically on the spanning tree ../arc-opt-wbc/models/rh5/urdf/rh5_legs_hybrid.urdf
# (no file_path), for comparison with ../arc-opt-wbc/models/rh5/hyrodyn/rh5_legs_hybrid.yml.
# Cut joints as in rh5_single_leg_numerical.yml: a revolute cut at each lambda piston end (the two
# translations normal to the passive axis, written out because the frames' rpy are rounded) and a
# universal cut at each ankle rod end (three translations and the rotation τ × rod), with the axes
# computed from this tree.
submechanisms:
- name: free_flyer_joint
  type: 3T+3R
  contextual_name: floating_root_joint
  jointnames_independent: [floating_base_trans_x, floating_base_trans_y, floating_base_trans_z, floating_base_rot_x, floating_base_rot_y, floating_base_rot_z]
  jointnames_spanningtree: [floating_base_trans_x, floating_base_trans_y, floating_base_trans_z, floating_base_rot_x, floating_base_rot_y, floating_base_rot_z]
  jointnames_active: []

- name: two_revolute_joints
  type: RR
  contextual_name: left_hip01_joint
  jointnames_independent: [LLHip1, LLHip2]
  jointnames_spanningtree: [LLHip1, LLHip2]
  jointnames_active: [LLHip1, LLHip2]

- name: lambda_mechanism
  type: NUMERICAL
  contextual_name: left_hip2_joint
  jointnames_independent: [LLHip3]
  jointnames_spanningtree: [LLHip3, LLHip3_B11, LLHip3_Act1]
  jointnames_active: [LLHip3_Act1]
  loop_constraints:
  - cut_joint: LLHip3_cut
    predecessor_body: LLHip3_Act1_Link
    successor_body: LLHip3_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 0.999999999973015, -7.34641020664359e-06]}

- name: lambda_mechanism
  type: NUMERICAL
  contextual_name: left_knee_joint
  jointnames_independent: [LLKnee]
  jointnames_spanningtree: [LLKnee, LLKnee_B11, LLKnee_Act1]
  jointnames_active: [LLKnee_Act1]
  loop_constraints:
  - cut_joint: LLKnee_cut
    predecessor_body: LLKnee_Act1_Link
    successor_body: LLKnee_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}

- name: rh5_ankle
  type: NUMERICAL
  contextual_name: left_ankle_joint
  jointnames_independent: [LLAnkleRoll, LLAnklePitch]
  jointnames_spanningtree: [LLAnkleRoll, LLAnklePitch, LLAnkle_E11, LLAnkle_E21, LLAnkle_B11, LLAnkle_B12,
                            LLAnkle_Act1, LLAnkle_B21, LLAnkle_B22, LLAnkle_Act2]
  jointnames_active: [LLAnkle_Act1, LLAnkle_Act2]
  loop_constraints:
  - cut_joint: LLAnkle_cut1
    predecessor_body: LLAnkle_Act1_Link
    successor_body: LLAnkle_E11_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
    - {name: loopR, axis: [-0.99995828927195, 0.00913343945718127, 0, 0, 0, 0]}
  - cut_joint: LLAnkle_cut2
    predecessor_body: LLAnkle_Act2_Link
    successor_body: LLAnkle_E21_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
    - {name: loopR, axis: [-0.999958599396539, -0.00909942266931018, 0, 0, 0, 0]}

- name: two_revolute_joints
  type: RR
  contextual_name: right_hip01_joint
  jointnames_independent: [LRHip1, LRHip2]
  jointnames_spanningtree: [LRHip1, LRHip2]
  jointnames_active: [LRHip1, LRHip2]

- name: lambda_mechanism
  type: NUMERICAL
  contextual_name: right_hip2_joint
  jointnames_independent: [LRHip3]
  jointnames_spanningtree: [LRHip3, LRHip3_B11, LRHip3_Act1]
  jointnames_active: [LRHip3_Act1]
  loop_constraints:
  - cut_joint: LRHip3_cut
    predecessor_body: LRHip3_Act1_Link
    successor_body: LRHip3_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 0.999999999973015, -7.34641020664359e-06]}

- name: lambda_mechanism
  type: NUMERICAL
  contextual_name: right_knee_joint
  jointnames_independent: [LRKnee]
  jointnames_spanningtree: [LRKnee, LRKnee_B11, LRKnee_Act1]
  jointnames_active: [LRKnee_Act1]
  loop_constraints:
  - cut_joint: LRKnee_cut
    predecessor_body: LRKnee_Act1_Link
    successor_body: LRKnee_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}

- name: rh5_ankle
  type: NUMERICAL
  contextual_name: right_ankle_joint
  jointnames_independent: [LRAnkleRoll, LRAnklePitch]
  jointnames_spanningtree: [LRAnkleRoll, LRAnklePitch, LRAnkle_E11, LRAnkle_E21, LRAnkle_B11, LRAnkle_B12,
                            LRAnkle_Act1, LRAnkle_B21, LRAnkle_B22, LRAnkle_Act2]
  jointnames_active: [LRAnkle_Act1, LRAnkle_Act2]
  loop_constraints:
  - cut_joint: LRAnkle_cut1
    predecessor_body: LRAnkle_Act1_Link
    successor_body: LRAnkle_E11_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
    - {name: loopR, axis: [-0.99995828927195, 0.00913343945718127, 0, 0, 0, 0]}
  - cut_joint: LRAnkle_cut2
    predecessor_body: LRAnkle_Act2_Link
    successor_body: LRAnkle_E21_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
    - {name: loopR, axis: [-0.999958599396539, -0.00909942266931018, 0, 0, 0, 0]}
