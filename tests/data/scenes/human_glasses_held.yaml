# Test scene: the seated person holds the glasses up before the face with the right hand (one
# end effector, a grasp in the goal state). The planning example is assets/scenes/human_glasses.yaml.
# Format: docs/formats.md. Lengths in metres, angles in degrees.
name: human_glasses_held

arms:
  - name: person
    urdf: ../../../assets/figures/seated_human.urdf
    base: {xyz: [0, 0, 0]}
    end_effector: right_palm
    ik: humanik
    # Non-obstructive posture (thesis 4.6.3): both arms held out to the side.
    home:
      right_shoulder_abduction: 80
      right_elbow: 20
      right_shoulder_rotation: -20
      left_shoulder_abduction: 80
      left_elbow: 20
      left_shoulder_rotation: -20

object:
  name: glasses
  mass: 0.03
  shapes:
    - {mesh: ../../../assets/props/glasses.obj, color: [0.12, 0.12, 0.14]}
  grasps:
    # Where the palm frame (z out of the palm, x along the fingers) goes to hold a temple between
    # thumb and fingers: from above (on the table) or from the side, fingers up (at the face).
    # `hand`: how the fingers close on it (docs/humanik.md).
    - {name: right_temple, xyz: [-0.08, -0.07, 0.05], rpy: [180, 15, 30], hand: pinch}
    - {name: right_temple_up, xyz: [-0.075, -0.105, 0.03], rpy: [-90, -75, 30], hand: two-finger}
    - {name: left_temple, xyz: [-0.08, 0.07, 0.05], rpy: [180, 15, -30], hand: pinch}
    - {name: left_temple_up, xyz: [-0.075, 0.105, 0.03], rpy: [90, -75, -30], hand: two-finger}
  placements:
    - {name: unfolded, rpy: [0, 0, 0]}

obstacles:
  - name: table
    shapes:
      - {box: [0.80, 1.20, 0.04], xyz: [0.70, 0, 0.70], color: [0.55, 0.40, 0.27]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.35, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.35, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.05, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.05, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0.4, 0, -0.011], color: [0.78, 0.76, 0.72]}

initial:
  object: {xyz: [0.40, 0.0, 0.7475]}
  resting_on: table
  # Hands above the table's edge, fingers relaxed (joints not named are at zero).
  arms:
    person:
      right_shoulder_flexion: 18
      right_shoulder_abduction: 10
      right_shoulder_rotation: 5
      right_elbow: 68
      right_forearm_rotation: 70
      right_wrist_flexion: 10
      right_index_mcp: 12
      right_index_pip: 20
      right_middle_mcp: 16
      right_middle_pip: 25
      right_ring_mcp: 20
      right_ring_pip: 30
      right_little_mcp: 24
      right_little_pip: 35
      right_thumb_cmc_abduction: 30
      left_shoulder_flexion: 18
      left_shoulder_abduction: 10
      left_shoulder_rotation: 5
      left_elbow: 68
      left_forearm_rotation: 70
      left_wrist_flexion: 10
      left_index_mcp: 12
      left_index_pip: 20
      left_middle_mcp: 16
      left_middle_pip: 25
      left_ring_mcp: 20
      left_ring_pip: 30
      left_little_mcp: 24
      left_little_pip: 35
      left_thumb_cmc_abduction: 30

# Held up in front of the face by the right hand's temple grasp; the arm solved by humanik.
goal:
  object: {xyz: [0.30, 0.0, 1.29]}
  grasps: {person: right_temple_up}
  arms: {person: grasp}

view:
  eye: [1.75, -1.20, 1.55]
  target: [0.25, 0.0, 0.85]
  caption: "Seated figure at a table, the glasses in front of it"
