# A Franka Emika Panda (7 joints, numeric IK, a mimic finger: assets/robots/panda.urdf) on an
# open table moves a small box 50 cm to its left and turns it a quarter turn on the way. A
# redundant arm with no closed form: the planner's arm IK is the numeric solver.
# Format: docs/formats.md; the robot: docs/robots.md.
name: panda_box

arms:
  - name: panda
    urdf: ../robots/panda.urdf
    end_effector: panda_hand_tcp
    ik: auto
    # Franka's "ready" pose, the hand open (each finger 4 cm out).
    home: [0, -45, 0, -135, 0, 90, 45, 0.04]

object:
  name: box
  mass: 0.3
  shapes:
    - {box: [0.05, 0.05, 0.06], color: [0.90, 0.55, 0.15]}
  # The hand's frame (z the approach, the fingers closing along y) in the box's frame: from
  # above at four turns, the pads' centre 2 cm below the top; from each side, level.
  grasps:
    - {name: top_0,    xyz: [0, 0, 0.01], rpy: [180, 0, 0]}
    - {name: top_90,   xyz: [0, 0, 0.01], rpy: [180, 0, 90]}
    - {name: top_180,  xyz: [0, 0, 0.01], rpy: [180, 0, 180]}
    - {name: top_270,  xyz: [0, 0, 0.01], rpy: [180, 0, -90]}
    - {name: side_px,  xyz: [0.005, 0, 0.005],  rpy: [0, -90, 0]}
    - {name: side_mx,  xyz: [-0.005, 0, 0.005], rpy: [0, 90, 0]}
    - {name: side_py,  xyz: [0, 0.005, 0.005],  rpy: [90, 0, 0]}
    - {name: side_my,  xyz: [0, -0.005, 0.005], rpy: [-90, 0, 0]}
  placements:
    - {name: upright, rpy: [0, 0, 0]}

obstacles:
  - name: table
    shapes:
      - {box: [1.2, 1.4, 0.04], xyz: [0.35, 0, -0.02], color: [0.62, 0.50, 0.38]}

initial:
  object: {xyz: [0.45, -0.25, 0.03]}
  resting_on: table
  arms: {panda: home}

goal:
  object: {xyz: [0.45, 0.25, 0.03], rpy: [0, 0, 90]}
  resting_on: table
  arms: {panda: home}

plan3d:
  workspace: {min: [-0.35, -0.75, 0.0], max: [0.9, 0.75, 0.9]}
  payload: {panda: 3.0}
  grasp_classes:
    - {name: one arm, manipulators: [panda], working: 1}

view:
  eye: [1.6, -1.2, 1.0]
  target: [0.35, 0.0, 0.2]
  caption: "A Franka Panda turns a small box a quarter turn as it moves it"
