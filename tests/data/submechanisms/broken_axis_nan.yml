submechanisms:
  - name: lambda_mechanism
    type: NUMERICAL
    contextual_name: left_elbow_joint
    file_path: ALElbow.urdf
    jointnames_spanningtree: [ALElbow, ALElbowB11, ALElbowAct]
    jointnames_independent: [ALElbow]
    jointnames_active: [ALElbowAct]
    loop_constraints:
      - cut_joint: ALElbowAct
        predecessor_body: ALElbow_Link
        successor_body: ALElbowAct_Link
        constraint_axes:
          - name: loopTY
            axis: [0., 0., 0., 0., .nan, 0.]
