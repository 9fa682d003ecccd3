submechanisms:
  - name: two_revolute_joints
    contextual_name: left_hip01_joint
    jointnames_spanningtree: [Hip1, Hip2]
    jointnames_independent: [Hip1, Hip2]
    jointnames_active: [Hip1, Hip2]
