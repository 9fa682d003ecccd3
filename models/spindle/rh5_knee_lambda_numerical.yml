# The NUMERICAL twin of rh5_knee_lambda.yml: the RH5 knee lambda mechanism closed by Newton's
# method on a revolute cut at the piston end (in-plane translations TX, TY; as in
# rh5_single_leg_numerical.yml), for comparing the analytical 1-RRPR with the numerical closure
# (bench/bench_modules.cpp).
# Spanning-tree URDF: ../arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf
submechanisms:
- name: "lambda_mechanism"
  type: NUMERICAL
  contextual_name: "knee"
  file_path: "../arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf"
  jointnames_independent: ["LLKnee"]
  jointnames_spanningtree: ["LLKnee", "LLKnee_B11", "LLKnee_Act1"]
  jointnames_active: ["LLKnee_Act1"]
  loop_constraints:
  - cut_joint: LLKnee_cut
    predecessor_body: LLKnee_Act1_Link
    successor_body: LLKnee_Link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
