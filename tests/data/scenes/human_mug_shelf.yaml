# The seated person puts the props library's mug (grasps generated) onto a shelf standing on
# the table: a board 16 cm up between two uprights 18 cm apart, 32 cm tall, turned 15 deg
# towards the person's right: issue 31's "elbows round obstacles". The hand goes in between the
# uprights; the arm's IK tries the elbow elsewhere on its swivel circle where its own posture
# collides. ObstacleCarryEndToEnd plans and validates it; docs/benchmarks.md has the same on
# seeded shelf and mug poses.
name: human_mug_shelf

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
  prop: mug

obstacles:
  - name: table
    shapes:
      - {box: [0.80, 1.20, 0.04], xyz: [0.78, 0, 0.70], color: [0.55, 0.40, 0.27]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
  - name: shelf
    xyz: [0.58, 0.09, 0.72]
    rpy: [0, 0, 15]
    shapes:
      - {box: [0.22, 0.22, 0.02], xyz: [0, 0, 0.15], color: [0.80, 0.78, 0.72]}     # the board
      - {box: [0.22, 0.02, 0.32], xyz: [0, 0.10, 0.16], color: [0.78, 0.76, 0.70]}  # uprights
      - {box: [0.22, 0.02, 0.32], xyz: [0, -0.10, 0.16], color: [0.78, 0.76, 0.70]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0.5, 0, -0.011], color: [0.78, 0.76, 0.72]}

initial:
  object: {xyz: [0.455, -0.285, 0.72], rpy: [0, 0, -60]}
  resting_on: table

goal:
  object: {xyz: [0.58, 0.09, 0.88], rpy: [0, 0, 105]}
  resting_on: shelf
  yaw: free       # onto the shelf: set down turned any way

plan3d:
  workspace: {min: [0.3, -0.5, 0.71], max: [1.0, 0.5, 1.25]}
  payload: {person.right: 2.5, person.left: 2.5}
  approach: 0.07  # the open hand's thumb reaches 5 cm past the palm

view:
  eye: [1.5, -1.3, 1.5]
  target: [0.5, 0.0, 0.85]
  caption: "The person puts the mug on the shelf between its uprights"
