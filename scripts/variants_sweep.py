#!/usr/bin/env python3
"""Plans every generated variant of scripts/make_variants.py as a user would and tabulates the
outcome (docs/benchmarks.md, "Generated variants"):

- `taskanim check`: a variant where no hand reaches any grasp without collision at the start or
  at the goal, or where no assignment of its grasp classes holds the object there (both hands at
  once for the box), is **unreachable** (IK and collision tests of the two ends, independent of
  the planner's search);
- `taskanim plan` (its seeds, time limit), then `taskanim validate` on the result;
- `taskanim motion --csv`: per stroke, the human-motion targets (at most one reversal per joint,
  jerk within 2x of the minimum-jerk profile along the same path, hand path within 1.3 of the
  straight distance where nothing obstructs the straight way).

    scripts/variants_sweep.py DIR [--seeds 1] [--robot-seeds 1,2,3] [-b TASKANIM] [--time-limit S]
                              [--table OUT.md] [--only NAME,NAME]

A scene with a person is planned on --seeds (default 1: it plans the same on every seed, so the
scenes vary instead); a scene of robots alone on --robot-seeds (default 1, 2 and 3: their
transits are random).

Prints a line per run and the summary table (markdown); --table also writes it to a file.
"""
import argparse
import csv
import os
import re
import statistics
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def unreachable(binary, scene):
    """Where the check finds the object cannot be held at the start or goal, or None: no hand
    reaches any grasp without collision (its IK test, one hand at a time), or no assignment of
    the scene's grasp classes holds it (both hands at once for a two-hand class)."""
    p = subprocess.run([binary, "check", scene], capture_output=True, text=True)
    for line in p.stderr.splitlines():
        for why, tag in (("no arm reaches any grasp location", ""), ("no motion grasp assignment holds", ", no hold of its classes")):
            if why in line:
                return ("initial" if ": initial:" in line else "goal") + tag
    return None


def strokes(binary, plan, tmp):
    """(strokes, strokes meeting every target) of a plan's human motions."""
    out = os.path.join(tmp, "motion.csv")
    if os.path.exists(out):
        os.remove(out)  # the last plan's
    if subprocess.run([binary, "motion", plan, "--csv", out], capture_output=True).returncode != 0 or not os.path.exists(out):
        return 0, 0
    n = good = 0
    with open(out) as f:
        for r in csv.DictReader(f):
            n += 1
            straight = r["straight_way_blocked"] == "1" or float(r["ratio"]) <= 1.3
            good += int(r["reversals"]) <= 1 and float(r["jerk_over_path_profile"]) <= 2.0 and straight
    return n, good


def reason(stderr):
    """The last line that says why, without the command's prefix; for a manipulation path that
    could not be linked, the last thing that failed."""
    lines = [l for l in stderr.strip().splitlines() if "error" in l or "no path" in l or "invalid" in l]
    text = (lines[-1] if lines else stderr.strip().splitlines()[-1] if stderr.strip() else "?")
    text = re.sub(r"^.*?(error: |no manipulation path \([^)]*\): )", "", text)
    last = re.search(r"\(last: (.*)\)$", text)
    return ("linking the transfers: " + last.group(1) if last else text)[:140]


def run(binary, scene, seed, limit, tmp):
    plan = os.path.join(tmp, "plan.json")
    t0 = time.time()
    p = subprocess.run([binary, "plan", scene, "-o", plan, "--quiet", "--seed", str(seed),
                        "--time-limit", str(limit)], capture_output=True, text=True)
    dt = time.time() - t0
    if p.returncode != 0:
        return {"status": "failed", "time": dt, "why": reason(p.stderr), "strokes": (0, 0)}
    v = subprocess.run([binary, "validate", plan], capture_output=True, text=True)
    if v.returncode != 0:
        return {"status": "invalid", "time": dt, "why": reason(v.stdout + v.stderr), "strokes": (0, 0)}
    return {"status": "valid", "time": dt, "why": "", "strokes": strokes(binary, plan, tmp)}


def table(rows):
    """The summary per family and in all, as markdown."""
    fams = sorted({r["family"] for r in rows}) + ["all"]
    out = ["| family | variants | unreachable | runs (solvable) | planned | valid | valid share | "
           "median plan s | strokes meeting the targets |", "|---|---|---|---|---|---|---|---|---|"]
    for fam in fams:
        rs = [r for r in rows if fam == "all" or r["family"] == fam]
        names = {r["name"] for r in rs}
        unr = {r["name"] for r in rs if r["status"] == "unreachable"}
        runs = [r for r in rs if r["status"] != "unreachable"]
        planned = sum(r["status"] != "failed" for r in runs)
        valid = [r for r in runs if r["status"] == "valid"]
        n_str = sum(r["strokes"][0] for r in valid)
        good = sum(r["strokes"][1] for r in valid)
        med = statistics.median([r["time"] for r in valid]) if valid else 0
        share = 100.0 * len(valid) / len(runs) if runs else 0
        out.append("| %s | %d | %d (%.0f %%) | %d | %d | %d | %.1f %% | %.2f | %d of %d (%.1f %%) |" % (
            fam, len(names), len(unr), 100.0 * len(unr) / max(1, len(names)), len(runs), planned, len(valid),
            share, med, good, n_str, 100.0 * good / max(1, n_str)))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--seeds", default="1", help="comma-separated, for scenes with a person (default 1: "
                    "a person-only scene plans the same on every seed)")
    ap.add_argument("--robot-seeds", default="1,2,3", help="comma-separated, for scenes of robots alone")
    ap.add_argument("-b", default=os.path.join(HERE, "..", "build", "taskanim"), help="the taskanim binary")
    ap.add_argument("--time-limit", type=float, default=60)
    ap.add_argument("--table", help="also write the summary table here")
    ap.add_argument("--only", help="comma-separated variant names")
    a = ap.parse_args()
    with open(os.path.join(a.dir, "variants.tsv")) as f:
        variants = list(csv.DictReader(f, delimiter="\t"))
    if a.only:
        keep = set(a.only.split(","))
        variants = [v for v in variants if v["name"] in keep]
    seeds = [int(s) for s in a.seeds.split(",")]
    robot_seeds = [int(s) for s in a.robot_seeds.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, v in enumerate(variants):
            scene = os.path.join(a.dir, v["name"] + ".yaml")
            where = unreachable(a.b, scene)
            if where:
                rows.append({**v, "seed": 0, "status": "unreachable", "time": 0, "why": where, "strokes": (0, 0)})
                print("[%d/%d] %s: unreachable at the %s" % (i + 1, len(variants), v["name"], where), flush=True)
                continue
            with open(scene) as f:
                has_person = "ik: humanik" in f.read()
            for s in seeds if has_person else robot_seeds:
                r = {**v, "seed": s, **run(a.b, scene, s, a.time_limit, tmp)}
                rows.append(r)
                print("[%d/%d] %s seed %d: %s %.1f s %s strokes %d/%d %s" % (
                    i + 1, len(variants), v["name"], s, r["status"], r["time"],
                    v["object"] + " obst " + v["obstacles"] + "/" + v["between"], r["strokes"][1],
                    r["strokes"][0], r["why"]), flush=True)
    text = table(rows)
    print(text)
    if a.table:
        with open(a.table, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
