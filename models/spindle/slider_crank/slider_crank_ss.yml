# spindle's 3D slider-crank with an SS pair on the rod (book §7.1.5): one analytical module
# (n = 5, m = p = 1, one loop). The ball at the crank pin is three revolutes ZYX (rod_b1, rod_b2,
# rod_spin, the last along the rod); the rod's spin about its own axis is idle and held at 0.
# Spanning-tree URDF: slider_crank_ss.urdf
submechanisms:
- name: slider_crank
  type: RSSP
  contextual_name: crank
  file_path: slider_crank_ss.urdf
  jointnames_independent: [crank]
  jointnames_spanningtree: [crank, rod_b1, rod_b2, rod_spin, slider]
  jointnames_active: [crank]
