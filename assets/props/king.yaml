# A chess king, 4 cm across its base, 9.4 cm tall. Frame: origin at the centre of its base, z up.
name: king
description: chess king, 9.4 cm
density: 700
shapes:
  - {mesh: king.obj, color: [0.92, 0.90, 0.84]}
placements:
  - {name: upright, rpy: [0, 0, 0]}
frames:
  crown: {xyz: [0, 0, 0.094]}
# Round: the same turned by any angle about its vertical axis.
symmetry:
  - {axis: z, turns: continuous}
