#!/usr/bin/env python3
"""Seeded variants of the two "elbows round obstacles" scenes of issue 31 (docs/benchmarks.md,
"Reaching into a box and between uprights"): the toy robot lifted out of the open box, and the
mug put onto the shelf between its uprights, each with the box or shelf moved and turned on the
table and the object's start (and the toy's goal) drawn at random. Nothing is hand-picked:
variant K of a family is a pure function of (family, seed, K).

    scripts/make_elbow_variants.py OUT_DIR [-n PER_FAMILY] [--seed S] [--free-yaw]

Families:
  toy_box    tests/data/scenes/human_toy_out_of_box.yaml: the box 0.55-0.62 m out, 0.12 m either
             side, turned up to 25 deg; the toy anywhere on the box's floor with 4 cm to spare
             from the walls (turned up to 40 deg from the box); its goal on the table at the
             front, on the side away from the box (0.45-0.55 m out, 0.28-0.40 m to the side),
             turned up to 40 deg; with --free-yaw, turned any way (`yaw: free`)
  mug_shelf  tests/data/scenes/human_mug_shelf.yaml: the shelf 0.55-0.65 m out, 0.05 m right to
             0.15 m left, turned up to 20 deg; the mug at the person's right front (0.45-0.55 m
             out, 0.25-0.38 m right), turned any way; its goal the shelf's board (yaw free)

Writes OUT_DIR/NAME.yaml for each and OUT_DIR/variants.tsv (scripts/make_variants.py's
manifest, written by its write_manifest), which scripts/variants_sweep.py reads.
"""
import argparse
import math
import os
import random
import re

from make_variants import pose_text, write_manifest

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.normpath(os.path.join(HERE, "..", "tests", "data", "scenes"))
TEMPLATES = {"toy_box": "human_toy_out_of_box.yaml", "mug_shelf": "human_mug_shelf.yaml"}


def replace_once(text, old, new):
    if text.count(old) != 1:
        raise SystemExit(f"make_elbow_variants: the template no longer has exactly one '{old}'")
    return text.replace(old, new)


def toy_box(rng, free_yaw):
    bx, by, byaw = rng.uniform(0.55, 0.62), rng.uniform(-0.12, 0.12), rng.uniform(-25, 25)
    dx, dy = rng.uniform(-0.06, 0.06), rng.uniform(-0.03, 0.03)
    c, s = math.cos(math.radians(byaw)), math.sin(math.radians(byaw))
    start = (bx + c * dx - s * dy, by + s * dx + c * dy, byaw + rng.uniform(-40, 40))
    side = -1.0 if by > -0.02 else 1.0
    goal = (rng.uniform(0.45, 0.55), side * rng.uniform(0.28, 0.40), rng.uniform(-40, 40))
    edits = [("    xyz: [0.55, 0.0, 0.72]\n", f"    xyz: [{bx:.4f}, {by:.4f}, 0.72]\n    rpy: [0, 0, {byaw:.2f}]\n"),
             ("object: {xyz: [0.55, 0.0, 0.73], rpy: [0, 0, 0]}",
              f"object: {{xyz: [{start[0]:.4f}, {start[1]:.4f}, 0.73], rpy: [0, 0, {start[2]:.2f}]}}"),
             ("object: {xyz: [0.50, -0.35, 0.72], rpy: [0, 0, 0]}",
              f"object: {{xyz: [{goal[0]:.4f}, {goal[1]:.4f}, 0.72], rpy: [0, 0, {goal[2]:.2f}]}}")]
    if free_yaw:
        edits.append(("  resting_on: table\n", "  resting_on: table\n  yaw: free\n"))
    return "toy_robot", start, goal, edits


def mug_shelf(rng, free_yaw):
    sx, sy, syaw = rng.uniform(0.55, 0.65), rng.uniform(-0.05, 0.15), rng.uniform(-20, 20)
    start = (rng.uniform(0.45, 0.55), -rng.uniform(0.25, 0.38), rng.uniform(-180, 180))
    goal = (sx, sy, syaw + 90)
    edits = [("    xyz: [0.58, 0.09, 0.72]\n    rpy: [0, 0, 15]\n", f"    xyz: [{sx:.4f}, {sy:.4f}, 0.72]\n    rpy: [0, 0, {syaw:.2f}]\n"),
             ("object: {xyz: [0.455, -0.285, 0.72], rpy: [0, 0, -60]}",
              f"object: {{xyz: [{start[0]:.4f}, {start[1]:.4f}, 0.72], rpy: [0, 0, {start[2]:.2f}]}}"),
             ("object: {xyz: [0.58, 0.09, 0.88], rpy: [0, 0, 105]}",
              f"object: {{xyz: [{goal[0]:.4f}, {goal[1]:.4f}, 0.88], rpy: [0, 0, {goal[2]:.2f}]}}")]
    return "mug", start, goal, edits


def variant(family, seed, k, out, free_yaw):
    rng = random.Random(f"{family}/{seed}/{k}")
    prop, start, goal, edits = {"toy_box": toy_box, "mug_shelf": mug_shelf}[family](rng, free_yaw)
    with open(os.path.join(SCENES, TEMPLATES[family])) as f:
        text = f.read()
    for old, new in edits:
        text = replace_once(text, old, new)
    name = f"{family}_s{seed}_{k:03d}"
    text = replace_once(text, "name: " + TEMPLATES[family][:-5] + "\n", f"name: {name}\n")
    # The figure by its path from OUT_DIR.
    urdf = re.search(r"urdf: (\S+)", text).group(1)
    figure = os.path.normpath(os.path.join(SCENES, urdf))
    text = replace_once(text, "urdf: " + urdf, "urdf: " + os.path.relpath(figure, out))
    with open(os.path.join(out, name + ".yaml"), "w") as f:
        f.write(text)
    return [name, family, prop, "1", "0", pose_text(start), pose_text(goal)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out")
    ap.add_argument("-n", type=int, default=10, help="variants per family (default 10)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--free-yaw", action="store_true", help="the toy's goal turned any way (yaw: free)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = [variant(family, a.seed, k, a.out, a.free_yaw) for family in sorted(TEMPLATES) for k in range(a.n)]
    write_manifest(a.out, rows)
    print(f"wrote {len(rows)} variants to {a.out}")


if __name__ == "__main__":
    main()
