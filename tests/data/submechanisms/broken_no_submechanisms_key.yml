# The list is under the wrong key.
modules:
  - name: two_revolute_joints
    type: RR
    jointnames_spanningtree: [Hip1, Hip2]
    jointnames_independent: [Hip1, Hip2]
    jointnames_active: [Hip1, Hip2]
