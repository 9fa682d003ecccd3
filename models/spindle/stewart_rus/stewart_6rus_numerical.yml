# The NUMERICAL twin of stewart_6rus.yml: a spherical cut joint at each rod end (link
# leg<i>_rod_end, fixed to the rod), three translation constraints per leg.
# Spanning-tree URDF: stewart_6rus.urdf
submechanisms:
- name: stewart_platform_rus
  type: NUMERICAL
  contextual_name: spine_joint
  file_path: stewart_6rus.urdf
  jointnames_independent: [platform_x, platform_y, platform_z, platform_roll, platform_pitch,
                           platform_yaw]
  jointnames_spanningtree: [platform_x, platform_y, platform_z, platform_roll, platform_pitch,
                            platform_yaw, leg1_crank, leg1_u1, leg1_u2, leg2_crank, leg2_u1,
                            leg2_u2, leg3_crank, leg3_u1, leg3_u2, leg4_crank, leg4_u1, leg4_u2,
                            leg5_crank, leg5_u1, leg5_u2, leg6_crank, leg6_u1, leg6_u2]
  jointnames_active: [leg1_crank, leg2_crank, leg3_crank, leg4_crank, leg5_crank, leg6_crank]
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
  - cut_joint: leg4_rod_end_cut
    predecessor_body: leg4_rod_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: leg5_rod_end_cut
    predecessor_body: leg5_rod_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: leg6_rod_end_cut
    predecessor_body: leg6_rod_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
