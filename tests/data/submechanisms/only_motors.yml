motors:
  - name: Hip1_motor
    joint: Hip1
