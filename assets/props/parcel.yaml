# A small parcel, 8 x 8 x 16 cm, standing on its end. Frame: origin at the centre of its base,
# z up.
name: parcel
description: small cardboard parcel, 8 x 8 x 16 cm
mass: 0.5
shapes:
  - {box: [0.08, 0.08, 0.16], xyz: [0, 0, 0.08], color: [0.72, 0.56, 0.36]}
placements:
  - {name: upright, rpy: [0, 0, 0]}
  - {name: on_side, rpy: [90, 0, 0]}
frames:
  top: {xyz: [0, 0, 0.16]}
# Square in section: the same after a quarter turn about its long axis, or upside down.
symmetry:
  - {axis: z, turns: 4}
  - {axis: x, through: [0, 0, 0.08], turns: 2}
