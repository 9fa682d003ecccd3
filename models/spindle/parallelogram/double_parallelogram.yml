# A planar double parallelogram (models/spindle/parallelogram/README.md): two four-bar loops in
# series driven by one actuated crank (m = p = 1, n = 5, two loops), closed analytically.
# Loop 1: base, upper_arm (crank 'shoulder'), elbow_plate (coupler joint 'elbow'), rod (rocker
# 'shoulder_rod'), closing at rod_tip = plate_lower. Loop 2: ground upper_arm, input 'elbow',
# forearm_bar (coupler 'plate_pivot'), short_rod (rocker 'arm_pivot'), closing at
# short_rod_tip = forearm_bar_tip.
submechanisms:
- name: "double_parallelogram"
  type: PARALLELOGRAMCHAIN
  contextual_name: "shoulder"
  file_path: "double_parallelogram.urdf"
  jointnames_independent: ["shoulder"]
  jointnames_spanningtree: ["shoulder", "shoulder_rod", "elbow", "arm_pivot", "plate_pivot"]
  jointnames_active: ["shoulder"]
