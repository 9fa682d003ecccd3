# The NUMERICAL twin of stewart_6ups.yml: the same module closed numerically from its cut joints.
# Each leg's rod end (origin of leg<i>_rod) is pinned to the platform by a spherical cut joint:
# three translation constraints per leg (the cut frame is the predecessor body's frame).
# Spanning-tree URDF: stewart_6ups.urdf
submechanisms:
- name: stewart_platform
  type: NUMERICAL
  contextual_name: torso_joint
  file_path: stewart_6ups.urdf
  jointnames_independent: [platform_x, platform_y, platform_z, platform_roll, platform_pitch,
                           platform_yaw]
  jointnames_spanningtree: [platform_x, platform_y, platform_z, platform_roll, platform_pitch,
                            platform_yaw, leg1_u1, leg1_u2, leg1_act, leg2_u1, leg2_u2, leg2_act,
                            leg3_u1, leg3_u2, leg3_act, leg4_u1, leg4_u2, leg4_act, leg5_u1,
                            leg5_u2, leg5_act, leg6_u1, leg6_u2, leg6_act]
  jointnames_active: [leg1_act, leg2_act, leg3_act, leg4_act, leg5_act, leg6_act]
  loop_constraints:
  - cut_joint: leg1_rod_end
    predecessor_body: leg1_rod
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: leg2_rod_end
    predecessor_body: leg2_rod
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: leg3_rod_end
    predecessor_body: leg3_rod
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: leg4_rod_end
    predecessor_body: leg4_rod
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: leg5_rod_end
    predecessor_body: leg5_rod
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: leg6_rod_end
    predecessor_body: leg6_rod
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
