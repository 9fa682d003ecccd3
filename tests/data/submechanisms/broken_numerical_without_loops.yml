submechanisms:
  - name: lambda_mechanism
    type: NUMERICAL
    contextual_name: left_elbow_joint
    file_path: ALElbow.urdf
    jointnames_spanningtree: [ALElbow, ALElbowB11, ALElbowAct]
    jointnames_independent: [ALElbow]
    jointnames_active: [ALElbowAct]
