# The RH5 knee alone: one 1-RRPR lambda mechanism (book §7.1.4; n = 3, m = 1, p = 1, one loop),
# the smallest closed-loop model, for tests of the bindings and the report. The spanning tree is
# the knee's own module URDF; its link masses are those of the RH5 knee.
# Spanning-tree URDF: ../arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf
submechanisms:
- name: "lambda_mechanism"
  type: "rrPr"
  contextual_name: "knee"
  file_path: "../arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf"
  jointnames_independent: ["LLKnee"]
  jointnames_spanningtree: ["LLKnee", "LLKnee_B11", "LLKnee_Act1"]
  jointnames_active: ["LLKnee_Act1"]
