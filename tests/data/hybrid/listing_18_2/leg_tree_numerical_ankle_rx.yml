# Book Listing 18.2 (tests/hybrid/test_listing_18_2.cpp): every loop of the RH5 leg
# (../../../../models/dfki-hyrodyn/robot/leg/urdf/leg.urdf) closed numerically on the spanning tree,
# the lambdas cut as revolute joints with the two in-plane translations, and each ankle rod cut as a
# universal joint whose constrained rotation is the x axis of the rod's (predecessor's) frame. That
# axis is 0.55 deg off the one the rod-end revolute joint implies (tau x rod, as in
# ../../../../models/spindle/rh5_leg_tree_numerical.yml); the ankle forces show how much that matters.
submechanisms:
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
    - {name: loopTY, axis: [0, 0, 0, 0, 0.999999999996479, -2.65358979335273e-06]}  # ⊥ LLHip3_B11's axis (the frame's rpy is rounded)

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
    - {name: loopRX, axis: [1, 0, 0, 0, 0, 0]}
  - cut_joint: LLAnkle_cut2
    predecessor_body: LLAnkle_Act2_Link
    successor_body: LLAnkle_E21_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
    - {name: loopRX, axis: [1, 0, 0, 0, 0, 0]}
