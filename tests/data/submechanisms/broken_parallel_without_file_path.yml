submechanisms:
  - name: rh5_ankle
    type: "2SPRR+1U"
    contextual_name: left_ankle_joint
    jointnames_independent: [LLAnkleRoll, LLAnklePitch]
    jointnames_spanningtree: [LLAnkleRoll, LLAnklePitch, LLAnkle_Act1, LLAnkle_Act2]
    jointnames_active: [LLAnkle_Act1, LLAnkle_Act2]
