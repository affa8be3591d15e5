# Test scene: the dual robot's two hands carry a 4 kg box together (neither can alone), timed as one
# model in a closed chain. From assets/scenes/dual_puma_handover.yaml, tables moved together.
name: dual_two_hands

arms:
  - name: dual
    urdf: ../../../assets/robots/dual_puma.urdf
    ik: puma560
    # Each end effector's IK moves its own arm's six joints (listed here for the reader; the
    # closed form moves exactly these and the scene reader checks it).
    end_effectors:
      - name: left
        frame: left_tool
        joints: [left_joint_1, left_joint_2, left_joint_3, left_joint_4, left_joint_5, left_joint_6]
      - name: right
        frame: right_tool
        joints: [right_joint_1, right_joint_2, right_joint_3, right_joint_4, right_joint_5, right_joint_6]
    home:                              # both arms standing vertical: the non-obstructive posture
      left_joint_2: -90
      left_joint_3: 90
      right_joint_2: -90
      right_joint_3: 90

object:
  name: box
  mass: 4.0
  shapes:
    - box: [0.16, 0.12, 0.12]
      color: [0.85, 0.45, 0.15]
  # The tool frame (z = approach) in the box's frame: three on top, two on each side face
  # (the second turned a quarter turn about the approach).
  grasps:
    - {name: top_back,     xyz: [-0.04, 0, 0.06], rpy: [180, 0, 0]}
    - {name: top_middle,   xyz: [0.0, 0, 0.06],   rpy: [180, 0, 0]}
    - {name: top_front,    xyz: [0.04, 0, 0.06],  rpy: [180, 0, 0]}
    - {name: top_turn,     xyz: [0.0, 0, 0.06],   rpy: [180, 0, 90]}
    - {name: plus_y,       xyz: [0, 0.06, 0],     rpy: [90, 0, 0]}
    - {name: plus_y_turn,  xyz: [0, 0.06, 0],     rpy: [90, 90, 0]}
    - {name: minus_y,      xyz: [0, -0.06, 0],    rpy: [-90, 0, 0]}
    - {name: minus_y_turn, xyz: [0, -0.06, 0],    rpy: [-90, 90, 0]}
    - {name: plus_x,       xyz: [0.08, 0, 0],     rpy: [0, -90, 0]}
    - {name: plus_x_turn,  xyz: [0.08, 0, 0],     rpy: [90, -90, 0]}
    - {name: minus_x,      xyz: [-0.08, 0, 0],    rpy: [0, 90, 0]}
    - {name: minus_x_turn, xyz: [-0.08, 0, 0],    rpy: [90, 90, 0]}
  placements:
    - {name: flat, rpy: [0, 0, 0]}

obstacles:
  - name: left_table
    shapes:
      - {box: [0.2, 0.2, 0.05], xyz: [0.55, -0.25, 0.375], color: [0.55, 0.42, 0.30]}
      - {box: [0.05, 0.05, 0.35], xyz: [0.55, -0.25, 0.175], color: [0.35, 0.35, 0.38]}
  - name: right_table
    shapes:
      - {box: [0.2, 0.2, 0.05], xyz: [0.55, 0.25, 0.375], color: [0.55, 0.42, 0.30]}
      - {box: [0.05, 0.05, 0.35], xyz: [0.55, 0.25, 0.175], color: [0.35, 0.35, 0.38]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0.3, 0, -0.011], color: [0.8, 0.8, 0.8]}

initial:
  object: {xyz: [0.55, -0.25, 0.46]}
  resting_on: left_table
  arms: {dual: home}

goal:
  object: {xyz: [0.55, 0.25, 0.46]}
  resting_on: right_table
  arms: {dual: home}

plan3d:
  workspace: {min: [-0.4, -1.3, 0.3], max: [1.2, 1.3, 1.5]}
  payload: {dual.left: 2.5, dual.right: 2.5}
  grasp_classes:
    - {name: two hands, manipulators: [dual.left, dual.right], working: 2}

view:
  eye: [3.0, -2.4, 2.0]
  target: [0.3, 0.0, 0.6]
  caption: "One two-armed robot hands a box from its left hand to its right"
