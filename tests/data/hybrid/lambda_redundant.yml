# lambda_on_yaw with both the piston and the cylinder angle actuated: p = 2 > m = 1, stated.
submechanisms:
- name: yaw_joint
  type: R
  jointnames_spanningtree: [yaw]
  jointnames_independent: [yaw]
  jointnames_active: [yaw]

- name: lambda
  type: NUMERICAL
  redundant_actuation: true
  jointnames_spanningtree: [crank, cylinder, piston]
  jointnames_independent: [crank]
  jointnames_active: [cylinder, piston]
  loop_constraints:
  - cut_joint: piston_end
    predecessor_body: rod_link
    successor_body: crank_link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
