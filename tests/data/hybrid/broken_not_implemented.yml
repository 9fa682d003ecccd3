# Broken on purpose (tests/hybrid/test_hybrid_errors.cpp), against lambda_on_yaw.urdf:
# A known type (PARALLELOGRAMCHAIN) on a mechanism it does not describe: its active joint is not
# the independent crank. (Until PARALLELOGRAMCHAIN was implemented this file tested the
# "not implemented" error; no unimplemented type is left.)
submechanisms:
- name: yaw_joint
  type: R
  jointnames_spanningtree: [yaw]
  jointnames_independent: [yaw]
  jointnames_active: [yaw]

- name: lambda
  type: PARALLELOGRAMCHAIN
  file_path: lambda_on_yaw.urdf
  jointnames_spanningtree: [crank, cylinder, piston]
  jointnames_independent: [crank]
  jointnames_active: [piston]
