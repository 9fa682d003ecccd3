# spindle's 3D slider-crank with an SU pair on the rod (book §7.1.5) as a robot of its own: one
# analytical module (n = 4, m = p = 1, one loop). The spanning tree is the module URDF itself:
# crank (actuated, independent) → U at the crank pin (rod_b1, rod_b2) → rod; ground → slider.
# Spanning-tree URDF: slider_crank_su.urdf
submechanisms:
- name: slider_crank
  type: 3D-SLIDER-CRANK
  contextual_name: crank
  file_path: slider_crank_su.urdf
  jointnames_independent: [crank]
  jointnames_spanningtree: [crank, rod_b1, rod_b2, slider]
  jointnames_active: [crank]
