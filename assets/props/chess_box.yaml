# The wooden chess box of the thesis's clip (figure 6.10), 36 x 24 x 10 cm, its board on the
# lid. Frame: origin at the centre of its base, z up.
name: chess_box
description: wooden chess box, 36 x 24 x 10 cm, the board on its lid
mass: 4.4
shapes:
  - {box: [0.36, 0.24, 0.1], xyz: [0, 0, 0.05], color: [0.45, 0.28, 0.14]}
  - {box: [0.362, 0.242, 0.004], xyz: [0, 0, 0.101], color: [0.85, 0.80, 0.68]}
placements:
  - {name: flat, rpy: [0, 0, 0]}
frames:
  board: {xyz: [0, 0, 0.103]}   # the board's centre, where the pieces stand
# The same after a half turn about the vertical (the board's corners alike).
symmetry:
  - {axis: z, turns: 2}
