# Two general 6R arms carry a long bar 40 cm along its length, farther than either can follow
# it holding one place: on the way arm a's hand slides along the bar to the next grasp location
# while b holds it still (sliding grasps, thesis section 4.4). Written by
# scripts/make_plan3d_scenes.py. Format: docs/formats.md. Lengths in metres, angles in degrees.
name: general6r_slide
arms:
  - name: a
    urdf: ../robots/general6r.urdf
    base: {xyz: [0, -0.75, 0], rpy: [0, 0, 90]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration
  - name: b
    urdf: ../robots/general6r.urdf
    base: {xyz: [0, 0.75, 0], rpy: [0, 0, -90]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration

object:
  name: bar
  mass: 3
  shapes:
    - {box: [0.07, 0.62, 0.07], xyz: [0, 0, 0], color: [0.85, 0.75, 0.2]}
  # 13 grasp locations: the tool frame (z = approach) in the object's frame.
  grasps:
    - {name: top0, xyz: [0, -0.27, 0.035], rpy: [180, 0, 90]}
    - {name: top1, xyz: [0, -0.225, 0.035], rpy: [180, 0, 90]}
    - {name: top2, xyz: [0, -0.18, 0.035], rpy: [180, 0, 90]}
    - {name: top3, xyz: [0, -0.135, 0.035], rpy: [180, 0, 90]}
    - {name: top4, xyz: [0, -0.09, 0.035], rpy: [180, 0, 90]}
    - {name: top5, xyz: [0, -0.045, 0.035], rpy: [180, 0, 90]}
    - {name: top6, xyz: [0, 0, 0.035], rpy: [180, 0, 90]}
    - {name: top7, xyz: [0, 0.045, 0.035], rpy: [180, 0, 90]}
    - {name: top8, xyz: [0, 0.09, 0.035], rpy: [180, 0, 90]}
    - {name: top9, xyz: [0, 0.135, 0.035], rpy: [180, 0, 90]}
    - {name: top10, xyz: [0, 0.18, 0.035], rpy: [180, 0, 90]}
    - {name: top11, xyz: [0, 0.225, 0.035], rpy: [180, 0, 90]}
    - {name: top12, xyz: [0, 0.27, 0.035], rpy: [180, 0, 90]}
  placements:
    - {name: flat, rpy: [0, 0, 0]}

obstacles:
  - name: stands
    shapes:
      - {box: [0.2, 0.2, 0.04], xyz: [0.25, -0.2, 0.48], color: [0.55, 0.42, 0.3]}
      - {box: [0.05, 0.05, 0.46], xyz: [0.25, -0.2, 0.23], color: [0.35, 0.35, 0.38]}
      - {box: [0.2, 0.2, 0.04], xyz: [0.25, 0.2, 0.48], color: [0.55, 0.42, 0.3]}
      - {box: [0.05, 0.05, 0.46], xyz: [0.25, 0.2, 0.23], color: [0.35, 0.35, 0.38]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0, 0, -0.011], color: [0.8, 0.8, 0.8]}

initial:
  object: {xyz: [0.25, -0.15, 0.535], rpy: [0, 0, 0]}
  resting_on: stands
  arms: {a: home, b: home}

goal:
  object: {xyz: [0.25, 0.25, 0.535], rpy: [0, 0, 0]}
  resting_on: stands
  arms: {a: home, b: home}

plan3d:
  sliding: {distance: 0.05, angle: 1}   # a hand may slide to the next location along the bar
  workspace: {min: [-0.5, -0.7, 0.3], max: [0.9, 0.7, 1.3]}
  payload: {a: 3.2, b: 3.2}   # one arm holds the 3 kg bar still, two move it
  grasp_classes:
    - {name: two arms, manipulators: [a, b], working: 2, branches: [0]}

view:
  eye: [2.4, -1.8, 1.9]
  target: [0.2, 0, 0.7]
  caption: "Two general 6R arms carry a bar along its length, one hand sliding"
