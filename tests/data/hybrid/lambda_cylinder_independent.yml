# lambda_on_yaw.yml with the cylinder angle as the independent joint: unlike the crank angle it has a
# bounded range (the line from the cylinder pivot must meet the crank circle: about +-19.5 deg
# around the direction to the crank pivot), so large angles have no assembly.
submechanisms:
- name: yaw_joint
  type: R
  jointnames_spanningtree: [yaw]
  jointnames_independent: [yaw]
  jointnames_active: [yaw]

- name: lambda
  type: NUMERICAL
  jointnames_spanningtree: [crank, cylinder, piston]
  jointnames_independent: [cylinder]
  jointnames_active: [piston]
  loop_constraints:
  - cut_joint: piston_end
    predecessor_body: rod_link
    successor_body: crank_link
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
