# The seated person lifts the toy robot (the props library's, grasps generated) out of an open
# box in front of them, 30 x 22 cm with 14 cm walls (the props library's open_box as an
# obstacle), and sets it down on the table at their right front: issue 31's "elbows round
# obstacles". The hand reaches over the box's near wall and down to the toy, whose head is just
# below the rim; the arm's IK tries the elbow elsewhere on its swivel circle where its own posture
# collides. ObstacleCarryEndToEnd plans and validates it; docs/benchmarks.md has the same on
# seeded box and toy poses (scripts/make_elbow_variants.py).
name: human_toy_out_of_box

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
  prop: toy_robot

obstacles:
  - name: table
    shapes:
      - {box: [0.80, 1.20, 0.04], xyz: [0.78, 0, 0.70], color: [0.55, 0.40, 0.27]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
  - name: open_box
    xyz: [0.55, 0.0, 0.72]
    shapes:
      - {box: [0.30, 0.22, 0.01], xyz: [0, 0, 0.005], color: [0.70, 0.54, 0.34]}       # bottom
      - {box: [0.01, 0.22, 0.14], xyz: [0.145, 0, 0.07], color: [0.70, 0.54, 0.34]}    # far wall
      - {box: [0.01, 0.22, 0.14], xyz: [-0.145, 0, 0.07], color: [0.70, 0.54, 0.34]}   # near wall
      - {box: [0.28, 0.01, 0.14], xyz: [0, 0.105, 0.07], color: [0.66, 0.50, 0.31]}
      - {box: [0.28, 0.01, 0.14], xyz: [0, -0.105, 0.07], color: [0.66, 0.50, 0.31]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0.5, 0, -0.011], color: [0.78, 0.76, 0.72]}

initial:
  object: {xyz: [0.55, 0.0, 0.73], rpy: [0, 0, 0]}
  resting_on: open_box

goal:
  object: {xyz: [0.50, -0.35, 0.72], rpy: [0, 0, 0]}
  resting_on: table
  # yaw: free (set down turned any way) finds no plan here: the goal's look-alike nearest the
  # object path's end needs another grasp, and one hand cannot change its grasp in the air

plan3d:
  workspace: {min: [0.3, -0.5, 0.71], max: [1.0, 0.5, 1.25]}
  payload: {person.right: 2.5, person.left: 2.5}
  approach: 0.07  # the open hand's thumb reaches 5 cm past the palm

view:
  eye: [1.6, -1.4, 1.5]
  target: [0.45, 0.0, 0.85]
  caption: "The person lifts the toy robot out of the open box"
