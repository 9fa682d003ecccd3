# The ACTIVE ANKLE 3-R[2-SS] = 3[R2[SS]] (book ch. 5; RECUPERA's ankle and hip): one analytical
# module (n = 21, m = p = 3, 5 independent loops). y = u = the three crank angles.
# Spanning-tree URDF: active_ankle.urdf (see README.md)
submechanisms:
- name: "active_ankle"
  type: "3-R[2-SS]"
  contextual_name: "ankle_joint"
  file_path: "active_ankle.urdf"
  jointnames_independent: [crank_x, crank_y, crank_z]
  jointnames_spanningtree: [crank_x, crank_y, crank_z, ee_tx, ee_ty, ee_tz, ee_rx, ee_ry, ee_rz, rod1_u1, rod1_u2, rod2_u1, rod2_u2, rod3_u1, rod3_u2, rod4_u1, rod4_u2, rod5_u1, rod5_u2, rod6_u1, rod6_u2]
  jointnames_active: [crank_x, crank_y, crank_z]
