submechanisms:
  - name: lambda_mechanism
    type: rrPr
    jointnames_spanningtree: [Hip3, Hip3_B11, Hip3_Act1
    jointnames_independent: [Hip3]
