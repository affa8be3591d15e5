# Thesis section 5.5.2, case 2 without the friction model: the table 5.1 arm carries a 1 kg
# payload (0.0267 kg m^2) rigidly along the path of figure 5.6. The grasp's wrench is computed
# and reported against the friction bounds of eq. 5.9, but not imposed.
description: planar3 with a rigidly attached 1 kg payload (thesis 0.473 s, friction violated)
arms:
  - name: arm
    urdf: ../robots/planar3.urdf
    path: fig5_6_path.csv
payload:
  link: tool
  # Contact frame at the fingertips' centre: z normal to the finger pads, out of the arm's plane.
  rpy: [90, 0, 0]
  mass: 1.0
  center: [0, 0, 0]
  inertia: [0.01335, 0.01335, 0.0267]   # about z (the in-plane rotation): 0.0267 kg m^2
  no_slip: false
  friction: {mu: 0.9, alpha: 4.2, finger_force: 20, fingers: 2}
