# Three general 6R arms (thesis section 4.6.1, figure 4.4): a T-shaped object passed from one
# arm to another across the cell. Written by scripts/make_plan3d_scenes.py.
# Format: docs/formats.md. Lengths in metres, angles in degrees.
name: general6r_tee
arms:
  - name: a
    urdf: ../robots/general6r.urdf
    base: {xyz: [0, -0.85, 0], rpy: [0, 0, 90]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration
  - name: b
    urdf: ../robots/general6r.urdf
    base: {xyz: [0, 0.85, 0], rpy: [0, 0, -90]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration
  - name: c
    urdf: ../robots/general6r.urdf
    base: {xyz: [-0.85, 0, 0], rpy: [0, 0, 0]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration

object:
  name: T
  mass: 1
  shapes:
    - {box: [0.07, 0.26, 0.07], xyz: [0, 0, 0], color: [0.25, 0.65, 0.35]}
    - {box: [0.26, 0.07, 0.07], xyz: [0, 0.165, 0], color: [0.25, 0.65, 0.35]}
  # 40 grasp locations: the tool frame (z = approach) in the object's frame.
  grasps:
    - {name: stem_top0, xyz: [0, -0.091, 0.035], rpy: [180, 0, 0]}
    - {name: stem_top0t, xyz: [0, -0.091, 0.035], rpy: [180, 0, 90]}
    - {name: stem_top1, xyz: [0, -0.0303, 0.035], rpy: [180, 0, 0]}
    - {name: stem_top1t, xyz: [0, -0.0303, 0.035], rpy: [180, 0, 90]}
    - {name: stem_top2, xyz: [0, 0.0303, 0.035], rpy: [180, 0, 0]}
    - {name: stem_top2t, xyz: [0, 0.0303, 0.035], rpy: [180, 0, 90]}
    - {name: stem_top3, xyz: [0, 0.091, 0.035], rpy: [180, 0, 0]}
    - {name: stem_top3t, xyz: [0, 0.091, 0.035], rpy: [180, 0, 90]}
    - {name: stem_px0, xyz: [0.035, -0.091, 0], rpy: [0, -90, 0]}
    - {name: stem_px0t, xyz: [0.035, -0.091, 0], rpy: [90, -90, 0]}
    - {name: stem_px1, xyz: [0.035, -0.0303, 0], rpy: [0, -90, 0]}
    - {name: stem_px1t, xyz: [0.035, -0.0303, 0], rpy: [90, -90, 0]}
    - {name: stem_px2, xyz: [0.035, 0.0303, 0], rpy: [0, -90, 0]}
    - {name: stem_px2t, xyz: [0.035, 0.0303, 0], rpy: [90, -90, 0]}
    - {name: stem_px3, xyz: [0.035, 0.091, 0], rpy: [0, -90, 0]}
    - {name: stem_px3t, xyz: [0.035, 0.091, 0], rpy: [90, -90, 0]}
    - {name: stem_mx0, xyz: [-0.035, -0.091, 0], rpy: [0, 90, 0]}
    - {name: stem_mx0t, xyz: [-0.035, -0.091, 0], rpy: [90, 90, 0]}
    - {name: stem_mx1, xyz: [-0.035, -0.0303, 0], rpy: [0, 90, 0]}
    - {name: stem_mx1t, xyz: [-0.035, -0.0303, 0], rpy: [90, 90, 0]}
    - {name: stem_mx2, xyz: [-0.035, 0.0303, 0], rpy: [0, 90, 0]}
    - {name: stem_mx2t, xyz: [-0.035, 0.0303, 0], rpy: [90, 90, 0]}
    - {name: stem_mx3, xyz: [-0.035, 0.091, 0], rpy: [0, 90, 0]}
    - {name: stem_mx3t, xyz: [-0.035, 0.091, 0], rpy: [90, 90, 0]}
    - {name: cross_top0, xyz: [-0.091, 0.165, 0.035], rpy: [180, 0, 0]}
    - {name: cross_top0t, xyz: [-0.091, 0.165, 0.035], rpy: [180, 0, 90]}
    - {name: cross_top1, xyz: [-0.0303, 0.165, 0.035], rpy: [180, 0, 0]}
    - {name: cross_top1t, xyz: [-0.0303, 0.165, 0.035], rpy: [180, 0, 90]}
    - {name: cross_top2, xyz: [0.0303, 0.165, 0.035], rpy: [180, 0, 0]}
    - {name: cross_top2t, xyz: [0.0303, 0.165, 0.035], rpy: [180, 0, 90]}
    - {name: cross_top3, xyz: [0.091, 0.165, 0.035], rpy: [180, 0, 0]}
    - {name: cross_top3t, xyz: [0.091, 0.165, 0.035], rpy: [180, 0, 90]}
    - {name: cross_py0, xyz: [-0.091, 0.2, 0], rpy: [90, 0, 0]}
    - {name: cross_py0t, xyz: [-0.091, 0.2, 0], rpy: [180, 0, 0]}
    - {name: cross_py1, xyz: [-0.0303, 0.2, 0], rpy: [90, 0, 0]}
    - {name: cross_py1t, xyz: [-0.0303, 0.2, 0], rpy: [180, 0, 0]}
    - {name: cross_py2, xyz: [0.0303, 0.2, 0], rpy: [90, 0, 0]}
    - {name: cross_py2t, xyz: [0.0303, 0.2, 0], rpy: [180, 0, 0]}
    - {name: cross_py3, xyz: [0.091, 0.2, 0], rpy: [90, 0, 0]}
    - {name: cross_py3t, xyz: [0.091, 0.2, 0], rpy: [180, 0, 0]}
  placements:
    - {name: flat, rpy: [0, 0, 0]}

obstacles:
  - name: start_table
    shapes:
      - {box: [0.36, 0.36, 0.04], xyz: [0.35, -0.45, 0.43], color: [0.55, 0.42, 0.3]}
      - {box: [0.05, 0.05, 0.41], xyz: [0.35, -0.45, 0.205], color: [0.35, 0.35, 0.38]}
  - name: goal_table
    shapes:
      - {box: [0.36, 0.36, 0.04], xyz: [0.35, 0.45, 0.43], color: [0.55, 0.42, 0.3]}
      - {box: [0.05, 0.05, 0.41], xyz: [0.35, 0.45, 0.205], color: [0.35, 0.35, 0.38]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0, 0, -0.011], color: [0.8, 0.8, 0.8]}

initial:
  object: {xyz: [0.35, -0.5, 0.485], rpy: [0, 0, 0]}
  resting_on: start_table
  arms: {a: home, b: home, c: home}

goal:
  object: {xyz: [0.35, 0.4, 0.485], rpy: [0, 0, 90]}
  resting_on: goal_table
  arms: {a: home, b: home, c: home}

plan3d:
  workspace: {min: [-0.4, -0.8, 0.3], max: [0.9, 0.8, 1.2]}
  payload: {a: 2, b: 2, c: 2}   # one arm carries the 1 kg T
  grasp_classes:
    - {name: one arm, manipulators: [a, b, c], working: 1, branches: [0, 1]}

view:
  eye: [2.4, -2, 1.8]
  target: [0.2, 0, 0.6]
  caption: "Three general 6R arms pass a T-shaped object from one to another"
