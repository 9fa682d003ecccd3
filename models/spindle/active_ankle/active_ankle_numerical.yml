# The ACTIVE ANKLE with its loops closed numerically: a spherical cut joint at each rod end
# (cut frame = the rod-end frame, three translations), for comparison with active_ankle.yml.
# Spanning-tree URDF: active_ankle.urdf (see README.md)
submechanisms:
- name: "active_ankle"
  type: "NUMERICAL"
  contextual_name: "ankle_joint"
  file_path: "active_ankle.urdf"
  jointnames_independent: [crank_x, crank_y, crank_z]
  jointnames_spanningtree: [crank_x, crank_y, crank_z, ee_tx, ee_ty, ee_tz, ee_rx, ee_ry, ee_rz, rod1_u1, rod1_u2, rod2_u1, rod2_u2, rod3_u1, rod3_u2, rod4_u1, rod4_u2, rod5_u1, rod5_u2, rod6_u1, rod6_u2]
  jointnames_active: [crank_x, crank_y, crank_z]
  loop_constraints:
  - cut_joint: rod1_ball
    predecessor_body: rod1_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: rod2_ball
    predecessor_body: rod2_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: rod3_ball
    predecessor_body: rod3_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: rod4_ball
    predecessor_body: rod4_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: rod5_ball
    predecessor_body: rod5_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
  - cut_joint: rod6_ball
    predecessor_body: rod6_end
    successor_body: platform
    constraint_axes:
    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: loopTZ, axis: [0, 0, 0, 0, 0, 1]}
