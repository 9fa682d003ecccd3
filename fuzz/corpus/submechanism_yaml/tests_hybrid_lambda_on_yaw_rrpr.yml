# lambda_on_yaw.yml with the lambda closed analytically (type rrPr, parameters read from
# lambda_on_yaw.urdf itself).
submechanisms:
- name: yaw_joint
  type: R
  jointnames_spanningtree: [yaw]
  jointnames_independent: [yaw]
  jointnames_active: [yaw]

- name: lambda
  type: rrPr
  file_path: lambda_on_yaw.urdf
  jointnames_spanningtree: [crank, cylinder, piston]
  jointnames_independent: [crank]
  jointnames_active: [piston]
