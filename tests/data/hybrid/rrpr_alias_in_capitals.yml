# For tests/hybrid/test_hybrid_errors.cpp, against lambda_on_yaw.urdf:
# type RRPR, the book's name of the lambda mechanism (an alias of rrPr / 1-RRPR), spelled in capitals.
submechanisms:
- name: yaw_joint
  type: R
  jointnames_spanningtree: [yaw]
  jointnames_independent: [yaw]
  jointnames_active: [yaw]

- name: lambda
  type: RRPR
  file_path: lambda_on_yaw.urdf
  jointnames_spanningtree: [crank, cylinder, piston]
  jointnames_independent: [crank]
  jointnames_active: [piston]
