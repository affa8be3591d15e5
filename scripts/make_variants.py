#!/usr/bin/env python3
"""Families of generated scenes for the planner's generality study (docs/benchmarks.md,
"Generated variants"): the seated person and table of the shipped scenes with a props-library
object, or a robot on its table with a small box, whose start and goal are drawn at random on
the table within reach, its yaw at random, and 0 to 3 random obstacles (books lying and
standing, cups, boxes) on the table, some of them between the start and the goal. Nothing is
hand-picked: variant K of a family is a pure function of (family, seed, K).

    scripts/make_variants.py OUT_DIR [-n PER_FAMILY] [--seed S] [--family NAME ...]

Families:
  one_hand   the mug, the parcel or the book (standing), moved with one hand (grasps generated)
  two_hands  the closed box (30 x 20 x 15 cm), too wide for one hand: carried with two
  panda      a Franka Panda (7 joints, numeric IK) moving a small box on its open table
             (assets/scenes/panda_box.yaml: its eight grasps), the box turned at random

Writes OUT_DIR/NAME.yaml for each variant and OUT_DIR/variants.tsv listing them (name, family,
object, obstacles, how many stand between start and goal, start and goal). Scene files name the
figure or robot by its path relative to OUT_DIR, in this source tree.
"""
import argparse
import math
import os
import random
import re

HERE = os.path.dirname(os.path.abspath(__file__))
ASSETS = os.path.normpath(os.path.join(HERE, "..", "assets"))

# Where each family's scene comes from and what its table offers: the template scene (its arms,
# its table and, for a robot, its object and plan3d sections are kept), the table top's height
# and extent (m), and where the obstacles off the way are drawn (x range and |y| bound, or
# polar about the robot's base: radius range and |bearing| bound in degrees).
PERSON = {
    "template": os.path.join(HERE, "..", "tests", "data", "scenes", "human_mug.yaml"),
    "top": 0.72, "table": {"x": (0.38, 1.18), "y": (-0.60, 0.60)},
    "clutter": {"x": (0.42, 1.05), "y": 0.5},
}
PANDA = {
    "template": os.path.join(ASSETS, "scenes", "panda_box.yaml"),
    "top": 0.0, "table": {"x": (-0.25, 0.95), "y": (-0.70, 0.70)},
    "clutter": {"r": (0.25, 0.75), "bearing": 120},
}

# What each family moves: the prop (or the template's own object), its footprint radius (m),
# where its start and goal are drawn (x range and |y| bound within the seated person's reach, or
# polar about the robot's base) and, for a prop lying otherwise, its pitch and centre height.
OBJECTS = {
    "one_hand": [
        {"prop": "mug", "radius": 0.06, "x": (0.42, 0.66), "y": 0.42},
        {"prop": "parcel", "radius": 0.06, "x": (0.42, 0.66), "y": 0.42},
        # standing on its tail edge (a lying book offers a hand no grip: no span grasp yet)
        {"prop": "book", "radius": 0.09, "x": (0.45, 0.64), "y": 0.40, "pitch": 90, "z": 0.12},
    ],
    "two_hands": [
        {"prop": "box", "radius": 0.18, "x": (0.50, 0.64), "y": 0.25},
    ],
    "panda": [
        {"prop": None, "name": "box", "radius": 0.04, "r": (0.35, 0.70), "bearing": 110, "z": 0.03},
    ],
}
SETTING = {"one_hand": PERSON, "two_hands": PERSON, "panda": PANDA}

# Obstacles: box size (x, y, z) or a cylinder (radius, height), as they stand on the table.
OBSTACLES = [
    {"kind": "book lying", "box": (0.24, 0.17, 0.03), "color": (0.55, 0.12, 0.10)},
    {"kind": "book standing", "box": (0.03, 0.17, 0.24), "color": (0.16, 0.30, 0.50)},
    {"kind": "cup", "cylinder": (0.04, 0.10), "color": (0.90, 0.88, 0.80)},
    {"kind": "box", "box": (0.16, 0.12, 0.10), "color": (0.62, 0.50, 0.32)},
    {"kind": "tall box", "box": (0.08, 0.08, 0.20), "color": (0.40, 0.55, 0.35)},
]


def footprint(obs):
    if "cylinder" in obs:
        return obs["cylinder"][0]
    return 0.5 * math.hypot(obs["box"][0], obs["box"][1])


def sections(text):
    """The template's top-level sections by key, each its text from the key's line on."""
    out, key = {}, None
    for line in text.splitlines(keepends=True):
        if line[:1].isalpha() and ":" in line:
            key = line.split(":", 1)[0]
            out[key] = ""
        if key is not None:
            out[key] += line
    return out


def template_parts(out, setting):
    """The template scene's sections, its arms' file names made relative to `out`; the
    obstacles section without its key line (the table, and the floor where there is one)."""
    tdir = os.path.dirname(os.path.abspath(setting["template"]))
    parts = sections(open(setting["template"]).read())
    rel = os.path.relpath(tdir, os.path.abspath(out))
    parts["arms"] = re.sub(r"urdf: (\S+)", lambda m: "urdf: " + os.path.normpath(os.path.join(rel, m.group(1))),
                           parts["arms"]).rstrip("\n") + "\n\n"
    parts["obstacles"] = parts["obstacles"].split("\n", 1)[1].rstrip("\n") + "\n"
    return parts


def draw_pose(rng, spec):
    if "r" in spec:
        r, bearing = rng.uniform(*spec["r"]), math.radians(rng.uniform(-spec["bearing"], spec["bearing"]))
        return r * math.cos(bearing), r * math.sin(bearing), rng.uniform(-180, 180)
    x = rng.uniform(*spec["x"])
    y = rng.uniform(-spec["y"], spec["y"])
    return x, y, rng.uniform(-180, 180)


def clear_of(x, y, r, taken, margin=0.03):
    return all(math.hypot(x - a, y - b) > r + rb + margin for a, b, rb in taken)


def on_table(setting, x, y, r):
    t = setting["table"]
    return t["x"][0] + r < x < t["x"][1] - r and t["y"][0] + r < y < t["y"][1] - r


def draw_obstacles(rng, setting, start, goal, spec, count):
    """Obstacles clear of the object's start and goal and of each other; the first of them, on
    half of the variants, stands across the line from start to goal."""
    taken = [(start[0], start[1], spec["radius"]), (goal[0], goal[1], spec["radius"])]
    if "r" in setting["clutter"]:
        taken.append((0.0, 0.0, 0.12))  # the robot's base
    out, between = [], 0
    for i in range(count):
        obs = rng.choice(OBSTACLES)
        r = footprint(obs)
        across = i == 0 and rng.random() < 0.5
        for _ in range(200):
            if across:
                t = rng.uniform(0.4, 0.6)
                x = start[0] + t * (goal[0] - start[0]) + rng.uniform(-0.02, 0.02)
                y = start[1] + t * (goal[1] - start[1]) + rng.uniform(-0.02, 0.02)
                line = math.degrees(math.atan2(goal[1] - start[1], goal[0] - start[0]))
                yaw = line + rng.uniform(-20, 20)  # its wide side across the way (boxes' x across)
            else:
                x, y, yaw = draw_pose(rng, setting["clutter"])
            if on_table(setting, x, y, r) and clear_of(x, y, r, taken):
                taken.append((x, y, r))
                out.append((obs, x, y, yaw))
                between += across
                break
    return out, between


def obstacle_yaml(obs, x, y, yaw, k, top):
    c = "[%.2f, %.2f, %.2f]" % obs["color"]
    if "cylinder" in obs:
        r, h = obs["cylinder"]
        shape = "{cylinder: {radius: %.3f, length: %.3f}, xyz: [%.3f, %.3f, %.4f], color: %s}" % (
            r, h, x, y, top + h / 2, c)
    else:
        sx, sy, sz = obs["box"]
        shape = "{box: [%.3f, %.3f, %.3f], xyz: [%.3f, %.3f, %.4f], rpy: [0, 0, %.1f], color: %s}" % (
            sx, sy, sz, x, y, top + sz / 2, yaw, c)
    return "  - name: obstacle%d   # %s\n    shapes:\n      - %s\n" % (k, obs["kind"], shape)


def person_tail(name, spec, top):
    """A person's scene after its states: the plan3d section and the view."""
    return ("\nplan3d:\n  workspace: {min: [0.3, -0.55, %.2f], max: [1.1, 0.55, 1.2]}\n" % (top - 0.01) +
            "  payload: {person.right: 2.5, person.left: 2.5}\n  approach: 0.07\n"
            "\nview:\n  eye: [1.6, -1.4, 1.5]\n  target: [0.55, 0.0, 0.85]\n"
            '  caption: "%s: the %s across the table"\n' % (name, spec["prop"]))


def object_name(spec):
    return spec["prop"] or spec["name"]


def scene_yaml(name, family, spec, start, goal, obstacles, parts):
    setting = SETTING[family]
    top = setting["top"]
    lines = [
        "# Generated by scripts/make_variants.py (family %s): %s moved on the table, %d obstacles.\n"
        % (family, object_name(spec), len(obstacles)),
        "name: %s\n\n" % name,
        parts["arms"],
        ("object:\n  prop: %s\n\n" % spec["prop"]) if spec["prop"] else parts["object"],
        "obstacles:\n",
        parts["obstacles"],
    ]
    lines += [obstacle_yaml(o, x, y, yaw, k, top) for k, (o, x, y, yaw) in enumerate(obstacles)]
    for state, (x, y, yaw) in (("initial", start), ("goal", goal)):
        arms_line = "  arms: %s\n" % parts[state].split("arms:", 1)[1].strip() if not spec["prop"] else ""
        lines.append("\n%s:\n  object: {xyz: [%.3f, %.3f, %.3f], rpy: [0, %g, %.1f]}\n  resting_on: table\n%s"
                     % (state, x, y, top + spec.get("z", 0), spec.get("pitch", 0), yaw, arms_line))
    if spec["prop"]:
        lines.append(person_tail(name, spec, top))
    else:
        view = parts["view"].replace(parts["view"].split("caption:", 1)[1],
                                     ' "%s: the %s across the table"\n' % (name, object_name(spec)))
        lines += ["\n", parts["plan3d"].rstrip("\n") + "\n\n", view]
    return "".join(lines)


MANIFEST_COLUMNS = ["name", "family", "object", "obstacles", "between", "start", "goal"]


def pose_text(pose):
    """A start or goal pose (x, y, yaw) as the manifest writes it."""
    return "%.3f %.3f %.1f" % tuple(pose)


def write_manifest(out, rows):
    """OUT/variants.tsv, which scripts/variants_sweep.py reads: a header, then a row per variant
    (its MANIFEST_COLUMNS, as strings); written whole or not at all."""
    tmp = os.path.join(out, "variants.tsv.tmp")
    with open(tmp, "w") as f:
        f.write("\t".join(MANIFEST_COLUMNS) + "\n")
        f.writelines("\t".join(r) + "\n" for r in rows)
    os.replace(tmp, os.path.join(out, "variants.tsv"))


def variant(family, seed, k, parts):
    """Variant K of a family: its name, scene text and manifest row."""
    rng = random.Random("%s/%d/%d" % (family, seed, k))
    spec = rng.choice(OBJECTS[family])
    start = draw_pose(rng, spec)
    goal = draw_pose(rng, spec)
    while math.hypot(goal[0] - start[0], goal[1] - start[1]) < 0.15:
        goal = draw_pose(rng, spec)
    obstacles, between = draw_obstacles(rng, SETTING[family], start, goal, spec, rng.randint(0, 3))
    name = "%s_s%d_%03d" % (family, seed, k)
    row = [name, family, object_name(spec), str(len(obstacles)), str(between), pose_text(start), pose_text(goal)]
    return name, scene_yaml(name, family, spec, start, goal, obstacles, parts[family]), row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out")
    ap.add_argument("-n", type=int, default=50, help="variants per family (default 50)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--family", action="append", choices=sorted(OBJECTS), help="(repeatable; default all)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    parts = {family: template_parts(a.out, SETTING[family]) for family in OBJECTS}
    rows = []
    for family in a.family or sorted(OBJECTS):
        for k in range(a.n):
            name, text, row = variant(family, a.seed, k, parts)
            with open(os.path.join(a.out, name + ".yaml"), "w") as f:
                f.write(text)
            rows.append(row)
    write_manifest(a.out, rows)
    print("%d variants in %s" % (len(rows), a.out))


if __name__ == "__main__":
    main()
