# Thesis section 5.5.3, case 3: two table 5.1 arms hold a 3 kg bar (0.0299 kg m^2) at its ends
# and carry it along the path of figure 5.16 (built by scripts/make_timing_paths.py). The
# torques are control-consistent (operational space formulation, virtual linkage with zero
# internal forces and moments) and the grasps must not slip: mu 0.905, 50 N of normal force,
# which gives the thesis's friction limit of +-32 N on the x and y shear (0.707 * 0.905 * 50).
description: two planar3 arms carrying a 3 kg bar (thesis 0.809 s)
arms:
  - name: left
    urdf: ../robots/planar3.urdf
    path: closed_chain_left.csv
  - name: right
    urdf: ../robots/planar3.urdf
    xyz: [1.8, 0, 0]
    rpy: [0, 0, 180]
    path: closed_chain_right.csv
object:
  mass: 3.0
  inertia: [0.01495, 0.0299, 0.01495]   # about y (normal to the arms' plane): 0.0299 kg m^2
  no_slip: true
  grasps:
    - arm: left
      link: tool
      in_link: {rpy: [90, 0, 0]}
      in_object: {xyz: [-0.2, 0, 0], rpy: [90, 0, 0]}
      friction: {mu: 0.905, finger_force: 50, fingers: 1}
    - arm: right
      link: tool
      in_link: {rpy: [90, 0, 0]}
      in_object: {xyz: [0.2, 0, 0], rpy: [90, 0, 180]}
      friction: {mu: 0.905, finger_force: 50, fingers: 1}
