# spindle's 3-RUS orientation mechanism (three R-U-S legs around a passive central spherical joint)
# as a robot of its own: one analytical module (n = 12, m = 3, p = 3, three loops). The spanning
# tree is the module URDF itself; see README.md.
# Spanning-tree URDF: rus3_wrist.urdf
submechanisms:
- name: rus3_wrist
  type: 3-RUS
  contextual_name: wrist_joint
  file_path: rus3_wrist.urdf
  jointnames_independent: [sphere_x, sphere_y, sphere_z]
  jointnames_spanningtree: [sphere_x, sphere_y, sphere_z, leg1_crank, leg1_u1, leg1_u2, leg2_crank,
                            leg2_u1, leg2_u2, leg3_crank, leg3_u1, leg3_u2]
  jointnames_active: [leg1_crank, leg2_crank, leg3_crank]
