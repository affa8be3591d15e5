# Three general 6R arms (thesis section 4.6.1, figure 4.2): a long bar turned half a turn
# about the vertical and set back on its stands, so that the arms' grasp locations swap ends;
# the change of grasp goes through intermediate grasp assignments. Written by
# scripts/make_plan3d_scenes.py. Format: docs/formats.md. Lengths in metres, angles in degrees.
name: general6r_bar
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
  - name: c
    urdf: ../robots/general6r.urdf
    base: {xyz: [-0.8, 0, 0], rpy: [0, 0, 0]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration

object:
  name: bar
  mass: 3
  shapes:
    - {box: [0.07, 0.62, 0.07], xyz: [0, 0, 0], color: [0.85, 0.75, 0.2]}
  # 24 grasp locations: the tool frame (z = approach) in the object's frame.
  grasps:
    - {name: bar_top0, xyz: [0, -0.217, 0.035], rpy: [180, 0, 0]}
    - {name: bar_top0t, xyz: [0, -0.217, 0.035], rpy: [180, 0, 90]}
    - {name: bar_top1, xyz: [0, 0, 0.035], rpy: [180, 0, 0]}
    - {name: bar_top1t, xyz: [0, 0, 0.035], rpy: [180, 0, 90]}
    - {name: bar_top2, xyz: [0, 0.217, 0.035], rpy: [180, 0, 0]}
    - {name: bar_top2t, xyz: [0, 0.217, 0.035], rpy: [180, 0, 90]}
    - {name: bar_bottom0, xyz: [0, -0.217, -0.035], rpy: [0, 0, 0]}
    - {name: bar_bottom0t, xyz: [0, -0.217, -0.035], rpy: [0, 0, 90]}
    - {name: bar_bottom1, xyz: [0, 0, -0.035], rpy: [0, 0, 0]}
    - {name: bar_bottom1t, xyz: [0, 0, -0.035], rpy: [0, 0, 90]}
    - {name: bar_bottom2, xyz: [0, 0.217, -0.035], rpy: [0, 0, 0]}
    - {name: bar_bottom2t, xyz: [0, 0.217, -0.035], rpy: [0, 0, 90]}
    - {name: bar_px0, xyz: [0.035, -0.217, 0], rpy: [0, -90, 0]}
    - {name: bar_px0t, xyz: [0.035, -0.217, 0], rpy: [90, -90, 0]}
    - {name: bar_px1, xyz: [0.035, 0, 0], rpy: [0, -90, 0]}
    - {name: bar_px1t, xyz: [0.035, 0, 0], rpy: [90, -90, 0]}
    - {name: bar_px2, xyz: [0.035, 0.217, 0], rpy: [0, -90, 0]}
    - {name: bar_px2t, xyz: [0.035, 0.217, 0], rpy: [90, -90, 0]}
    - {name: bar_mx0, xyz: [-0.035, -0.217, 0], rpy: [0, 90, 0]}
    - {name: bar_mx0t, xyz: [-0.035, -0.217, 0], rpy: [90, 90, 0]}
    - {name: bar_mx1, xyz: [-0.035, 0, 0], rpy: [0, 90, 0]}
    - {name: bar_mx1t, xyz: [-0.035, 0, 0], rpy: [90, 90, 0]}
    - {name: bar_mx2, xyz: [-0.035, 0.217, 0], rpy: [0, 90, 0]}
    - {name: bar_mx2t, xyz: [-0.035, 0.217, 0], rpy: [90, 90, 0]}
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
  object: {xyz: [0.25, 0, 0.535], rpy: [0, 0, 0]}
  resting_on: stands
  arms: {a: home, b: home, c: home}

goal:
  object: {xyz: [0.25, 0, 0.535], rpy: [0, 0, 180]}
  resting_on: stands
  arms: {a: home, b: home, c: home}

plan3d:
  workspace: {min: [-0.5, -0.7, 0.3], max: [0.9, 0.7, 1.3]}
  payload: {a: 3.2, b: 3.2, c: 3.2}   # one arm holds the 3 kg bar still, two move it
  grasp_classes:
    - {name: two arms, manipulators: [a, b, c], working: 2, branches: [0]}

view:
  eye: [2.4, -1.8, 1.9]
  target: [0.2, 0, 0.7]
  caption: "Three general 6R arms turn a long bar, swapping their grasps"
