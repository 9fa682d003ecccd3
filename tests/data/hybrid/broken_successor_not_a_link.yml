# Broken on purpose (tests/hybrid/test_hybrid_errors.cpp), against lambda_on_yaw.urdf:
# The successor body of the cut joint is misspelled.
submechanisms:
- name: yaw_joint
  type: R
  jointnames_spanningtree: [yaw]
  jointnames_independent: [yaw]
  jointnames_active: [yaw]

- name: lambda
  type: NUMERICAL
  jointnames_spanningtree: [crank, cylinder, piston]
  jointnames_independent: [crank]
  jointnames_active: [piston]
  loop_constraints:
  - cut_joint: piston_end
    predecessor_body: rod_link
    successor_body: crank
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
