#!/usr/bin/env python3
"""Writes the seated person's planning examples (thesis section 4.6.3) to assets/scenes/.

Run from the repository root:  python3 scripts/make_human_scenes.py

- human_glasses.yaml (figure 4.8): both hands bring the glasses from the table to the face and
  put them on; the grasp set is made of many grasp locations along both temples, from above (on
  the table) and from the side (at the face).

The scenes are deterministic text. The figure's rest posture (hands on the thighs) was solved
with humanik's arm IK for palm poses on the thighs and is checked collision-free by
`taskanim check`.
"""
import math
import os

from make_figure import matmul, matvec, mirror_rot, rot_axis, rpy_of
from make_plan3d_scenes import fmt, vec

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets", "scenes")


def rpy_matrix(rpy):
    """URDF's R = Rz(yaw) Ry(pitch) Rx(roll), from degrees."""
    r, p, y = (math.radians(a) for a in rpy)
    return matmul(rot_axis([0, 0, 1], y), matmul(rot_axis([0, 1, 0], p), rot_axis([1, 0, 0], r)))


def rpy_degrees(R):
    return [math.degrees(a) for a in rpy_of(R)]


# --- The person: the 50th-percentile man on his swivel chair, hands resting on the thighs.
REST = {  # degrees; fingers relaxed
    "shoulder_flexion": 6.0, "shoulder_abduction": 5.2, "shoulder_rotation": 29.2, "elbow": 50.7,
    "forearm_rotation": 79.5, "wrist_flexion": -24.3, "wrist_deviation": 2.9,
    "index_mcp": 10, "index_pip": 15, "middle_mcp": 12, "middle_pip": 18, "ring_mcp": 14, "ring_pip": 20,
    "little_mcp": 16, "little_pip": 22, "thumb_cmc_abduction": 20,
}
SIDE_POSTURE = {"shoulder_abduction": 80, "elbow": 20, "shoulder_rotation": -20}  # thesis 4.6.3


def posture_lines(values, indent):
    out = []
    for side in ("right", "left"):
        for k, v in values.items():
            out.append(f"{indent}{side}_{k}: {fmt(v)}")
    return "\n".join(out)


def person(home_comment="hands resting on the thighs"):
    return f"""  - name: person
    urdf: ../figures/seated_human.urdf
    base: {{xyz: [0, 0, 0]}}
    # Both palms are manipulators (person.right, person.left), each arm solved by humanik; the
    # chair, trunk and head follow the object (docs/humanik.md).
    ik: humanik
    end_effectors:
      - {{name: right, frame: right_palm}}
      - {{name: left, frame: left_palm}}
    # Rest ({home_comment}). The thesis's non-obstructive posture, arms out to the side, is
    #   right_shoulder_abduction: 80, right_elbow: 20, right_shoulder_rotation: -20 (and left_).
    home:
{posture_lines(REST, "      ")}
"""


# The table's near edge 0.38 m in front of the swivel axis: the hands resting on the thighs are
# clear of its underside and can rise past its edge.
TABLE = """  - name: table
    shapes:
      - {box: [0.80, 1.20, 0.04], xyz: [0.78, 0, 0.70], color: [0.55, 0.40, 0.27]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [0.43, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, 0.55, 0.34], color: [0.35, 0.27, 0.20]}
      - {box: [0.05, 0.05, 0.68], xyz: [1.13, -0.55, 0.34], color: [0.35, 0.27, 0.20]}
"""
FLOOR = """  - name: floor
    shapes:
      - {box: [4, 4, 0.02], xyz: [0.5, 0, -0.011], color: [0.78, 0.76, 0.72]}
"""


# --- Glasses (assets/props/glasses.obj, made by make_figure.py): frame x forward (through the
# lenses), y to the wearer's left, z up; the temples run back from hinges at y = +-0.064.
def temple_point(side, x):
    """The temple's centre line at x (m, glasses frame) on side +1 (left) or -1 (right)."""
    t = (-0.006 - x) / 0.094
    return [x, side * (0.064 + 0.019 * t), 0.006 + 0.012 * t]


def temple_grasps():
    """Grasp locations along both temples: from above (the glasses unfolded on the table) and
    from the side (fingers up, to put them on), each turned a little either way about the
    temple. The palm frame: z out of the palm (towards the temple), x along the fingers."""
    # Palm poses relative to the temple point, for the right side: from above, the palm 5 cm
    # over the temple, fingers forward and in; from the side, the palm outside the temple,
    # fingers up and forward.
    above = ([-0.002, -0.004, 0.05], rpy_matrix([180, 15, 30]))
    side = ([0.002, -0.03, 0.018], rpy_matrix([-90, -75, 30]))
    out = []
    for s, sname in ((-1, "right"), (1, "left")):
        slant = math.atan2(0.019, 0.094) * -s   # the temple turns outwards as it runs back
        for kind, (offset, R0) in (("top", above), ("side", side)):
            for i, x in enumerate([-0.02, -0.035, -0.05, -0.065, -0.08]):
                for turn in (-20, 0, 20):
                    off = offset if s < 0 else [offset[0], -offset[1], offset[2]]
                    R = R0 if s < 0 else mirror_rot(R0)
                    Rt = rot_axis([0, 0, 1], slant + math.radians(turn) * (1 if kind == "top" else 0))
                    Rx = rot_axis([1, 0, 0], math.radians(turn) * s) if kind == "side" else [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
                    p = temple_point(s, x)
                    pos = [p[k] + matvec(Rt, off)[k] for k in range(3)]
                    Rg = matmul(Rt, matmul(Rx, R))
                    hand = "pinch" if kind == "top" else "two-finger"
                    out.append((f"{sname}_{kind}_{i}{'' if turn == 0 else ('p' if turn > 0 else 'm')}", pos, rpy_degrees(Rg), hand))
    return out


def glasses():
    grasps = temple_grasps()
    lines = "\n".join(f"    - {{name: {n}, xyz: {vec(p)}, rpy: {vec(r)}, hand: {h}}}" for n, p, r, h in grasps)
    return f"""# The seated person puts on a pair of glasses (thesis section 4.6.3, figure 4.8): both hands bring
# them from the table to the face, changing grasp on the way (one hand always holding), set them
# on the nose and ears, and go back to rest on the thighs.
# Written by scripts/make_human_scenes.py. Format: docs/formats.md. Lengths in metres, angles in degrees.
name: human_glasses

arms:
{person()}
object:
  name: glasses
  mass: 0.03
  shapes:
    - {{mesh: ../props/glasses.obj, color: [0.12, 0.12, 0.14]}}
  # {len(grasps)} grasp locations along the temples (5 points per temple, from above and from the
  # side, each turned -20, 0 and 20 deg); `hand` says how the fingers close (docs/humanik.md).
  grasps:
{lines}
  placements:
    - {{name: unfolded, rpy: [0, 0, 0]}}

obstacles:
{TABLE}{FLOOR}
initial:
  object: {{xyz: [0.48, 0.0, 0.7475]}}
  resting_on: table

# Worn: the lenses 15 mm in front of the eyes, the nose pads on the nose, the temples over the
# ears; the hands back at rest. The glasses come in from 8 cm in front and 4.5 cm above, so that
# the temples pass over the ears.
goal:
  worn: {{arm: person, frame: nose_bridge, xyz: {vec(WORN)}, approach: [0.08, 0, 0.045]}}

plan3d:
  workspace: {{min: [-0.1, -0.6, 0.6], max: [0.8, 0.6, 1.5]}}
  payload: {{person.right: 3.0, person.left: 3.0}}
  grasp_classes:
    - {{name: one hand, manipulators: [person.right, person.left], working: 1}}
    - {{name: two hands, manipulators: [person.right, person.left], working: 2}}

view:
  eye: [1.75, -1.20, 1.55]
  target: [0.25, 0.0, 0.95]
  caption: "The seated person puts the glasses on"
"""


WORN = [0.0105, 0.0, 0.0]


# --- Palm and gripper grasps on boxes (object frame: x forward, y left, z up).
def columns(x, y, z):
    return [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def palm_on_face(side, n, centre, droop, gap=0.02):
    """A flat palm on the box face with outward normal n at `centre`, the thumb up and the
    fingers `droop` degrees below the horizontal. Palm frame: z into the face, x along the
    fingers; the right thumb lies along -y, the left along +y, so level fingers run along z x n
    (right hand) or n x z (left)."""
    z = [-c for c in n]
    up = [0.0, 0.0, 1.0]
    x = cross(up, n) if side == "right" else cross(n, up)
    y = cross(z, x)
    s = math.radians(droop) * (1 if side == "right" else -1)  # about z; the left is mirrored
    x, y = ([math.cos(s) * x[k] + math.sin(s) * y[k] for k in range(3)],
            [-math.sin(s) * x[k] + math.cos(s) * y[k] for k in range(3)])
    pos = [centre[k] + gap * n[k] for k in range(3)]
    return pos, rpy_degrees(columns(x, y, z))


FACES = (("front", [1, 0, 0]), ("back", [-1, 0, 0]), ("left", [0, 1, 0]), ("right", [0, -1, 0]))


def palm_grasps(half, height, along, droop, hand):
    """Each hand's grasp locations: on every side face of a box with half sizes `half`, at
    `height` above its centre and at each offset in `along` (along the face)."""
    out = {"right": [], "left": []}
    for side in out:
        for fname, n in FACES:
            # along the face, horizontal; the left hand's offsets mirror the right's
            t = cross([0, 0, 1], n) if side == "right" else cross(n, [0, 0, 1])
            for i, a in enumerate(along):
                c = [n[k] * half[k] + t[k] * a for k in range(2)] + [height]
                pos, rpy = palm_on_face(side, n, c, droop)
                out[side].append((f"{side}_palm_{fname}_{i}", pos, rpy, hand))
    return out


def gripper_top(top, points, yaws, prefix="robot_top"):
    """The gripper's tool frame over the top face (z down), at each point and turn about z."""
    out = []
    for i, (x, y) in enumerate(points):
        for yaw in yaws:
            out.append((f"{prefix}_{i}_{yaw}", [x, y, top], [180, 0, yaw], None))
    return out


def grasp_lines(grasps):
    def one(n, p, r, h):
        return f"    - {{name: {n}, xyz: {vec(p)}, rpy: {vec(r)}" + (f", hand: {h}" if h else "") + "}"
    return "\n".join(one(*g) for g in grasps)


def names(grasps):
    return "[" + ", ".join(g[0] for g in grasps) + "]"


def grasp_class(name, working, palms, robot=None, branches=None):
    """A grasp class of the person's two hands (and the robot), each with its own locations."""
    lines = [f"    - name: {name}",
             "      manipulators: [person.right, person.left" + (", robot]" if robot else "]"),
             f"      working: {working}"]
    if branches:
        lines.append(f"      branches: {branches}")
    lines += ["      locations:", f"        person.right: {names(palms['right'])}",
              f"        person.left: {names(palms['left'])}"]
    if robot:
        lines.append(f"        robot: {names(robot)}")
    return "\n".join(lines)


def with_robot(comment, name, obj, mass, shape):
    """The head of a scene of the person and the robot: its comment, name, arms and the object's
    name, mass and first shape line."""
    return f"""{comment}# Written by scripts/make_human_scenes.py. Format: docs/formats.md. Lengths in metres, angles in degrees.
name: {name}

arms:
{person()}{ROBOT.format(x=1.30, y=0.0)}
object:
  name: {obj}
  mass: {mass}
  shapes:
    - {shape}
"""


ROBOT = """  - name: robot
    urdf: ../robots/puma560_gripper.urdf
    base: {{xyz: [{x}, {y}, 0.25], rpy: [0, 0, 180]}}
    end_effector: tool
    ik: puma560
    home: [0, -90, 90, 0, 0, 0, 0, 0, 0]   # standing vertical, fingers open
"""
PEDESTAL = """  - name: pedestal
    shapes:
      - {{cylinder: {{radius: 0.14, length: 0.25}}, xyz: [{x}, {y}, 0.125], color: [0.30, 0.31, 0.34]}}
"""
TABLE_TOP = 0.72


def chess_box():
    half = [0.18, 0.12, 0.05]
    palms = palm_grasps(half, 0.035, [-0.10, -0.04, 0.02], 10, "flat-palm")
    robot = gripper_top(half[2] + 0.005, [(0, 0), (0.07, 0), (-0.07, 0), (0, 0.07), (0, -0.07)], [0, 45, 90])
    robot += gripper_top(half[2] + 0.005, [(0, 0)], [135], prefix="robot_top_c")
    grasps = palms["right"] + palms["left"] + robot
    z = TABLE_TOP + half[2]
    head = with_robot("""# The seated person and a PUMA 560 carry the chess box together (thesis section 4.6.3, figure 4.9):
# it is too heavy for the person's two hands to move (they could hold it still while the robot
# changed its grip), so the three arms lift it, carry it 0.3 m to the person's right, turning it
# with the swivel chair, and set it down; then the hands go back to rest and the robot stands up.
""", "human_chess_box", "chess_box", 4.4, f"{{box: {vec([2 * h for h in half])}, color: [0.45, 0.28, 0.14]}}")
    return head + f"""    - {{box: [0.362, 0.242, 0.004], xyz: [0, 0, {fmt(half[2] + 0.001)}], color: [0.85, 0.80, 0.68]}}
  # {len(grasps)} grasp locations: each palm flat on the four sides (three places per side, thumb
  # up), the robot's gripper from above (six places and turns).
  grasps:
{grasp_lines(grasps)}
  placements:
    - {{name: flat, rpy: [0, 0, 0]}}

obstacles:
{TABLE}  - name: pieces
    xyz: [0.92, 0.38, {fmt(TABLE_TOP)}]
    shapes:
      - {{mesh: ../props/king.obj, xyz: [0.0, 0.0, 0], color: [0.92, 0.90, 0.84]}}
      - {{mesh: ../props/pawn.obj, xyz: [0.06, 0.02, 0], color: [0.92, 0.90, 0.84]}}
      - {{mesh: ../props/pawn.obj, xyz: [0.03, 0.07, 0], color: [0.12, 0.10, 0.09]}}
      - {{mesh: ../props/king.obj, xyz: [-0.05, 0.08, 0], color: [0.12, 0.10, 0.09]}}
{PEDESTAL.format(x=1.30, y=0.0)}{FLOOR}
initial:
  object: {{xyz: [0.56, 0.0, {fmt(z)}]}}
  resting_on: table

goal:
  object: {{xyz: [0.55, -0.30, {fmt(z)}], rpy: [0, 0, -30]}}
  resting_on: table

plan3d:
  workspace: {{min: [0.3, -0.5, {fmt(z - 0.01)}], max: [0.9, 0.5, 1.1]}}
  # Each hand 2.5 kg: two hold the 4.4 kg box still (static) but cannot move it (the payload
  # rule asks 4.4 x 1.25 = 5.5 kg); with the robot's 2.5 kg the three can.
  payload: {{person.right: 2.5, person.left: 2.5, robot: 2.5}}
  sliding: {{}}
  grasp_classes:
{grasp_class("three arms", 3, palms, robot, "[0, 2]")}
{grasp_class("two hands", 2, palms)}

view:
  eye: [1.2, -2.6, 1.9]
  target: [0.6, 0.0, 0.85]
  caption: "The person and the robot carry the chess box"
"""


def side_grippers(half, height, prefix="robot_side"):
    """The gripper's tool frame level with the object, closing on it from each side face."""
    out = []
    for fname, n in FACES:
        z = [-c for c in n]
        x = [0.0, 0.0, -1.0]
        y = cross(z, x)
        pos = [n[k] * (half[k] + 0.005) for k in range(2)] + [height]
        out.append((f"{prefix}_{fname}", pos, rpy_degrees(columns(x, y, z)), None))
    return out


def hand_over():
    half = [0.04, 0.04, 0.08]
    palms = palm_grasps(half, -0.03, [0.0], 0, "power")
    palms_high = palm_grasps(half, 0.01, [0.0], 0, "power")
    for side in palms:
        palms[side] += [(n.replace("_0", "_high"), p, r, h) for n, p, r, h in palms_high[side]]
    robot = gripper_top(half[2] + 0.005, [(0, 0)], [0, 45, 90, 135])
    grasps = palms["right"] + palms["left"] + robot
    for side in palms:  # a hand may also take it from above, where the gripper does
        palms[side] += robot
    z = TABLE_TOP + half[2]
    head = with_robot("""# The robot hands a parcel to the seated person (the robot-to-person exchange of the thesis's
# clip, section 4.6.3): the parcel stands by the robot, out of the person's reach; the robot
# picks it up and holds it out, the person takes it in one hand and sets it down on the table at
# their left, out of the robot's reach; then both go back to rest.
""", "human_hand_over", "parcel", 0.5, f"{{box: {vec([2 * h for h in half])}, color: [0.72, 0.56, 0.36]}}")
    return head + f"""  # {len(grasps)} grasp locations: each hand around the four sides (low and high, power grip, thumb
  # up); from above (four turns), the robot's gripper or a hand.
  grasps:
{grasp_lines(grasps)}
  placements:
    - {{name: upright, rpy: [0, 0, 0]}}

obstacles:
{TABLE}{PEDESTAL.format(x=1.30, y=0.0)}{FLOOR}
initial:
  object: {{xyz: [1.02, -0.42, {fmt(z)}]}}
  resting_on: table

goal:
  object: {{xyz: [0.45, 0.35, {fmt(z)}]}}
  resting_on: table

plan3d:
  workspace: {{min: [0.3, -0.5, {fmt(z - 0.01)}], max: [1.1, 0.5, 1.2]}}
  payload: {{person.right: 2.5, person.left: 2.5, robot: 2.5}}
  approach: 0.07  # the open hand's thumb reaches 5 cm past the palm
  grasp_classes:
    - {{name: robot, manipulators: [robot], working: 1, branches: [0, 1, 2, 3], locations: {names(robot)}}}
{grasp_class("one hand", 1, palms)}
{grasp_class("exchange", 2, palms, robot, "[0, 1, 2, 3]")}

view:
  eye: [1.0, -2.6, 1.8]
  target: [0.7, 0.0, 0.9]
  caption: "The robot hands the parcel to the person"
"""


def main():
    for name, text in (("human_glasses", glasses()), ("human_chess_box", chess_box()),
                       ("human_hand_over", hand_over())):
        with open(os.path.join(OUT, name + ".yaml"), "w") as fh:
            fh.write(text)


if __name__ == "__main__":
    main()
