submechanisms:
  - name: two_revolute_joints
    type: RR
    contextual_name: left_hip01_joint
    jointnames_spanningtree: [Hip1, Hip2]
    jointnames_independent: [Hip1, Hip2]
    jointnames_active: [Hip1, Hip2]
  - name: free_flyer_joint
    type: "3T+3R"
    contextual_name: floating_root_joint
    jointnames_spanningtree: [X, Y, Z, RX, RY, RZ]
    jointnames_independent: [X, Y, Z, RX, RY, RZ]
    jointnames_active: []
