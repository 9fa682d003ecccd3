submechanisms:
  - name: two_revolute_joints
    type: RR
    contextual_name: left_hip01_joint
    jointnames_spanningtree: [Hip1, Hip2]
    jointnames_independent: [Hip1, Hip2]
    jointnames_actve: [Hip1, Hip2]
