# A seated person and a PUMA 560 with a three-finger gripper across a table (thesis section
# 4.6.3, figure 4.9): the chess box on the table, chess pieces and a small robot beside it.
# Format: docs/formats.md. Lengths in metres, angles in degrees.
name: human_robot_chess

arms:
  - name: person
    urdf: ../figures/seated_human.urdf
    end_effector: right_palm
    ik: humanik
    home:   # arms held out to the side (thesis 4.6.3)
      right_shoulder_abduction: 80
      right_elbow: 20
      right_shoulder_rotation: -20
      left_shoulder_abduction: 80
      left_elbow: 20
      left_shoulder_rotation: -20
  - name: robot
    urdf: ../robots/puma560_gripper.urdf
    base: {xyz: [1.30, 0.0, 0.25], rpy: [0, 0, 180]}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0, 0, 0, 0]   # standing vertical, fingers open

object:
  name: chess_box
  mass: 0.8
  shapes:
    - {box: [0.30, 0.30, 0.06], color: [0.45, 0.28, 0.14]}
    - {box: [0.302, 0.302, 0.004], xyz: [0, 0, 0.031], color: [0.85, 0.80, 0.68]}
  grasps:
    # The person's right palm on the box's near right corner side (palm frame: z out of the
    # palm, x along the fingers); the robot's tool frame from above (z down).
    - {name: person_right_side, xyz: [-0.05, -0.17, 0.0], rpy: [-90, 0, 0]}
    - {name: person_top_near, xyz: [-0.10, -0.05, 0.05], rpy: [180, 0, 30]}
    - {name: robot_top, xyz: [0.0, 0.0, 0.035], rpy: [180, 0, 0]}
    - {name: robot_top_turned, xyz: [0.0, 0.0, 0.035], rpy: [180, 0, 90]}
  placements:
    - {name: flat, rpy: [0, 0, 0]}

obstacles:
  - name: table
    shapes:
      - {box: [0.80, 1.20, 0.04], xyz: [0.70, 0, 0.70], color: [0.55, 0.40, 0.27]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.35, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.35, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.05, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.05, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
  - name: pieces
    xyz: [0.62, 0.32, 0.72]
    shapes:
      - {mesh: ../props/king.obj, xyz: [0.0, 0.0, 0], color: [0.92, 0.90, 0.84]}
      - {mesh: ../props/pawn.obj, xyz: [0.06, 0.02, 0], color: [0.92, 0.90, 0.84]}
      - {mesh: ../props/pawn.obj, xyz: [0.03, 0.07, 0], color: [0.12, 0.10, 0.09]}
      - {mesh: ../props/king.obj, xyz: [-0.05, 0.08, 0], color: [0.12, 0.10, 0.09]}
  - name: toy_robot
    xyz: [0.62, -0.36, 0.72]
    rpy: [0, 0, 200]
    shapes:
      - {mesh: ../props/toy_robot.obj, color: [0.75, 0.76, 0.80]}
  - name: pedestal
    shapes:
      - {cylinder: {radius: 0.14, length: 0.25}, xyz: [1.30, 0, 0.125], color: [0.30, 0.31, 0.34]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0.7, 0, -0.011], color: [0.78, 0.76, 0.72]}

initial:
  object: {xyz: [0.50, 0.0, 0.75]}
  resting_on: table

# Turned a quarter turn; the robot holds it from above.
goal:
  object: {xyz: [0.50, 0.0, 0.75], rpy: [0, 0, 90]}
  resting_on: table
  grasps: {robot: robot_top}
  arms: {robot: grasp}

view:
  eye: [0.30, -3.7, 2.2]
  target: [0.70, 0.0, 1.05]
  caption: "A seated person and a robot with a three-finger gripper, the chess box between them"
