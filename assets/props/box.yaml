# A closed cardboard box, 30 x 20 x 15 cm. Frame: origin at the centre of its base, z up.
name: box
description: closed cardboard box, 30 x 20 x 15 cm
mass: 1.2
shapes:
  - {box: [0.30, 0.20, 0.15], xyz: [0, 0, 0.075], color: [0.70, 0.54, 0.34]}
placements:
  - {name: flat, rpy: [0, 0, 0]}
frames:
  top: {xyz: [0, 0, 0.15]}
# The same after a half turn about the vertical, or upside down.
symmetry:
  - {axis: z, turns: 2}
  - {axis: x, through: [0, 0, 0.075], turns: 2}
