# Three general 6R arms (thesis section 4.6.1, figure 4.5): a giant wheel on its axle turned one
# and a quarter turns. All three arms turn it; no arm can follow it all the way round, so on the
# way they let go and take other handles while the axle holds the wheel (a static grasp with no
# arms). Written by scripts/make_plan3d_scenes.py. Format: docs/formats.md. Lengths in metres,
# angles in degrees.
name: general6r_wheel
arms:
  - name: a
    urdf: ../robots/general6r.urdf
    base: {xyz: [-0.5, -0.65, 0], rpy: [0, 0, 90]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration
  - name: b
    urdf: ../robots/general6r.urdf
    base: {xyz: [0, -0.8, 0], rpy: [0, 0, 90]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration
  - name: c
    urdf: ../robots/general6r.urdf
    base: {xyz: [0.5, -0.65, 0], rpy: [0, 0, 90]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration

object:
  name: wheel
  mass: 10
  shapes:
    - {cylinder: {radius: 0.3, length: 0.04}, color: [0.75, 0.2, 0.18]}
    - {box: [0.04, 0.04, 0.08], xyz: [0.24, 0, 0.06], color: [0.35, 0.35, 0.38]}
    - {box: [0.04, 0.04, 0.08], xyz: [0, 0.24, 0.06], color: [0.35, 0.35, 0.38]}
    - {box: [0.04, 0.04, 0.08], xyz: [-0.24, 0, 0.06], color: [0.35, 0.35, 0.38]}
    - {box: [0.04, 0.04, 0.08], xyz: [0, -0.24, 0.06], color: [0.35, 0.35, 0.38]}
  # 4 grasp locations: the tool frame (z = approach, into the handle's tip) in the wheel's frame.
  grasps:
    - {name: handle0, xyz: [0.24, 0, 0.1], rpy: [180, 0, 0]}
    - {name: handle1, xyz: [0, 0.24, 0.1], rpy: [180, 0, 90]}
    - {name: handle2, xyz: [-0.24, 0, 0.1], rpy: [180, 0, 180]}
    - {name: handle3, xyz: [0, -0.24, 0.1], rpy: [180, 0, 270]}
  # On its axle: it only turns about its own z axis, and stays put when no arm holds it.
  mounted: {on: axle, axis: [0, 0, 1]}

obstacles:
  - name: axle
    shapes:
      - {cylinder: {radius: 0.025, length: 0.34}, xyz: [0, 0.02, 0.8], rpy: [90, 0, 0], color: [0.35, 0.35, 0.38]}
      - {box: [0.1, 0.1, 0.85], xyz: [0, 0.21, 0.425], color: [0.35, 0.35, 0.38]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0, 0, -0.011], color: [0.8, 0.8, 0.8]}

initial:
  object: {xyz: [0, -0.15, 0.8], rpy: [90, 0, 0]}
  resting_on: axle
  arms: {a: home, b: home, c: home}

goal:
  turned: 450     # one and a quarter turns about the axle; the goal pose follows
  resting_on: axle
  arms: {a: home, b: home, c: home}

plan3d:
  workspace: {min: [-0.6, -0.6, 0.3], max: [0.6, 0.3, 1.3]}
  grasp_classes:
    # The wheel needs all three arms to turn it (the thesis's class); the axle bears its weight.
    - {name: three arms, manipulators: [a, b, c], working: 3, branches: [0, 1], kind: motion}

view:
  eye: [1.6, -2.8, 1.9]
  target: [0, -0.2, 0.7]
  caption: "Three general 6R arms turn a giant wheel one and a quarter turns"
