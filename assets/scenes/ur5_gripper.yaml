# A UR5 with a parallel gripper brought from a ROS-style description package (COLLADA visuals,
# STL collisions, package:// mesh names, a mimic finger): it stands over a block on a stand,
# fingers open (initial) and closed on the block (goal). Both fingers move with finger_joint1:
# finger_joint2 mimics it. Format: docs/formats.md; the robot: docs/robots.md.
name: ur5_gripper

arms:
  - name: ur5
    urdf: ../robots/ur5_description/urdf/ur5_gripper.urdf
    end_effector: tool
    ik: auto
    home: {shoulder_lift_joint: -90, elbow_joint: 90, wrist_1_joint: -90, wrist_2_joint: -90, finger_joint1: 0.045}

object:
  name: block
  mass: 0.2
  shapes:
    - {box: [0.04, 0.04, 0.05], color: [0.85, 0.22, 0.18]}
  grasps:
    # Tool frame: z down between the fingers, the fingers closing along world y.
    - {name: top, xyz: [0, 0, 0], rpy: [180, 0, -90]}
  placements:
    - {name: upright, rpy: [0, 0, 0]}

obstacles:
  - name: stand
    shapes:
      - {box: [0.20, 0.20, 0.02], xyz: [0.4869, 0.10915, 0.3119], color: [0.55, 0.40, 0.27]}
      - {cylinder: {radius: 0.03, length: 0.30}, xyz: [0.4869, 0.10915, 0.151], color: [0.35, 0.27, 0.20]}
  - name: floor
    shapes:
      - {box: [2, 2, 0.02], xyz: [0.3, 0, -0.011], color: [0.78, 0.76, 0.72]}

initial:
  object: {xyz: [0.4869, 0.10915, 0.346859]}
  resting_on: stand
  arms: {ur5: home}

goal:
  object: {xyz: [0.4869, 0.10915, 0.346859]}
  grasps: {ur5: top}
  resting_on: stand   # held and still standing on it
  arms:
    ur5: {shoulder_lift_joint: -90, elbow_joint: 90, wrist_1_joint: -90, wrist_2_joint: -90, finger_joint1: 0.0205}

view:
  eye: [1.25, -0.85, 0.75]
  target: [0.42, 0.08, 0.32]
