#!/usr/bin/env python3
"""Writes the 3D planner's general 6R examples (thesis section 4.6.1) to assets/scenes/.

Run from the repository root:  python3 scripts/make_plan3d_scenes.py

Three general 6R arms (assets/robots/general6r.urdf) in each scene; the objects carry many
grasp locations, laid out on their faces by this script (a grid of points per face, the tool's
z axis into the face, each point also turned a quarter turn about the approach):

- general6r_window.yaml: an L-shaped object taken through the window of a central wall; it
  needs two arms to move (payloads), so the change of grasp on the far side keeps one holding.
- general6r_bar.yaml: a long bar turned half a turn and set down again (the swap of figure 4.2:
  the arms' grasp locations exchange ends).
- general6r_tee.yaml: a T-shaped object passed from one arm to another across the cell.
- general6r_slide.yaml: two arms carry a long bar along its length, farther than fixed grasps
  allow; one hand slides along the bar on the way (sliding grasps, thesis section 4.4).
- general6r_wheel.yaml: a giant wheel on an axle turned one and a quarter turns by all three
  arms, letting go and taking new handles on the way (the wheel stays put on its axle: the
  thesis's static grasp assignment with no arms).

The scenes are deterministic text; the numbers below are this project's own layout, not the
thesis's (which does not give its cells' dimensions).
"""
import os

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets", "scenes")


def fmt(v):
    s = f"{v:.4f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def vec(v):
    return "[" + ", ".join(fmt(x) for x in v) + "]"


# The tool frame's orientation (rpy, degrees) that points its z axis into a face with outward
# normal n (one of +-x, +-y, +-z); `turn` adds a quarter turn about the approach.
FACE_RPY = {
    (0, 0, 1): (180, 0, 0),
    (0, 0, -1): (0, 0, 0),
    (0, 1, 0): (90, 0, 0),
    (0, -1, 0): (-90, 0, 0),
    (1, 0, 0): (0, -90, 0),
    (-1, 0, 0): (0, 90, 0),
}
FACE_NAME = {(0, 0, 1): "top", (0, 0, -1): "bottom", (0, 1, 0): "py", (0, -1, 0): "my", (1, 0, 0): "px",
             (-1, 0, 0): "mx"}


def face_grasps(prefix, centre, size, faces, per_face, turns=True):
    """Grasp locations on the faces of a box (centre, size) of the object: per_face points
    spread along the face's longer side."""
    out = []
    for n in faces:
        axis = [i for i in range(3) if n[i] != 0][0]
        others = [i for i in range(3) if i != axis]
        along = max(others, key=lambda i: size[i])
        for k in range(per_face):
            p = list(centre)
            p[axis] += n[axis] * size[axis] / 2
            if per_face > 1:
                p[along] += (k / (per_face - 1) - 0.5) * size[along] * 0.7
            rpy = FACE_RPY[n]
            name = f"{prefix}_{FACE_NAME[n]}{k}"
            out.append((name, p, rpy))
            if turns:
                # A quarter turn about the approach: the same point, the gripper turned.
                out.append((name + "t", p, (rpy[0], rpy[1], rpy[2] + 90) if n[2] != 0 else
                            (rpy[0] + 90, rpy[1], rpy[2])))
    return out


def arms_block(arms):
    lines = ["arms:"]
    for name, xyz, yaw in arms:
        lines += [f"  - name: {name}",
                  "    urdf: ../robots/general6r.urdf",
                  f"    base: {{xyz: {vec(xyz)}, rpy: [0, 0, {fmt(yaw)}]}}",
                  "    end_effector: tool",
                  "    ik: numeric",
                  "    home: [0, -100, -60, 90, 0, 0]    # standing vertical: the non-obstructive configuration"]
    return lines


def object_block(name, mass, shapes, grasps, placements):
    lines = ["object:", f"  name: {name}", f"  mass: {fmt(mass)}", "  shapes:"]
    for size, xyz, colour in shapes:
        lines.append(f"    - {{box: {vec(size)}, xyz: {vec(xyz)}, color: {vec(colour)}}}")
    lines.append(f"  # {len(grasps)} grasp locations: the tool frame (z = approach) in the object's frame.")
    lines.append("  grasps:")
    for gname, p, rpy in grasps:
        lines.append(f"    - {{name: {gname}, xyz: {vec(p)}, rpy: {vec(rpy)}}}")
    lines.append("  placements:")
    for pname, rpy in placements:
        lines.append(f"    - {{name: {pname}, rpy: {vec(rpy)}}}")
    return lines


def obstacles_block(obstacles):
    lines = ["obstacles:"]
    for name, shapes in obstacles:
        lines += [f"  - name: {name}", "    shapes:"]
        for size, xyz, colour in shapes:
            lines.append(f"      - {{box: {vec(size)}, xyz: {vec(xyz)}, color: {vec(colour)}}}")
    return lines


def table(name, x, y, top, w=0.36, d=0.36):
    wood, steel = (0.55, 0.42, 0.30), (0.35, 0.35, 0.38)
    return (name, [((w, d, 0.04), (x, y, top - 0.02), wood), ((0.05, 0.05, top - 0.04), (x, y, (top - 0.04) / 2), steel)])


FLOOR = ("floor", [((4, 4, 0.02), (0, 0, -0.011), (0.8, 0.8, 0.8))])


def state(which, xyz, rpy, support, arms):
    arm_text = ", ".join(f"{a}: home" for a in arms)
    return [f"{which}:", f"  object: {{xyz: {vec(xyz)}, rpy: {vec(rpy)}}}", f"  resting_on: {support}",
            f"  arms: {{{arm_text}}}"]


def plan3d_block(lo, hi, payload, note, klass):
    """The plan3d: section: workspace box, one payload for every arm, one grasp class."""
    return ["plan3d:", f"  workspace: {{min: {vec(lo)}, max: {vec(hi)}}}",
            f"  payload: {{a: {fmt(payload)}, b: {fmt(payload)}, c: {fmt(payload)}}}   # {note}",
            "  grasp_classes:", f"    - {{{klass}}}"]


def view_block(eye, target, caption):
    return ["view:", f"  eye: {vec(eye)}", f"  target: {vec(target)}", f"  caption: \"{caption}\""]


def write(name, header, parts):
    text = "\n".join(header) + "\n" + "\n\n".join("\n".join(p) for p in parts) + "\n"
    with open(os.path.join(OUT, name), "w") as f:
        f.write(text)
    print("wrote", os.path.join("assets/scenes", name))


def window():
    arms = [("a", (0.0, -0.75, 0), 90), ("b", (-0.7, 0.3, 0), 0), ("c", (0.7, 0.3, 0), 180)]
    orange = (0.90, 0.50, 0.15)
    leg, foot = (0.36, 0.07, 0.07), (0.07, 0.18, 0.07)
    shapes = [(leg, (0, 0, 0), orange), (foot, (0.145, 0.125, 0), orange)]
    faces = [(0, 0, 1), (0, 0, -1), (0, 1, 0), (0, -1, 0)]
    grasps = face_grasps("leg", (0, 0, 0), leg, faces, 4) + face_grasps("foot", (0.145, 0.125, 0), foot,
                                                                        [(0, 0, 1), (0, 0, -1), (1, 0, 0), (-1, 0, 0)], 4)
    blue = (0.30, 0.50, 0.70)
    wall = ("wall", [((0.08, 1.0, 0.62), (0, 0.1, 0.31), blue), ((0.08, 1.0, 0.4), (0, 0.1, 1.22), blue),
                     ((0.08, 0.2, 0.40), (0, -0.3, 0.82), blue), ((0.08, 0.2, 0.40), (0, 0.5, 0.82), blue)])
    top = 0.55
    obstacles = [wall, table("near_table", -0.4, -0.05, top), table("far_table", 0.4, -0.05, top), FLOOR]
    z = top + 0.035
    names = [a[0] for a in arms]
    write("general6r_window.yaml", [
        "# Three general 6R arms (thesis section 4.6.1, figure 4.3): an L-shaped object taken through the",
        "# window of the central wall. It needs two arms to move it; on the far side the third arm takes",
        "# hold while one of the first two keeps holding. Written by scripts/make_plan3d_scenes.py.",
        "# Format: docs/formats.md. Lengths in metres, angles in degrees.",
        "name: general6r_window"], [
        arms_block(arms),
        object_block("L", 3.0, shapes, grasps, [("flat", (0, 0, 0))]),
        obstacles_block(obstacles),
        state("initial", (-0.4, -0.1, z), (0, 0, 0), "near_table", names),
        state("goal", (0.4, -0.1, z), (0, 0, 0), "far_table", names),
        plan3d_block((-0.8, -0.8, 0.3), (0.8, 0.8, 1.3), 3.2, "one arm holds the 3 kg L still, two move it",
                     "name: two arms, manipulators: [a, b, c], working: 2, branches: [0]"),
        view_block((1.9, -2.6, 2.0), (0.0, 0.0, 0.7), "Three general 6R arms take an L-shaped object through the window")])


def bar():
    arms = [("a", (0.0, -0.75, 0), 90), ("b", (0.0, 0.75, 0), -90), ("c", (-0.8, 0.0, 0), 0)]
    size = (0.07, 0.62, 0.07)
    faces = [(0, 0, 1), (0, 0, -1), (1, 0, 0), (-1, 0, 0)]
    grasps = face_grasps("bar", (0, 0, 0), size, faces, 3)
    top = 0.5
    stands = table("stand_a", 0.25, -0.2, top, 0.2, 0.2)[1] + table("stand_b", 0.25, 0.2, top, 0.2, 0.2)[1]
    obstacles = [("stands", stands), FLOOR]
    z = top + 0.035
    names = [a[0] for a in arms]
    write("general6r_bar.yaml", [
        "# Three general 6R arms (thesis section 4.6.1, figure 4.2): a long bar turned half a turn",
        "# about the vertical and set back on its stands, so that the arms' grasp locations swap ends;",
        "# the change of grasp goes through intermediate grasp assignments. Written by",
        "# scripts/make_plan3d_scenes.py. Format: docs/formats.md. Lengths in metres, angles in degrees.",
        "name: general6r_bar"], [
        arms_block(arms),
        object_block("bar", 3.0, [(size, (0, 0, 0), (0.85, 0.75, 0.2))], grasps, [("flat", (0, 0, 0))]),
        obstacles_block(obstacles),
        state("initial", (0.25, 0.0, z), (0, 0, 0), "stands", names),
        state("goal", (0.25, 0.0, z), (0, 0, 180), "stands", names),
        plan3d_block((-0.5, -0.7, 0.3), (0.9, 0.7, 1.3), 3.2, "one arm holds the 3 kg bar still, two move it",
                     "name: two arms, manipulators: [a, b, c], working: 2, branches: [0]"),
        view_block((2.4, -1.8, 1.9), (0.2, 0.0, 0.7), "Three general 6R arms turn a long bar, swapping their grasps")])


def tee():
    arms = [("a", (0.0, -0.85, 0), 90), ("b", (0.0, 0.85, 0), -90), ("c", (-0.85, 0.0, 0), 0)]
    green = (0.25, 0.65, 0.35)
    stem, cross = (0.07, 0.26, 0.07), (0.26, 0.07, 0.07)
    shapes = [(stem, (0, 0, 0), green), (cross, (0, 0.165, 0), green)]
    grasps = face_grasps("stem", (0, 0, 0), stem, [(0, 0, 1), (1, 0, 0), (-1, 0, 0)], 4, turns=True) + \
        face_grasps("cross", (0, 0.165, 0), cross, [(0, 0, 1), (0, 1, 0)], 4, turns=True)
    top = 0.45
    obstacles = [table("start_table", 0.35, -0.45, top), table("goal_table", 0.35, 0.45, top), FLOOR]
    z = top + 0.035
    names = [a[0] for a in arms]
    write("general6r_tee.yaml", [
        "# Three general 6R arms (thesis section 4.6.1, figure 4.4): a T-shaped object passed from one",
        "# arm to another across the cell. Written by scripts/make_plan3d_scenes.py.",
        "# Format: docs/formats.md. Lengths in metres, angles in degrees.",
        "name: general6r_tee"], [
        arms_block(arms),
        object_block("T", 1.0, shapes, grasps, [("flat", (0, 0, 0))]),
        obstacles_block(obstacles),
        state("initial", (0.35, -0.5, z), (0, 0, 0), "start_table", names),
        state("goal", (0.35, 0.4, z), (0, 0, 90), "goal_table", names),
        plan3d_block((-0.4, -0.8, 0.3), (0.9, 0.8, 1.2), 2.0, "one arm carries the 1 kg T",
                     "name: one arm, manipulators: [a, b, c], working: 1, branches: [0, 1]"),
        view_block((2.4, -2.0, 1.8), (0.2, 0.0, 0.6), "Three general 6R arms pass a T-shaped object from one to another")])


def slide():
    arms = [("a", (0.0, -0.75, 0), 90), ("b", (0.0, 0.75, 0), -90)]
    names = [a[0] for a in arms]
    size = (0.07, 0.62, 0.07)
    # 13 grasp locations along the top, 4.5 cm apart, the gripper across the bar.
    grasps = [(f"top{k}", (0, -0.27 + 0.045 * k, 0.035), (180, 0, 90)) for k in range(13)]
    top = 0.5
    stands = table("stand_a", 0.25, -0.2, top, 0.2, 0.2)[1] + table("stand_b", 0.25, 0.2, top, 0.2, 0.2)[1]
    obstacles = [("stands", stands), FLOOR]
    z = top + 0.035
    plan = plan3d_block((-0.5, -0.7, 0.3), (0.9, 0.7, 1.3), 3.2, "one arm holds the 3 kg bar still, two move it",
                        "name: two arms, manipulators: [a, b], working: 2, branches: [0]")
    plan[2] = "  payload: {a: 3.2, b: 3.2}   # one arm holds the 3 kg bar still, two move it"
    plan.insert(1, "  sliding: {distance: 0.05, angle: 1}   # a hand may slide to the next location along the bar")
    write("general6r_slide.yaml", [
        "# Two general 6R arms carry a long bar 40 cm along its length, farther than either can follow",
        "# it holding one place: on the way arm a's hand slides along the bar to the next grasp location",
        "# while b holds it still (sliding grasps, thesis section 4.4). Written by",
        "# scripts/make_plan3d_scenes.py. Format: docs/formats.md. Lengths in metres, angles in degrees.",
        "name: general6r_slide"], [
        arms_block(arms),
        object_block("bar", 3.0, [(size, (0, 0, 0), (0.85, 0.75, 0.2))], grasps, [("flat", (0, 0, 0))]),
        obstacles_block(obstacles),
        state("initial", (0.25, -0.15, z), (0, 0, 0), "stands", names),
        state("goal", (0.25, 0.25, z), (0, 0, 0), "stands", names),
        plan,
        view_block((2.4, -1.8, 1.9), (0.2, 0.0, 0.7), "Two general 6R arms carry a bar along its length, one hand sliding")])


def wheel():
    arms = [("a", (-0.5, -0.65, 0), 90), ("b", (0.0, -0.8, 0), 90), ("c", (0.5, -0.65, 0), 90)]
    names = [a[0] for a in arms]
    radius, rim, handle = 0.3, 0.24, (0.04, 0.04, 0.08)
    red, grey = (0.75, 0.20, 0.18), (0.35, 0.35, 0.38)
    # Object frame: z along the axle (out of the front face, toward the arms); handles on the front.
    spots = [(rim, 0), (0, rim), (-rim, 0), (0, -rim)]
    obj = ["object:", "  name: wheel", "  mass: 10", "  shapes:",
           f"    - {{cylinder: {{radius: {fmt(radius)}, length: 0.04}}, color: {vec(red)}}}"]
    for x, y in spots:
        obj.append(f"    - {{box: {vec(handle)}, xyz: {vec((x, y, 0.06))}, color: {vec(grey)}}}")
    obj += ["  # 4 grasp locations: the tool frame (z = approach, into the handle's tip) in the wheel's frame.",
            "  grasps:"]
    for k, (x, y) in enumerate(spots):
        obj.append(f"    - {{name: handle{k}, xyz: {vec((x, y, 0.10))}, rpy: [180, 0, {90 * k}]}}")
    obj += ["  # On its axle: it only turns about its own z axis, and stays put when no arm holds it.",
            "  mounted: {on: axle, axis: [0, 0, 1]}"]
    centre = (0.0, -0.15, 0.8)
    axle = ["  - name: axle", "    shapes:",
            f"      - {{cylinder: {{radius: 0.025, length: 0.34}}, xyz: {vec((0, centre[1] + 0.17, centre[2]))}, "
            f"rpy: [90, 0, 0], color: {vec(grey)}}}",
            f"      - {{box: [0.1, 0.1, {fmt(centre[2] + 0.05)}], xyz: {vec((0, centre[1] + 0.36, (centre[2] + 0.05) / 2))}, "
            f"color: {vec(grey)}}}"]
    obstacles = ["obstacles:"] + axle + obstacles_block([FLOOR])[1:]
    start = ["initial:", f"  object: {{xyz: {vec(centre)}, rpy: [90, 0, 0]}}", "  resting_on: axle",
             "  arms: {" + ", ".join(f"{a}: home" for a in names) + "}"]
    goal = ["goal:", "  turned: 450     # one and a quarter turns about the axle; the goal pose follows",
            "  resting_on: axle", "  arms: {" + ", ".join(f"{a}: home" for a in names) + "}"]
    plan = ["plan3d:", "  workspace: {min: [-0.6, -0.6, 0.3], max: [0.6, 0.3, 1.3]}",
            "  grasp_classes:",
            "    # The wheel needs all three arms to turn it (the thesis's class); the axle bears its weight.",
            "    - {name: three arms, manipulators: [a, b, c], working: 3, branches: [0, 1], kind: motion}"]
    write("general6r_wheel.yaml", [
        "# Three general 6R arms (thesis section 4.6.1, figure 4.5): a giant wheel on its axle turned one",
        "# and a quarter turns. All three arms turn it; no arm can follow it all the way round, so on the",
        "# way they let go and take other handles while the axle holds the wheel (a static grasp with no",
        "# arms). Written by scripts/make_plan3d_scenes.py. Format: docs/formats.md. Lengths in metres,",
        "# angles in degrees.",
        "name: general6r_wheel"], [
        arms_block(arms), obj, obstacles, start, goal, plan,
        view_block((1.6, -2.8, 1.9), (0.0, -0.2, 0.7), "Three general 6R arms turn a giant wheel one and a quarter turns")])


if __name__ == "__main__":
    window()
    bar()
    tee()
    slide()
    wheel()
