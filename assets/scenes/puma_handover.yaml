# Three PUMA 560 arms (thesis section 4.6.2): a light box handed from one arm to another across
# the workspace, from the left table to the right one; no single arm reaches both.
# Format: docs/formats.md. Lengths in metres, angles in degrees.
name: puma_handover

arms:
  - name: left
    urdf: ../robots/puma560.urdf
    base: {xyz: [0.0, -0.95, 0.0], rpy: [0, 0, 90]}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0]      # standing vertical: the non-obstructive configuration
  - name: right
    urdf: ../robots/puma560.urdf
    base: {xyz: [0.0, 0.95, 0.0], rpy: [0, 0, -90]}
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
  mass: 1.0
  shapes:
    - box: [0.16, 0.12, 0.12]
      color: [0.20, 0.55, 0.85]
  # The gripper's tool frame (z = approach) in the box's frame: three on top, and two on each
  # side face given twice, turned a quarter turn about the approach.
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
      - {box: [0.40, 0.40, 0.05], xyz: [0.35, -0.55, 0.375], color: [0.55, 0.42, 0.30]}
      - {box: [0.05, 0.05, 0.35], xyz: [0.35, -0.55, 0.175], color: [0.35, 0.35, 0.38]}
  - name: right_table
    shapes:
      - {box: [0.40, 0.40, 0.05], xyz: [0.35, 0.55, 0.375], color: [0.55, 0.42, 0.30]}
      - {box: [0.05, 0.05, 0.35], xyz: [0.35, 0.55, 0.175], color: [0.35, 0.35, 0.38]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0, 0, -0.011], color: [0.8, 0.8, 0.8]}

initial:
  object: {xyz: [0.35, -0.55, 0.46]}
  resting_on: left_table
  arms: {left: home, right: home, far: home}

goal:
  object: {xyz: [0.35, 0.55, 0.46]}
  resting_on: right_table
  arms: {left: home, right: home, far: home}

plan3d:
  workspace: {min: [-0.6, -1.0, 0.3], max: [1.0, 1.0, 1.4]}
  payload: {left: 2.5, right: 2.5, far: 2.5}
  grasp_classes:
    - {name: one arm, manipulators: [left, right, far], working: 1}

view:
  eye: [2.8, -2.6, 2.0]
  target: [0.1, 0.0, 0.6]
  caption: "Three PUMA 560 arms hand a light box across the workspace"
