# Two SCARA arms above a floor with cylindrical posts (thesis section 3.9, figures 3.4-3.6): the
# arms carry a bar from the left of the workspace to the right and turn it a quarter turn, both
# holding it, regrasping where the posts are in the way. The links pass above the bar; the posts are taller than the arms.
# Format: docs/formats.md (the plan2d: section configures the 2D planner). Angles in degrees.
name: scara_2d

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
  - name: post_a
    xyz: [-0.19, 0.69, 0.5]
    shapes: [{cylinder: {radius: 0.05, length: 1.0}, color: [0.6, 0.6, 0.62]}]
  - name: post_b
    xyz: [0.17, 0.70, 0.5]
    shapes: [{cylinder: {radius: 0.04, length: 1.0}, color: [0.6, 0.6, 0.62]}]
  - name: post_c
    xyz: [0.11, 0.55, 0.5]
    shapes: [{cylinder: {radius: 0.05, length: 1.0}, color: [0.6, 0.6, 0.62]}]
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
  obstacles: [post_a, post_b, post_c]
  grasps: [end, middle, front]
  # 200 x 200 workspace nodes 1 cm apart, 128 rotations, 128 steps per arm joint (0.0491 rad).
  workspace: {origin: [-1.0, -0.4], spacing: 0.01, cells: [200, 200]}
  rotations: 128
  arm_steps: 128
  control_point: [0, 0]
  rotation_weight: 1.0

view:
  projection: top
  caption: "Two SCARA arms carry the bar past the posts (thesis fig. 3.4)"
