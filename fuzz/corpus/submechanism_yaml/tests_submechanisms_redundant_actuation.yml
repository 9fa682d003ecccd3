# A valid file: p > m is stated as intended.
submechanisms:
  - name: lambda_mechanism
    type: rrPr
    contextual_name: left_knee_joint
    file_path: ../urdf/LLKnee.urdf
    jointnames_spanningtree: [LLKnee, LLKnee_B11, LLKnee_Act1, LLKnee_Act2]
    jointnames_independent: [LLKnee]
    jointnames_active: [LLKnee_Act1, LLKnee_Act2]
    redundant_actuation: true
