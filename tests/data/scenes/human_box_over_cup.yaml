# Issue 31's two-hand carry over an obstacle: the closed box (props library, 30 x 20 x 15 cm) at
# the person's right front goes to their left front with both hands, over a cup (8 cm across,
# 10 cm tall) standing halfway between. Its way round the cup's near side would press the box
# against the person's belly; a person lifts it over. Seeded start poses of the same
# (ObstacleCarryEndToEnd.BoxCarriedOverACupWithBothHands) move and turn the box, the cup halfway.
name: human_box_over_cup

arms:
  - name: person
    urdf: ../../../assets/figures/seated_human.urdf
    base: {xyz: [0, 0, 0]}
    # Both palms are manipulators (person.right, person.left), each arm solved by humanik; the
    # chair, trunk and head follow the object (docs/humanik.md).
    ik: humanik
    end_effectors:
      - {name: right, frame: right_palm}
      - {name: left, frame: left_palm}
    # Rest (hands resting on the thighs). The thesis's non-obstructive posture, arms out to the side, is
    #   right_shoulder_abduction: 80, right_elbow: 20, right_shoulder_rotation: -20 (and left_).
    home:
      right_shoulder_flexion: 6
      right_shoulder_abduction: 5.2
      right_shoulder_rotation: 29.2
      right_elbow: 50.7
      right_forearm_rotation: 79.5
      right_wrist_flexion: -24.3
      right_wrist_deviation: 2.9
      right_index_mcp: 10
      right_index_pip: 15
      right_middle_mcp: 12
      right_middle_pip: 18
      right_ring_mcp: 14
      right_ring_pip: 20
      right_little_mcp: 16
      right_little_pip: 22
      right_thumb_cmc_abduction: 20
      left_shoulder_flexion: 6
      left_shoulder_abduction: 5.2
      left_shoulder_rotation: 29.2
      left_elbow: 50.7
      left_forearm_rotation: 79.5
      left_wrist_flexion: -24.3
      left_wrist_deviation: 2.9
      left_index_mcp: 10
      left_index_pip: 15
      left_middle_mcp: 12
      left_middle_pip: 18
      left_ring_mcp: 14
      left_ring_pip: 20
      left_little_mcp: 16
      left_little_pip: 22
      left_thumb_cmc_abduction: 20

object:
  prop: box

obstacles:
  - name: table
    shapes:
      - {box: [0.80, 1.20, 0.04], xyz: [0.78, 0, 0.70], color: [0.55, 0.40, 0.27]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
  - name: cup
    shapes:
      - {cylinder: {radius: 0.04, length: 0.10}, xyz: [0.56, 0.0, 0.77], color: [0.90, 0.88, 0.80]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0.5, 0, -0.011], color: [0.78, 0.76, 0.72]}

initial:
  object: {xyz: [0.56, -0.24, 0.72], rpy: [0, 0, 0]}
  resting_on: table

goal:
  object: {xyz: [0.56, 0.24, 0.72], rpy: [0, 0, 0]}
  resting_on: table

plan3d:
  workspace: {min: [0.3, -0.55, 0.71], max: [1.1, 0.55, 1.2]}
  payload: {person.right: 2.5, person.left: 2.5}
  approach: 0.07

view:
  eye: [1.6, -1.4, 1.5]
  target: [0.55, 0.0, 0.85]
  caption: "The person lifts the box over the cup"
