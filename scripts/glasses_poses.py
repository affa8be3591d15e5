#!/usr/bin/env python3
"""human_glasses.yaml with its written grasps and grasp classes taken out (the props library's
glasses: grasps generated for each hand, the default classes) at seeded poses on the table, moved
up to 5 cm from where the scene puts them and turned up to 30 deg (docs/plan3d.md, "Generated
grasps"): plans each with `taskanim plan`, validates it with `taskanim validate`, and
tallies what planned and validated, with the plan's time.

    scripts/glasses_poses.py [-n POSES] [--seed S] [-b TASKANIM] [--keep DIR]
"""
import argparse
import math
import os
import random
import re
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "assets", "scenes", "human_glasses.yaml")
START = "object: {xyz: [0.48, 0.0, 0.7475]}"


def generated_scene(text):
    """The scene with the props library's glasses for its object and no grasp classes."""
    start, end = text.index("\nobject:\n"), text.index("\nobstacles:\n")
    text = text[:start] + "\nobject:\n  prop: glasses\n" + text[end:]
    start = text.index("  grasp_classes:\n")
    end = text.index("\nview:")
    return text[:start] + text[end:]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-n", type=int, default=10, help="poses (default 10)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("-b", default=os.path.join(HERE, "..", "build", "taskanim"), help="the taskanim binary")
    ap.add_argument("--keep", help="write each pose's scene and plan here")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    text = open(SCENE).read()
    if START not in text:
        raise SystemExit(f"{SCENE}: its start pose is not '{START}'")
    text = generated_scene(text.replace("../", os.path.join(HERE, "..", "assets") + "/"))
    valid, times = 0, []
    out = a.keep or tempfile.mkdtemp()
    os.makedirs(out, exist_ok=True)
    for i in range(a.n):
        r, angle = 0.05 * math.sqrt(rng.uniform(0, 1)), rng.uniform(0, 2 * math.pi)
        x, y, yaw = 0.48 + r * math.cos(angle), r * math.sin(angle), rng.uniform(-30, 30)
        scene, plan = os.path.join(out, f"glasses_{i}.yaml"), os.path.join(out, f"glasses_{i}.json")
        with open(scene, "w") as f:
            f.write(text.replace(START, "object: {xyz: [%.3f, %.3f, 0.7475], rpy: [0, 0, %.1f]}" % (x, y, yaw)))
        t0 = time.time()
        p = subprocess.run([a.b, "plan", scene, "-o", plan, "--quiet"], capture_output=True, text=True)
        dt = time.time() - t0
        ok = p.returncode == 0 and subprocess.run([a.b, "validate", plan], capture_output=True).returncode == 0
        valid += ok
        times.append(dt)
        why = "" if p.returncode == 0 else p.stderr.strip().splitlines()[-1][:100]
        lines = p.stdout.splitlines()
        summary = lines[0].split(": ", 1)[-1].split(" -> ")[0] if lines else ""
        print(f"{i + 1:2d}  {x:.3f} {y:+.3f} {yaw:+6.1f}  {'valid ' if ok else 'failed'} {dt:5.1f} s  {summary or why}", flush=True)
    times.sort()
    print(f"{valid} of {a.n} planned and valid; median plan {times[len(times) // 2]:.1f} s")


if __name__ == "__main__":
    main()
