# The NUMERICAL twin of double_parallelogram.yml: each four-bar cut at its closing revolute joint
# (the tip links of double_parallelogram.urdf), the two in-plane translations (x, z) constrained,
# closed by Newton's method; for the tests and bench/bench_parallelogram.cpp.
submechanisms:
- name: "double_parallelogram"
  type: NUMERICAL
  contextual_name: "shoulder"
  file_path: "double_parallelogram.urdf"
  jointnames_independent: ["shoulder"]
  jointnames_spanningtree: ["shoulder", "shoulder_rod", "elbow", "arm_pivot", "plate_pivot"]
  jointnames_active: ["shoulder"]
  loop_constraints:
  - cut_joint: shoulder_loop_cut
    predecessor_body: rod_tip
    successor_body: plate_lower
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: elbow_loop_cut
    predecessor_body: short_rod_tip
    successor_body: forearm_bar_tip
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
