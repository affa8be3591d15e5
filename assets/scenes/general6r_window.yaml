# Three general 6R arms (thesis section 4.6.1, figure 4.3): an L-shaped object taken through the
# window of the central wall. It needs two arms to move it; on the far side the third arm takes
# hold while one of the first two keeps holding. Written by scripts/make_plan3d_scenes.py.
# Format: docs/formats.md. Lengths in metres, angles in degrees.
name: general6r_window
arms:
  - name: a
    urdf: ../robots/general6r.urdf
    base: {xyz: [0, -0.75, 0], rpy: [0, 0, 90]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration
  - name: b
    urdf: ../robots/general6r.urdf
    base: {xyz: [-0.7, 0.3, 0], rpy: [0, 0, 0]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration
  - name: c
    urdf: ../robots/general6r.urdf
    base: {xyz: [0.7, 0.3, 0], rpy: [0, 0, 180]}
    end_effector: tool
    ik: numeric
    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration

object:
  name: L
  mass: 3
  shapes:
    - {box: [0.36, 0.07, 0.07], xyz: [0, 0, 0], color: [0.9, 0.5, 0.15]}
    - {box: [0.07, 0.18, 0.07], xyz: [0.145, 0.125, 0], color: [0.9, 0.5, 0.15]}
  # 64 grasp locations: the tool frame (z = approach) in the object's frame.
  grasps:
    - {name: leg_top0, xyz: [-0.126, 0, 0.035], rpy: [180, 0, 0]}
    - {name: leg_top0t, xyz: [-0.126, 0, 0.035], rpy: [180, 0, 90]}
    - {name: leg_top1, xyz: [-0.042, 0, 0.035], rpy: [180, 0, 0]}
    - {name: leg_top1t, xyz: [-0.042, 0, 0.035], rpy: [180, 0, 90]}
    - {name: leg_top2, xyz: [0.042, 0, 0.035], rpy: [180, 0, 0]}
    - {name: leg_top2t, xyz: [0.042, 0, 0.035], rpy: [180, 0, 90]}
    - {name: leg_top3, xyz: [0.126, 0, 0.035], rpy: [180, 0, 0]}
    - {name: leg_top3t, xyz: [0.126, 0, 0.035], rpy: [180, 0, 90]}
    - {name: leg_bottom0, xyz: [-0.126, 0, -0.035], rpy: [0, 0, 0]}
    - {name: leg_bottom0t, xyz: [-0.126, 0, -0.035], rpy: [0, 0, 90]}
    - {name: leg_bottom1, xyz: [-0.042, 0, -0.035], rpy: [0, 0, 0]}
    - {name: leg_bottom1t, xyz: [-0.042, 0, -0.035], rpy: [0, 0, 90]}
    - {name: leg_bottom2, xyz: [0.042, 0, -0.035], rpy: [0, 0, 0]}
    - {name: leg_bottom2t, xyz: [0.042, 0, -0.035], rpy: [0, 0, 90]}
    - {name: leg_bottom3, xyz: [0.126, 0, -0.035], rpy: [0, 0, 0]}
    - {name: leg_bottom3t, xyz: [0.126, 0, -0.035], rpy: [0, 0, 90]}
    - {name: leg_py0, xyz: [-0.126, 0.035, 0], rpy: [90, 0, 0]}
    - {name: leg_py0t, xyz: [-0.126, 0.035, 0], rpy: [180, 0, 0]}
    - {name: leg_py1, xyz: [-0.042, 0.035, 0], rpy: [90, 0, 0]}
    - {name: leg_py1t, xyz: [-0.042, 0.035, 0], rpy: [180, 0, 0]}
    - {name: leg_py2, xyz: [0.042, 0.035, 0], rpy: [90, 0, 0]}
    - {name: leg_py2t, xyz: [0.042, 0.035, 0], rpy: [180, 0, 0]}
    - {name: leg_py3, xyz: [0.126, 0.035, 0], rpy: [90, 0, 0]}
    - {name: leg_py3t, xyz: [0.126, 0.035, 0], rpy: [180, 0, 0]}
    - {name: leg_my0, xyz: [-0.126, -0.035, 0], rpy: [-90, 0, 0]}
    - {name: leg_my0t, xyz: [-0.126, -0.035, 0], rpy: [0, 0, 0]}
    - {name: leg_my1, xyz: [-0.042, -0.035, 0], rpy: [-90, 0, 0]}
    - {name: leg_my1t, xyz: [-0.042, -0.035, 0], rpy: [0, 0, 0]}
    - {name: leg_my2, xyz: [0.042, -0.035, 0], rpy: [-90, 0, 0]}
    - {name: leg_my2t, xyz: [0.042, -0.035, 0], rpy: [0, 0, 0]}
    - {name: leg_my3, xyz: [0.126, -0.035, 0], rpy: [-90, 0, 0]}
    - {name: leg_my3t, xyz: [0.126, -0.035, 0], rpy: [0, 0, 0]}
    - {name: foot_top0, xyz: [0.145, 0.062, 0.035], rpy: [180, 0, 0]}
    - {name: foot_top0t, xyz: [0.145, 0.062, 0.035], rpy: [180, 0, 90]}
    - {name: foot_top1, xyz: [0.145, 0.104, 0.035], rpy: [180, 0, 0]}
    - {name: foot_top1t, xyz: [0.145, 0.104, 0.035], rpy: [180, 0, 90]}
    - {name: foot_top2, xyz: [0.145, 0.146, 0.035], rpy: [180, 0, 0]}
    - {name: foot_top2t, xyz: [0.145, 0.146, 0.035], rpy: [180, 0, 90]}
    - {name: foot_top3, xyz: [0.145, 0.188, 0.035], rpy: [180, 0, 0]}
    - {name: foot_top3t, xyz: [0.145, 0.188, 0.035], rpy: [180, 0, 90]}
    - {name: foot_bottom0, xyz: [0.145, 0.062, -0.035], rpy: [0, 0, 0]}
    - {name: foot_bottom0t, xyz: [0.145, 0.062, -0.035], rpy: [0, 0, 90]}
    - {name: foot_bottom1, xyz: [0.145, 0.104, -0.035], rpy: [0, 0, 0]}
    - {name: foot_bottom1t, xyz: [0.145, 0.104, -0.035], rpy: [0, 0, 90]}
    - {name: foot_bottom2, xyz: [0.145, 0.146, -0.035], rpy: [0, 0, 0]}
    - {name: foot_bottom2t, xyz: [0.145, 0.146, -0.035], rpy: [0, 0, 90]}
    - {name: foot_bottom3, xyz: [0.145, 0.188, -0.035], rpy: [0, 0, 0]}
    - {name: foot_bottom3t, xyz: [0.145, 0.188, -0.035], rpy: [0, 0, 90]}
    - {name: foot_px0, xyz: [0.18, 0.062, 0], rpy: [0, -90, 0]}
    - {name: foot_px0t, xyz: [0.18, 0.062, 0], rpy: [90, -90, 0]}
    - {name: foot_px1, xyz: [0.18, 0.104, 0], rpy: [0, -90, 0]}
    - {name: foot_px1t, xyz: [0.18, 0.104, 0], rpy: [90, -90, 0]}
    - {name: foot_px2, xyz: [0.18, 0.146, 0], rpy: [0, -90, 0]}
    - {name: foot_px2t, xyz: [0.18, 0.146, 0], rpy: [90, -90, 0]}
    - {name: foot_px3, xyz: [0.18, 0.188, 0], rpy: [0, -90, 0]}
    - {name: foot_px3t, xyz: [0.18, 0.188, 0], rpy: [90, -90, 0]}
    - {name: foot_mx0, xyz: [0.11, 0.062, 0], rpy: [0, 90, 0]}
    - {name: foot_mx0t, xyz: [0.11, 0.062, 0], rpy: [90, 90, 0]}
    - {name: foot_mx1, xyz: [0.11, 0.104, 0], rpy: [0, 90, 0]}
    - {name: foot_mx1t, xyz: [0.11, 0.104, 0], rpy: [90, 90, 0]}
    - {name: foot_mx2, xyz: [0.11, 0.146, 0], rpy: [0, 90, 0]}
    - {name: foot_mx2t, xyz: [0.11, 0.146, 0], rpy: [90, 90, 0]}
    - {name: foot_mx3, xyz: [0.11, 0.188, 0], rpy: [0, 90, 0]}
    - {name: foot_mx3t, xyz: [0.11, 0.188, 0], rpy: [90, 90, 0]}
  placements:
    - {name: flat, rpy: [0, 0, 0]}

obstacles:
  - name: wall
    shapes:
      - {box: [0.08, 1, 0.62], xyz: [0, 0.1, 0.31], color: [0.3, 0.5, 0.7]}
      - {box: [0.08, 1, 0.4], xyz: [0, 0.1, 1.22], color: [0.3, 0.5, 0.7]}
      - {box: [0.08, 0.2, 0.4], xyz: [0, -0.3, 0.82], color: [0.3, 0.5, 0.7]}
      - {box: [0.08, 0.2, 0.4], xyz: [0, 0.5, 0.82], color: [0.3, 0.5, 0.7]}
  - name: near_table
    shapes:
      - {box: [0.36, 0.36, 0.04], xyz: [-0.4, -0.05, 0.53], color: [0.55, 0.42, 0.3]}
      - {box: [0.05, 0.05, 0.51], xyz: [-0.4, -0.05, 0.255], color: [0.35, 0.35, 0.38]}
  - name: far_table
    shapes:
      - {box: [0.36, 0.36, 0.04], xyz: [0.4, -0.05, 0.53], color: [0.55, 0.42, 0.3]}
      - {box: [0.05, 0.05, 0.51], xyz: [0.4, -0.05, 0.255], color: [0.35, 0.35, 0.38]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0, 0, -0.011], color: [0.8, 0.8, 0.8]}

initial:
  object: {xyz: [-0.4, -0.1, 0.585], rpy: [0, 0, 0]}
  resting_on: near_table
  arms: {a: home, b: home, c: home}

goal:
  object: {xyz: [0.4, -0.1, 0.585], rpy: [0, 0, 0]}
  resting_on: far_table
  arms: {a: home, b: home, c: home}

plan3d:
  workspace: {min: [-0.8, -0.8, 0.3], max: [0.8, 0.8, 1.3]}
  payload: {a: 3.2, b: 3.2, c: 3.2}   # one arm holds the 3 kg L still, two move it
  grasp_classes:
    - {name: two arms, manipulators: [a, b, c], working: 2, branches: [0]}

view:
  eye: [1.9, -2.6, 2]
  target: [0, 0, 0.7]
  caption: "Three general 6R arms take an L-shaped object through the window"
