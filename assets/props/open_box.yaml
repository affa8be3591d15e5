# An open box, 30 x 22 x 14 cm outside, 1 cm walls, no lid: what the toy robot is lifted out
# of. Frame: origin at the centre of its base, z up.
name: open_box
description: open cardboard box without a lid, 30 x 22 x 14 cm, 1 cm walls
mass: 0.45
shapes:
  - {box: [0.30, 0.22, 0.01], xyz: [0, 0, 0.005], color: [0.70, 0.54, 0.34]}       # bottom
  - {box: [0.01, 0.22, 0.14], xyz: [0.145, 0, 0.07], color: [0.70, 0.54, 0.34]}    # +x wall
  - {box: [0.01, 0.22, 0.14], xyz: [-0.145, 0, 0.07], color: [0.70, 0.54, 0.34]}   # -x wall
  - {box: [0.28, 0.01, 0.14], xyz: [0, 0.105, 0.07], color: [0.66, 0.50, 0.31]}    # +y wall
  - {box: [0.28, 0.01, 0.14], xyz: [0, -0.105, 0.07], color: [0.66, 0.50, 0.31]}   # -y wall
placements:
  - {name: open_up, rpy: [0, 0, 0]}
frames:
  inside: {xyz: [0, 0, 0.01]}   # the floor inside, where what it holds stands
# The same after a half turn about the vertical.
symmetry:
  - {axis: z, turns: 2}
