# Book Listing 18.1/18.2 (tests/hybrid/test_listing_18_2.cpp): the RH5 leg of
# ../../../../models/dfki-hyrodyn/robot/leg/urdf/leg.urdf with analytical modules whose geometry comes
# from module URDFs, as HyRoDyn's submechanisms_leg.yml does (the book's module URDFs are not
# published). Load with HybridOptions::module_urdf_as_given, or spindle builds the lambdas on the
# spanning tree's geometry instead.
#  - Hip3: the pivot distances of arc-opt-wbc's LLHip3.urdf (LLHip3_module_distances.urdf);
#  - Knee: the RH5 design dimensions 340.82 / 85.00 / 273.41 mm (LLKnee_design.urdf);
#  - ankle: arc-opt-wbc's LLAnkle.urdf.
submechanisms:
- name: two_revolute_joints
  type: RR
  contextual_name: left_hip01_joint
  jointnames_independent: [LLHip1, LLHip2]
  jointnames_spanningtree: [LLHip1, LLHip2]
  jointnames_active: [LLHip1, LLHip2]

- name: lambda_mechanism
  type: rrPr
  contextual_name: left_hip2_joint
  file_path: LLHip3_module_distances.urdf
  jointnames_independent: [LLHip3]
  jointnames_spanningtree: [LLHip3, LLHip3_B11, LLHip3_Act1]
  jointnames_active: [LLHip3_Act1]

- name: lambda_mechanism
  type: rrPr
  contextual_name: left_knee_joint
  file_path: LLKnee_design.urdf
  jointnames_independent: [LLKnee]
  jointnames_spanningtree: [LLKnee, LLKnee_B11, LLKnee_Act1]
  jointnames_active: [LLKnee_Act1]

- name: rh5_ankle
  type: 2SPRR+1U
  contextual_name: left_ankle_joint
  file_path: ../../../../models/arc-opt-wbc/models/rh5/hyrodyn/LLAnkle.urdf
  jointnames_independent: [LLAnkleRoll, LLAnklePitch]
  jointnames_spanningtree: [LLAnkleRoll, LLAnklePitch, LLAnkle_E11, LLAnkle_E21, LLAnkle_B11, LLAnkle_B12,
                            LLAnkle_Act1, LLAnkle_B21, LLAnkle_B22, LLAnkle_Act2]
  jointnames_active: [LLAnkle_Act1, LLAnkle_Act2]
