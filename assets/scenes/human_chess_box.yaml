# The seated person and a PUMA 560 carry the chess box together (thesis section 4.6.3, figure 4.9):
# it is too heavy for the person's two hands to move (they could hold it still while the robot
# changed its grip), so the three arms lift it, carry it 0.3 m to the person's right, turning it
# with the swivel chair, and set it down; then the hands go back to rest and the robot stands up.
# Written by scripts/make_human_scenes.py. Format: docs/formats.md. Lengths in metres, angles in degrees.
name: human_chess_box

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
  name: chess_box
  mass: 4.4
  shapes:
    - {box: [0.36, 0.24, 0.1], color: [0.45, 0.28, 0.14]}
    - {box: [0.362, 0.242, 0.004], xyz: [0, 0, 0.051], color: [0.85, 0.80, 0.68]}
  # 40 grasp locations: each palm flat on the four sides (three places per side, thumb
  # up), the robot's gripper from above (six places and turns).
  grasps:
    - {name: right_palm_front_0, xyz: [0.2, -0.1, 0.035], rpy: [-90, 10, 90], hand: flat-palm}
    - {name: right_palm_front_1, xyz: [0.2, -0.04, 0.035], rpy: [-90, 10, 90], hand: flat-palm}
    - {name: right_palm_front_2, xyz: [0.2, 0.02, 0.035], rpy: [-90, 10, 90], hand: flat-palm}
    - {name: right_palm_back_0, xyz: [-0.2, 0.1, 0.035], rpy: [-90, 10, -90], hand: flat-palm}
    - {name: right_palm_back_1, xyz: [-0.2, 0.04, 0.035], rpy: [-90, 10, -90], hand: flat-palm}
    - {name: right_palm_back_2, xyz: [-0.2, -0.02, 0.035], rpy: [-90, 10, -90], hand: flat-palm}
    - {name: right_palm_left_0, xyz: [0.1, 0.14, 0.035], rpy: [-90, 10, 180], hand: flat-palm}
    - {name: right_palm_left_1, xyz: [0.04, 0.14, 0.035], rpy: [-90, 10, 180], hand: flat-palm}
    - {name: right_palm_left_2, xyz: [-0.02, 0.14, 0.035], rpy: [-90, 10, 180], hand: flat-palm}
    - {name: right_palm_right_0, xyz: [-0.1, -0.14, 0.035], rpy: [-90, 10, 0], hand: flat-palm}
    - {name: right_palm_right_1, xyz: [-0.04, -0.14, 0.035], rpy: [-90, 10, 0], hand: flat-palm}
    - {name: right_palm_right_2, xyz: [0.02, -0.14, 0.035], rpy: [-90, 10, 0], hand: flat-palm}
    - {name: left_palm_front_0, xyz: [0.2, 0.1, 0.035], rpy: [90, 10, -90], hand: flat-palm}
    - {name: left_palm_front_1, xyz: [0.2, 0.04, 0.035], rpy: [90, 10, -90], hand: flat-palm}
    - {name: left_palm_front_2, xyz: [0.2, -0.02, 0.035], rpy: [90, 10, -90], hand: flat-palm}
    - {name: left_palm_back_0, xyz: [-0.2, -0.1, 0.035], rpy: [90, 10, 90], hand: flat-palm}
    - {name: left_palm_back_1, xyz: [-0.2, -0.04, 0.035], rpy: [90, 10, 90], hand: flat-palm}
    - {name: left_palm_back_2, xyz: [-0.2, 0.02, 0.035], rpy: [90, 10, 90], hand: flat-palm}
    - {name: left_palm_left_0, xyz: [-0.1, 0.14, 0.035], rpy: [90, 10, 0], hand: flat-palm}
    - {name: left_palm_left_1, xyz: [-0.04, 0.14, 0.035], rpy: [90, 10, 0], hand: flat-palm}
    - {name: left_palm_left_2, xyz: [0.02, 0.14, 0.035], rpy: [90, 10, 0], hand: flat-palm}
    - {name: left_palm_right_0, xyz: [0.1, -0.14, 0.035], rpy: [90, 10, 180], hand: flat-palm}
    - {name: left_palm_right_1, xyz: [0.04, -0.14, 0.035], rpy: [90, 10, 180], hand: flat-palm}
    - {name: left_palm_right_2, xyz: [-0.02, -0.14, 0.035], rpy: [90, 10, 180], hand: flat-palm}
    - {name: robot_top_0_0, xyz: [0, 0, 0.055], rpy: [180, 0, 0]}
    - {name: robot_top_0_45, xyz: [0, 0, 0.055], rpy: [180, 0, 45]}
    - {name: robot_top_0_90, xyz: [0, 0, 0.055], rpy: [180, 0, 90]}
    - {name: robot_top_1_0, xyz: [0.07, 0, 0.055], rpy: [180, 0, 0]}
    - {name: robot_top_1_45, xyz: [0.07, 0, 0.055], rpy: [180, 0, 45]}
    - {name: robot_top_1_90, xyz: [0.07, 0, 0.055], rpy: [180, 0, 90]}
    - {name: robot_top_2_0, xyz: [-0.07, 0, 0.055], rpy: [180, 0, 0]}
    - {name: robot_top_2_45, xyz: [-0.07, 0, 0.055], rpy: [180, 0, 45]}
    - {name: robot_top_2_90, xyz: [-0.07, 0, 0.055], rpy: [180, 0, 90]}
    - {name: robot_top_3_0, xyz: [0, 0.07, 0.055], rpy: [180, 0, 0]}
    - {name: robot_top_3_45, xyz: [0, 0.07, 0.055], rpy: [180, 0, 45]}
    - {name: robot_top_3_90, xyz: [0, 0.07, 0.055], rpy: [180, 0, 90]}
    - {name: robot_top_4_0, xyz: [0, -0.07, 0.055], rpy: [180, 0, 0]}
    - {name: robot_top_4_45, xyz: [0, -0.07, 0.055], rpy: [180, 0, 45]}
    - {name: robot_top_4_90, xyz: [0, -0.07, 0.055], rpy: [180, 0, 90]}
    - {name: robot_top_c_0_135, xyz: [0, 0, 0.055], rpy: [180, 0, 135]}
  placements:
    - {name: flat, rpy: [0, 0, 0]}

obstacles:
  - name: table
    shapes:
      - {box: [0.80, 1.20, 0.04], xyz: [0.78, 0, 0.70], color: [0.55, 0.40, 0.27]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
  - name: pieces
    xyz: [0.92, 0.38, 0.72]
    shapes:
      - {mesh: ../props/king.obj, xyz: [0.0, 0.0, 0], color: [0.92, 0.90, 0.84]}
      - {mesh: ../props/pawn.obj, xyz: [0.06, 0.02, 0], color: [0.92, 0.90, 0.84]}
      - {mesh: ../props/pawn.obj, xyz: [0.03, 0.07, 0], color: [0.12, 0.10, 0.09]}
      - {mesh: ../props/king.obj, xyz: [-0.05, 0.08, 0], color: [0.12, 0.10, 0.09]}
  - name: pedestal
    shapes:
      - {cylinder: {radius: 0.14, length: 0.25}, xyz: [1.3, 0.0, 0.125], color: [0.30, 0.31, 0.34]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0.5, 0, -0.011], color: [0.78, 0.76, 0.72]}

initial:
  object: {xyz: [0.56, 0.0, 0.77]}
  resting_on: table

goal:
  object: {xyz: [0.55, -0.30, 0.77], rpy: [0, 0, -30]}
  resting_on: table

plan3d:
  workspace: {min: [0.3, -0.5, 0.76], max: [0.9, 0.5, 1.1]}
  # Each hand 2.5 kg: two hold the 4.4 kg box still (static) but cannot move it (the payload
  # rule asks 4.4 x 1.25 = 5.5 kg); with the robot's 2.5 kg the three can.
  payload: {person.right: 2.5, person.left: 2.5, robot: 2.5}
  sliding: {}
  grasp_classes:
    - name: three arms
      manipulators: [person.right, person.left, robot]
      working: 3
      branches: [0, 2]
      locations:
        person.right: [right_palm_front_0, right_palm_front_1, right_palm_front_2, right_palm_back_0, right_palm_back_1, right_palm_back_2, right_palm_left_0, right_palm_left_1, right_palm_left_2, right_palm_right_0, right_palm_right_1, right_palm_right_2]
        person.left: [left_palm_front_0, left_palm_front_1, left_palm_front_2, left_palm_back_0, left_palm_back_1, left_palm_back_2, left_palm_left_0, left_palm_left_1, left_palm_left_2, left_palm_right_0, left_palm_right_1, left_palm_right_2]
        robot: [robot_top_0_0, robot_top_0_45, robot_top_0_90, robot_top_1_0, robot_top_1_45, robot_top_1_90, robot_top_2_0, robot_top_2_45, robot_top_2_90, robot_top_3_0, robot_top_3_45, robot_top_3_90, robot_top_4_0, robot_top_4_45, robot_top_4_90, robot_top_c_0_135]
    - name: two hands
      manipulators: [person.right, person.left]
      working: 2
      locations:
        person.right: [right_palm_front_0, right_palm_front_1, right_palm_front_2, right_palm_back_0, right_palm_back_1, right_palm_back_2, right_palm_left_0, right_palm_left_1, right_palm_left_2, right_palm_right_0, right_palm_right_1, right_palm_right_2]
        person.left: [left_palm_front_0, left_palm_front_1, left_palm_front_2, left_palm_back_0, left_palm_back_1, left_palm_back_2, left_palm_left_0, left_palm_left_1, left_palm_left_2, left_palm_right_0, left_palm_right_1, left_palm_right_2]

view:
  eye: [1.2, -2.6, 1.9]
  target: [0.6, 0.0, 0.85]
  caption: "The person and the robot carry the chess box"
