submechanisms:
  - name: two_revolute_joints
    type: RR
    contextual_name: left_hip01_joint
    jointnames_spanningtree: [Hip1, Hip2]
    jointnames_independent: [Hip1, Hip2]
    jointnames_active: [Hip1, Hip2]
  - name: knee
    type: RR
    contextual_name: left_knee_joint
    jointnames_spanningtree: [Hip2, Knee]
    jointnames_independent: [Hip2, Knee]
    jointnames_active: [Hip2, Knee]
