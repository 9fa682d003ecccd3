# spindle's 6-UPS Stewart-Gough platform (book §2.1 and ch. 14: RECUPERA's torso is a 6-UPS) as a
# robot of its own: one analytical module (n = 24, m = 6, p = 6, six loops). The spanning tree is
# the module URDF itself; see README.md for the tree and the dimensions.
# Spanning-tree URDF: stewart_6ups.urdf
submechanisms:
- name: stewart_platform
  type: 6-UPS
  contextual_name: torso_joint
  file_path: stewart_6ups.urdf
  jointnames_independent: [platform_x, platform_y, platform_z, platform_roll, platform_pitch,
                           platform_yaw]
  jointnames_spanningtree: [platform_x, platform_y, platform_z, platform_roll, platform_pitch,
                            platform_yaw, leg1_u1, leg1_u2, leg1_act, leg2_u1, leg2_u2, leg2_act,
                            leg3_u1, leg3_u2, leg3_act, leg4_u1, leg4_u2, leg4_act, leg5_u1,
                            leg5_u2, leg5_act, leg6_u1, leg6_u2, leg6_act]
  jointnames_active: [leg1_act, leg2_act, leg3_act, leg4_act, leg5_act, leg6_act]
