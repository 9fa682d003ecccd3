# The NUMERICAL twin of rus3_wrist.yml: a spherical cut joint at each rod end (link
# leg<i>_rod_end, fixed to the rod), three translation constraints per leg.
# Spanning-tree URDF: rus3_wrist.urdf
submechanisms:
- name: rus3_wrist
  type: NUMERICAL
  contextual_name: wrist_joint
  file_path: rus3_wrist.urdf
  jointnames_independent: [sphere_x, sphere_y, sphere_z]
  jointnames_spanningtree: [sphere_x, sphere_y, sphere_z, leg1_crank, leg1_u1, leg1_u2, leg2_crank,
                            leg2_u1, leg2_u2, leg3_crank, leg3_u1, leg3_u2]
  jointnames_active: [leg1_crank, leg2_crank, leg3_crank]
  loop_constraints:
  - cut_joint: leg1_rod_end_cut
    predecessor_body: leg1_rod_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: leg2_rod_end_cut
    predecessor_body: leg2_rod_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: leg3_rod_end_cut
    predecessor_body: leg3_rod_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
