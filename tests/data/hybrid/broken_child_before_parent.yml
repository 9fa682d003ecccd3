# Broken on purpose (tests/hybrid/test_hybrid_errors.cpp), against lambda_on_yaw.urdf:
# The lambda module (whose joints hang from the yaw joint's child link) comes before the yaw module:
# the concatenated lists are not a spanning-tree numbering (parents before children).
submechanisms:
- name: lambda
  type: NUMERICAL
  jointnames_spanningtree: [crank, cylinder, piston]
  jointnames_independent: [crank]
  jointnames_active: [piston]
  loop_constraints:
  - cut_joint: piston_end
    predecessor_body: rod_link
    successor_body: crank_link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}

- name: yaw_joint
  type: R
  jointnames_spanningtree: [yaw]
  jointnames_independent: [yaw]
  jointnames_active: [yaw]
