# The NUMERICAL twin of slider_crank_su.yml: the same module closed numerically from its cut
# joint, a spherical joint between the slider (the cut frame is the slider link's frame, whose
# origin is the ball centre) and the rod: three translation constraints.
# Spanning-tree URDF: slider_crank_su.urdf
submechanisms:
- name: slider_crank
  type: NUMERICAL
  contextual_name: crank
  file_path: slider_crank_su.urdf
  jointnames_independent: [crank]
  jointnames_spanningtree: [crank, rod_b1, rod_b2, slider]
  jointnames_active: [crank]
  loop_constraints:
  - cut_joint: slider_ball
    predecessor_body: slider_link
    successor_body: rod_link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
