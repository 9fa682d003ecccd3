# Broken on purpose (tests/hybrid/test_hybrid_errors.cpp), against lambda_on_yaw.urdf:
# An unknown module type (with a file_path, so the file itself is well-formed).
submechanisms:
- name: yaw_joint
  type: R
  jointnames_spanningtree: [yaw]
  jointnames_independent: [yaw]
  jointnames_active: [yaw]

- name: lambda
  type: lambda_mechanism
  file_path: lambda_on_yaw.urdf
  jointnames_spanningtree: [crank, cylinder, piston]
  jointnames_independent: [crank]
  jointnames_active: [piston]
