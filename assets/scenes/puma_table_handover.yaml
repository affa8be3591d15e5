# Two PUMA 560 arms and a box that can only be held from above at its centre: the arms cannot
# hand it over in the air (their grippers would meet), and neither reaches both outer tables. The
# left arm puts it down on the middle table, in one of its stable placements, and the right arm
# takes it from there (the planner finds the placement: `supports:`). Beyond the thesis, whose
# future work this is; HPP plans it the same way.
# Format: docs/formats.md. Lengths in metres, angles in degrees.
name: puma_table_handover

arms:
  - name: left
    urdf: ../robots/puma560.urdf
    base: {xyz: [0.0, -0.8, 0.0], rpy: [0, 0, 90]}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0]      # standing vertical: the non-obstructive configuration
  - name: right
    urdf: ../robots/puma560.urdf
    base: {xyz: [0.0, 0.8, 0.0], rpy: [0, 0, -90]}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0]

object:
  name: box
  mass: 1.0
  shapes:
    - box: [0.16, 0.12, 0.12]
      color: [0.30, 0.65, 0.40]
  # Only from above, at the centre of the top face, the gripper along either side.
  grasps:
    - {name: top_middle,   xyz: [0.0, 0, 0.06],   rpy: [180, 0, 0]}
    - {name: top_turn,     xyz: [0.0, 0, 0.06],   rpy: [180, 0, 90]}
  placements:
    - {name: flat, rpy: [0, 0, 0]}

obstacles:
  - name: left_table
    shapes:
      - {box: [0.40, 0.40, 0.05], xyz: [0.35, -0.65, 0.375], color: [0.55, 0.42, 0.30]}
      - {box: [0.05, 0.05, 0.35], xyz: [0.35, -0.65, 0.175], color: [0.35, 0.35, 0.38]}
  - name: middle_table
    shapes:
      - {box: [0.30, 0.30, 0.05], xyz: [0.35, 0.0, 0.375], color: [0.50, 0.38, 0.26]}
      - {box: [0.05, 0.05, 0.35], xyz: [0.35, 0.0, 0.175], color: [0.35, 0.35, 0.38]}
  - name: right_table
    shapes:
      - {box: [0.40, 0.40, 0.05], xyz: [0.35, 0.65, 0.375], color: [0.55, 0.42, 0.30]}
      - {box: [0.05, 0.05, 0.35], xyz: [0.35, 0.65, 0.175], color: [0.35, 0.35, 0.38]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0, 0, -0.011], color: [0.8, 0.8, 0.8]}

# Surfaces the box may be put down on, to change its grasp there.
supports: [middle_table]

initial:
  object: {xyz: [0.35, -0.65, 0.46]}
  resting_on: left_table
  arms: {left: home, right: home}

goal:
  object: {xyz: [0.35, 0.65, 0.46]}
  resting_on: right_table
  arms: {left: home, right: home}

plan3d:
  workspace: {min: [-0.4, -1.0, 0.3], max: [1.0, 1.0, 1.4]}
  payload: {left: 2.5, right: 2.5}
  grasp_classes:
    - {name: one arm, manipulators: [left, right], working: 1}

view:
  eye: [2.8, -2.6, 2.0]
  target: [0.2, 0.0, 0.5]
  caption: "Two PUMA 560 arms pass a box through the middle table"
