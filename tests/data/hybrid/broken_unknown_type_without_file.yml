# Broken on purpose (tests/hybrid/test_hybrid_errors.cpp), against lambda_on_yaw.urdf:
# An unknown module type without a file_path.
submechanisms:
- name: yaw_joint
  type: R
  jointnames_spanningtree: [yaw]
  jointnames_independent: [yaw]
  jointnames_active: [yaw]

- name: lambda
  type: lambda_mechanism
  jointnames_spanningtree: [crank, cylinder, piston]
  jointnames_independent: [crank]
  jointnames_active: [piston]
