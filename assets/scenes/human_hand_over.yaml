# The robot hands a parcel to the seated person (the robot-to-person exchange of the thesis's
# clip, section 4.6.3): the parcel stands by the robot, out of the person's reach; the robot
# picks it up and holds it out, the person takes it in one hand and sets it down on the table at
# their left, out of the robot's reach; then both go back to rest.
# Written by scripts/make_human_scenes.py. Format: docs/formats.md. Lengths in metres, angles in degrees.
name: human_hand_over

arms:
  - name: person
    urdf: ../figures/seated_human.urdf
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
  - name: robot
    urdf: ../robots/puma560_gripper.urdf
    base: {xyz: [1.3, 0.0, 0.25], rpy: [0, 0, 180]}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0, 0, 0, 0]   # standing vertical, fingers open

object:
  name: parcel
  mass: 0.5
  shapes:
    - {box: [0.08, 0.08, 0.16], color: [0.72, 0.56, 0.36]}
  # 20 grasp locations: each hand around the four sides (low and high, power grip, thumb
  # up); from above (four turns), the robot's gripper or a hand.
  grasps:
    - {name: right_palm_front_0, xyz: [0.06, 0, -0.03], rpy: [-90, 0, 90], hand: power}
    - {name: right_palm_back_0, xyz: [-0.06, 0, -0.03], rpy: [-90, 0, -90], hand: power}
    - {name: right_palm_left_0, xyz: [0, 0.06, -0.03], rpy: [-90, 0, 180], hand: power}
    - {name: right_palm_right_0, xyz: [0, -0.06, -0.03], rpy: [-90, 0, 0], hand: power}
    - {name: right_palm_front_high, xyz: [0.06, 0, 0.01], rpy: [-90, 0, 90], hand: power}
    - {name: right_palm_back_high, xyz: [-0.06, 0, 0.01], rpy: [-90, 0, -90], hand: power}
    - {name: right_palm_left_high, xyz: [0, 0.06, 0.01], rpy: [-90, 0, 180], hand: power}
    - {name: right_palm_right_high, xyz: [0, -0.06, 0.01], rpy: [-90, 0, 0], hand: power}
    - {name: left_palm_front_0, xyz: [0.06, 0, -0.03], rpy: [90, 0, -90], hand: power}
    - {name: left_palm_back_0, xyz: [-0.06, 0, -0.03], rpy: [90, 0, 90], hand: power}
    - {name: left_palm_left_0, xyz: [0, 0.06, -0.03], rpy: [90, 0, 0], hand: power}
    - {name: left_palm_right_0, xyz: [0, -0.06, -0.03], rpy: [90, 0, 180], hand: power}
    - {name: left_palm_front_high, xyz: [0.06, 0, 0.01], rpy: [90, 0, -90], hand: power}
    - {name: left_palm_back_high, xyz: [-0.06, 0, 0.01], rpy: [90, 0, 90], hand: power}
    - {name: left_palm_left_high, xyz: [0, 0.06, 0.01], rpy: [90, 0, 0], hand: power}
    - {name: left_palm_right_high, xyz: [0, -0.06, 0.01], rpy: [90, 0, 180], hand: power}
    - {name: robot_top_0_0, xyz: [0, 0, 0.085], rpy: [180, 0, 0]}
    - {name: robot_top_0_45, xyz: [0, 0, 0.085], rpy: [180, 0, 45]}
    - {name: robot_top_0_90, xyz: [0, 0, 0.085], rpy: [180, 0, 90]}
    - {name: robot_top_0_135, xyz: [0, 0, 0.085], rpy: [180, 0, 135]}
  placements:
    - {name: upright, rpy: [0, 0, 0]}
  # It looks the same turned by a quarter turn about its long axis, or upside down: set down in
  # any of those poses it is at its goal.
  symmetry:
    - {axis: z, turns: 4}
    - {axis: x, turns: 2}

obstacles:
  - name: table
    shapes:
      - {box: [0.80, 1.20, 0.04], xyz: [0.78, 0, 0.70], color: [0.55, 0.40, 0.27]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
  - name: pedestal
    shapes:
      - {cylinder: {radius: 0.14, length: 0.25}, xyz: [1.3, 0.0, 0.125], color: [0.30, 0.31, 0.34]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0.5, 0, -0.011], color: [0.78, 0.76, 0.72]}

initial:
  object: {xyz: [1.02, -0.42, 0.8]}
  resting_on: table

goal:
  object: {xyz: [0.45, 0.35, 0.8]}
  resting_on: table

plan3d:
  workspace: {min: [0.3, -0.5, 0.79], max: [1.1, 0.5, 1.2]}
  payload: {person.right: 2.5, person.left: 2.5, robot: 2.5}
  approach: 0.07  # the open hand's thumb reaches 5 cm past the palm
  grasp_classes:
    - {name: robot, manipulators: [robot], working: 1, branches: [0, 1, 2, 3], locations: [robot_top_0_0, robot_top_0_45, robot_top_0_90, robot_top_0_135]}
    - name: one hand
      manipulators: [person.right, person.left]
      working: 1
      locations:
        person.right: [right_palm_front_0, right_palm_back_0, right_palm_left_0, right_palm_right_0, right_palm_front_high, right_palm_back_high, right_palm_left_high, right_palm_right_high, robot_top_0_0, robot_top_0_45, robot_top_0_90, robot_top_0_135]
        person.left: [left_palm_front_0, left_palm_back_0, left_palm_left_0, left_palm_right_0, left_palm_front_high, left_palm_back_high, left_palm_left_high, left_palm_right_high, robot_top_0_0, robot_top_0_45, robot_top_0_90, robot_top_0_135]
    - name: exchange
      manipulators: [person.right, person.left, robot]
      working: 2
      branches: [0, 1, 2, 3]
      locations:
        person.right: [right_palm_front_0, right_palm_back_0, right_palm_left_0, right_palm_right_0, right_palm_front_high, right_palm_back_high, right_palm_left_high, right_palm_right_high, robot_top_0_0, robot_top_0_45, robot_top_0_90, robot_top_0_135]
        person.left: [left_palm_front_0, left_palm_back_0, left_palm_left_0, left_palm_right_0, left_palm_front_high, left_palm_back_high, left_palm_left_high, left_palm_right_high, robot_top_0_0, robot_top_0_45, robot_top_0_90, robot_top_0_135]
        robot: [robot_top_0_0, robot_top_0_45, robot_top_0_90, robot_top_0_135]

view:
  eye: [1.0, -2.6, 1.8]
  target: [0.7, 0.0, 0.9]
  caption: "The robot hands the parcel to the person"
