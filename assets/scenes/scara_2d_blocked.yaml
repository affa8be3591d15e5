# The arms of scara_2d.yaml with a row of low bollards across the floor between the start and the
# goal: the links and tools pass above them and the arms reach the bar on both sides, but the bar
# itself cannot cross. The planner explores every object configuration it can reach and reports
# that the goal is not among them. Format: docs/formats.md.
name: scara_2d_blocked

arms:
  - name: left
    urdf: ../robots/scara.urdf
    base: {xyz: [-0.2, 0.0, 0.0]}
    end_effector: tool
    ik: scara
    home: [160, 15, 0, 0]
  - name: right
    urdf: ../robots/scara.urdf
    base: {xyz: [0.2, 0.0, 0.0]}
    end_effector: tool
    ik: scara
    home: [20, -15, 0, 0]

object:
  name: bar
  mass: 1.0
  shapes:
    - box: [0.40, 0.06, 0.16]
      color: [0.20, 0.45, 0.80]
  # Grasp locations on the top face: the tool frame upright (the quill comes straight down).
  grasps:
    - {name: end,    xyz: [-0.15, 0, 0.08]}
    - {name: middle, xyz: [0.0, 0, 0.08]}
    - {name: front,  xyz: [0.15, 0, 0.08]}
  placements:
    - {name: flat, rpy: [0, 0, 0]}

obstacles:
  - name: bollard_1
    xyz: [0.0, -0.30, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_2
    xyz: [0.0, -0.22, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_3
    xyz: [0.0, -0.14, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_4
    xyz: [0.0, -0.06, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_5
    xyz: [0.0, 0.02, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_6
    xyz: [0.0, 0.10, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_7
    xyz: [0.0, 0.18, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_8
    xyz: [0.0, 0.26, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_9
    xyz: [0.0, 0.34, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_10
    xyz: [0.0, 0.42, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_11
    xyz: [0.0, 0.50, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_12
    xyz: [0.0, 0.58, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_13
    xyz: [0.0, 0.66, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_14
    xyz: [0.0, 0.74, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_15
    xyz: [0.0, 0.82, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_16
    xyz: [0.0, 0.90, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_17
    xyz: [0.0, 0.98, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: bollard_18
    xyz: [0.0, 1.06, 0.05]
    shapes: [{cylinder: {radius: 0.04, length: 0.1}, color: [0.85, 0.7, 0.2]}]
  - name: floor
    shapes:
      - {box: [3, 3, 0.02], xyz: [0, 0, -0.011], color: [0.8, 0.8, 0.8]}

initial:
  object: {xyz: [-0.25, 0.45, 0.08]}
  resting_on: floor
  arms: {left: home, right: home}

goal:
  object: {xyz: [0.25, 0.45, 0.08], rpy: [0, 0, 90]}
  resting_on: floor
  arms: {left: home, right: home}

plan2d:
  arms: [left, right]
  joints: [shoulder, elbow]
  # Footprints of the links: capsules around the joint axes (the URDF links have rounded ends).
  link_radius: [0.06, 0.05]
  # The wrist and quill pass at the upper arm's height: they must keep off the arm's own upper
  # arm when the elbow folds.
  wrist_radius: 0.035
  obstacles: []
  # A row of bollards, 10 cm high: the arms pass above them, the bar cannot.
  low_obstacles: [bollard_1, bollard_2, bollard_3, bollard_4, bollard_5, bollard_6, bollard_7, bollard_8, bollard_9, bollard_10, bollard_11, bollard_12, bollard_13, bollard_14, bollard_15, bollard_16, bollard_17, bollard_18]
  grasps: [end, middle, front]
  # 200 x 200 workspace nodes 1 cm apart, 128 rotations, 128 steps per arm joint (0.0491 rad).
  workspace: {origin: [-1.0, -0.4], spacing: 0.01, cells: [200, 200]}
  rotations: 128
  arm_steps: 128
  control_point: [0, 0]
  rotation_weight: 1.0

view:
  projection: top
  caption: "Bollards across the floor: no manipulation path exists"
