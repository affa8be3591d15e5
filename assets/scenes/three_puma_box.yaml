# Three PUMA 560 arms around a table (thesis section 4.6.2, figures 4.6 and 4.7): carry the box
# to the other side of the divider and turn it half a turn. Format: docs/formats.md.
# Lengths in metres, angles in degrees (poses: roll, pitch, yaw about fixed x, y, z).
name: three_puma_box

arms:
  - name: left
    urdf: ../robots/puma560.urdf
    base: {xyz: [0.0, -0.78, 0.0], rpy: [0, 0, 90]}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0]      # standing vertical: the non-obstructive configuration
  - name: right
    urdf: ../robots/puma560.urdf
    base: {xyz: [0.0, 0.78, 0.0], rpy: [0, 0, -90]}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0]
  - name: far
    urdf: ../robots/puma560.urdf
    base: {xyz: [-1.0, 0.0, 0.0], rpy: [0, 0, 0]}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0]

object:
  name: box
  mass: 4.0
  shapes:
    - box: [0.30, 0.14, 0.12]
      color: [0.85, 0.45, 0.15]
  # Grasp locations: the pose of the gripper's tool frame (z = approach) in the box's frame.
  grasps:
    - {name: top_back,        xyz: [-0.09, 0, 0.06], rpy: [180, 0, 0]}
    - {name: top_middle,      xyz: [0.0, 0, 0.06],   rpy: [180, 0, 0]}
    - {name: top_front,       xyz: [0.09, 0, 0.06],  rpy: [180, 0, 0]}
    - {name: top_back_turn,   xyz: [-0.09, 0, 0.06], rpy: [180, 0, 90]}
    - {name: top_middle_turn, xyz: [0.0, 0, 0.06],   rpy: [180, 0, 90]}
    - {name: top_front_turn,  xyz: [0.09, 0, 0.06],  rpy: [180, 0, 90]}
    - {name: plus_y_back,     xyz: [-0.09, 0.07, 0], rpy: [90, 0, 0]}
    - {name: plus_y_middle,   xyz: [0.0, 0.07, 0],   rpy: [90, 0, 0]}
    - {name: plus_y_front,    xyz: [0.09, 0.07, 0],  rpy: [90, 0, 0]}
    - {name: minus_y_back,    xyz: [-0.09, -0.07, 0], rpy: [-90, 0, 0]}
    - {name: minus_y_middle,  xyz: [0.0, -0.07, 0],   rpy: [-90, 0, 0]}
    - {name: minus_y_front,   xyz: [0.09, -0.07, 0],  rpy: [-90, 0, 0]}
  placements:
    - {name: flat, rpy: [0, 0, 0]}
    - {name: upside_down, rpy: [180, 0, 0]}
    - {name: on_side, rpy: [90, 0, 0]}

obstacles:
  - name: table
    xyz: [0, 0, 0]
    shapes:
      - {box: [1.10, 0.62, 0.05], xyz: [0, 0, 0.425], color: [0.55, 0.42, 0.30]}
      - {box: [0.05, 0.05, 0.40], xyz: [0.50, 0.26, 0.20], color: [0.35, 0.35, 0.38]}
      - {box: [0.05, 0.05, 0.40], xyz: [0.50, -0.26, 0.20], color: [0.35, 0.35, 0.38]}
      - {box: [0.05, 0.05, 0.40], xyz: [-0.50, 0.26, 0.20], color: [0.35, 0.35, 0.38]}
      - {box: [0.05, 0.05, 0.40], xyz: [-0.50, -0.26, 0.20], color: [0.35, 0.35, 0.38]}
  - name: divider
    xyz: [0, 0, 0.45]
    shapes:
      - {box: [0.04, 0.50, 0.16], xyz: [0, 0, 0.08], color: [0.30, 0.50, 0.70]}
  - name: column
    xyz: [0.95, 0.95, 0]
    shapes:
      - {cylinder: {radius: 0.08, length: 1.6}, xyz: [0, 0, 0.8], color: [0.6, 0.6, 0.62]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0, 0, -0.011], color: [0.8, 0.8, 0.8]}

initial:
  object: {xyz: [0.22, 0.0, 0.51]}
  resting_on: table
  arms: {left: home, right: home, far: home}

goal:
  object: {xyz: [-0.22, 0.0, 0.51], rpy: [0, 0, 180]}
  resting_on: table
  arms: {left: home, right: home, far: home}

# The 3D planner (taskanim plan; docs/plan3d.md): the 4 kg box needs two arms to move it (PUMA
# 560 rated payload 2.5 kg); two-arm assignments over the 12 locations with four IK branches each
# (shoulder and elbow; wrist not flipped): 3 arm pairs x 132 location pairs x 16 = 6,336.
plan3d:
  workspace: {min: [-0.7, -0.7, 0.45], max: [0.7, 0.7, 1.3]}
  payload: {left: 2.5, right: 2.5, far: 2.5}
  grasp_classes:
    - {name: two arms, manipulators: [left, right, far], working: 2, branches: [0, 1, 2, 3]}
