# Two PUMA 560 arms swap two boxes between two tables (beyond the thesis: several movable
# objects, placements on surfaces; HPP's comparable Baxter task takes it 4.4 s). Each box's goal
# is where the other one starts, so neither can go first: the planner puts one aside on a
# support (the middle table, clear of the other's goal), moves the other, then the first. Each
# move is a task of its own, planned by the 3D planner with the other box an obstacle where it
# rests; neither arm reaches both outer tables, so the boxes change hands on the way.
# Format: docs/formats.md. Lengths in metres, angles in degrees.
name: puma_box_swap

arms:
  - name: left
    urdf: ../robots/puma560.urdf
    base: {xyz: [0.0, -0.8, 0.0], rpy: [0, 0, 90]}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0]      # standing vertical: the non-obstructive configuration
  - name: right
    urdf: ../robots/puma560.urdf
    base: {xyz: [0.0, 0.8, 0.0], rpy: [0, 0, -90]}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0]

# Two 12 cm boxes, held from above (two ways) or by the faces that look at the arms.
objects:
  - name: red_box
    mass: 1.0
    shapes:
      - box: [0.12, 0.12, 0.12]
        color: [0.80, 0.25, 0.20]
    grasps: &box_grasps
      - {name: top,       xyz: [0, 0, 0.06],  rpy: [180, 0, 0]}
      - {name: top_turn,  xyz: [0, 0, 0.06],  rpy: [180, 0, 90]}
      - {name: side_left,  xyz: [0, -0.06, 0], rpy: [-90, 0, 0]}
      - {name: side_right, xyz: [0, 0.06, 0],  rpy: [90, 0, 0]}
    placements: &box_placements
      - {name: flat, rpy: [0, 0, 0]}
  - name: blue_box
    mass: 1.0
    shapes:
      - box: [0.12, 0.12, 0.12]
        color: [0.20, 0.35, 0.80]
    grasps: *box_grasps
    placements: *box_placements

obstacles:
  - name: left_table
    shapes:
      - {box: [0.40, 0.40, 0.05], xyz: [0.35, -0.65, 0.375], color: [0.55, 0.42, 0.30]}
      - {box: [0.05, 0.05, 0.35], xyz: [0.35, -0.65, 0.175], color: [0.35, 0.35, 0.38]}
  - name: middle_table
    shapes:
      - {box: [0.30, 0.30, 0.05], xyz: [0.35, 0.0, 0.375], color: [0.50, 0.38, 0.26]}
      - {box: [0.05, 0.05, 0.35], xyz: [0.35, 0.0, 0.175], color: [0.35, 0.35, 0.38]}
  - name: right_table
    shapes:
      - {box: [0.40, 0.40, 0.05], xyz: [0.35, 0.65, 0.375], color: [0.55, 0.42, 0.30]}
      - {box: [0.05, 0.05, 0.35], xyz: [0.35, 0.65, 0.175], color: [0.35, 0.35, 0.38]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0, 0, -0.011], color: [0.8, 0.8, 0.8]}

# Where a box may be put down: to put it aside, or to change its grasp there.
supports: [middle_table, left_table, right_table]

initial:
  objects:
    red_box: {xyz: [0.35, -0.65, 0.46], resting_on: left_table}
    blue_box: {xyz: [0.35, 0.65, 0.46], resting_on: right_table}
  arms: {left: home, right: home}

goal:
  objects:
    red_box: {xyz: [0.35, 0.65, 0.46], resting_on: right_table}
    blue_box: {xyz: [0.35, -0.65, 0.46], resting_on: left_table}
  arms: {left: home, right: home}

plan3d:
  workspace: {min: [-0.4, -1.0, 0.3], max: [1.0, 1.0, 1.4]}
  payload: {left: 2.5, right: 2.5}

view:
  eye: [2.8, -2.6, 2.0]
  target: [0.2, 0.0, 0.5]
  caption: "Two PUMA 560 arms swap two boxes between two tables"
