# Thesis section 5.5.2, case 2 with the friction model: the same arm, payload and path as
# payload_rigid.yaml, with the no-slip bounds of eq. 5.9 imposed at every grid point: 20 N per
# finger, mu 0.9, alpha 4.2.
description: planar3 carrying a 1 kg payload without slipping (thesis 0.630 s)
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
  no_slip: true
  friction: {mu: 0.9, alpha: 4.2, finger_force: 20, fingers: 2}
