# The DFKI RH5 leg (book Example 7.5, Table 18.1: n = 18, m = 6, p = 6, 4 loops) with every
# parallel module closed numerically from its cut joints, for comparison with the analytical
# modules of ../arc-opt-wbc/models/rh5/hyrodyn/rh5_single_leg_hybrid.yml. Same joints, same module
# URDFs. Cut joints (as in HyRoDyn, the cut frame is the predecessor body's frame):
#  - lambda modules (Hip3, Knee): a revolute cut at the piston end; in-plane translations TX, TY.
#  - ankle: a universal cut at each rod end: three translations and one rotation. The universal
#    joint's axes are the rod (fixed in the rod) and the tangent τ of the rod end's circle about the
#    foot-side revolute joint, made orthogonal to the rod (fixed in that link); the constrained
#    rotation is τ × rod in the rod's frame, computed from LLAnkle.urdf (0.55° from the frame's x).
# Spanning-tree URDF: ../arc-opt-wbc/models/rh5/urdf/rh5_single_leg_hybrid.urdf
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
  file_path: ../arc-opt-wbc/models/rh5/hyrodyn/LLHip3.urdf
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
  file_path: ../arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf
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
  file_path: ../arc-opt-wbc/models/rh5/hyrodyn/LLAnkle.urdf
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
    - {name: loopR, axis: [-0.999954050001538, 0.00958633848360132, 0, 0, 0, 0]}
  - cut_joint: LLAnkle_cut2
    predecessor_body: LLAnkle_Act2_Link
    successor_body: LLAnkle_E21_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
    - {name: loopR, axis: [-0.999959997529323, -0.00894445868439645, 0, 0, 0, 0]}
