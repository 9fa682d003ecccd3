submechanisms:
  - name: lambda_mechanism
    type: rrPr
    contextual_name: left_knee_joint
    file_path: LLKnee.urdf
    jointnames_spanningtree: [LLKnee, LLKnee_B11, LLKnee_Act1]
    jointnames_independent: [LLKnee]
    jointnames_active: [LLKnee_Act2]
