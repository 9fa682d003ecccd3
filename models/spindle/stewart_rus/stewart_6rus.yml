# spindle's 6-RUS Stewart-Gough platform (book §2.1: CHARLIE's spine and neck are 6-RUS) as a robot
# of its own: one analytical module (n = 24, m = 6, p = 6, six loops). The spanning tree is the
# module URDF itself; see README.md.
# Spanning-tree URDF: stewart_6rus.urdf
submechanisms:
- name: stewart_platform_rus
  type: 6-RUS
  contextual_name: spine_joint
  file_path: stewart_6rus.urdf
  jointnames_independent: [platform_x, platform_y, platform_z, platform_roll, platform_pitch,
                           platform_yaw]
  jointnames_spanningtree: [platform_x, platform_y, platform_z, platform_roll, platform_pitch,
                            platform_yaw, leg1_crank, leg1_u1, leg1_u2, leg2_crank, leg2_u1,
                            leg2_u2, leg3_crank, leg3_u1, leg3_u2, leg4_crank, leg4_u1, leg4_u2,
                            leg5_crank, leg5_u1, leg5_u2, leg6_crank, leg6_u1, leg6_u2]
  jointnames_active: [leg1_crank, leg2_crank, leg3_crank, leg4_crank, leg5_crank, leg6_crank]
