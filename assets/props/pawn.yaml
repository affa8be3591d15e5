# A chess pawn, 3.2 cm across its base, 4.5 cm tall. Frame: origin at the centre of its base, z up.
name: pawn
description: chess pawn, 4.5 cm
density: 700
shapes:
  - {mesh: pawn.obj, color: [0.92, 0.90, 0.84]}
placements:
  - {name: upright, rpy: [0, 0, 0]}
frames:
  head: {xyz: [0, 0, 0.045]}
# Round: the same turned by any angle about its vertical axis.
symmetry:
  - {axis: z, turns: continuous}
