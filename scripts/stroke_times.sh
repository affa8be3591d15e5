#!/bin/sh
# The figure examples' strokes against MTM-1 (docs/humanik.md, "How long a person's motion
# lasts"): plans each example (scripts/plan3d_sweep.sh, its options passed on: -n SEEDS,
# -b TASKANIM, -o DIR), takes `taskanim motion --csv` of each, and tallies the leading strokes of
# 10-61 cm within 25 % of MTM-1 case B (Reach for transits, Move for transfers) and those of 10 cm
# or more peaking at 0.5-1.2 m/s; lists the ones that miss.
#   scripts/stroke_times.sh [-n SEEDS] [-b TASKANIM]
set -u
out=$(mktemp -d)
# -o DIR: the plans and tallies go there (the sweep's own -o).
prev=""
for a in "$@"; do
  [ "$prev" = "-o" ] && out=$a && mkdir -p "$out"
  prev=$a
done
"$(dirname "$0")/plan3d_sweep.sh" -s "human_glasses human_chess_box human_hand_over" -m -o "$out" "$@" > "$out/sweep.txt"
tail -n 1 "$out/sweep.txt"
for f in "$out"/*.csv; do tail -n +2 "$f" | sed "s|^|$(basename "$f" .csv),|"; done > "$out/strokes.csv"
# Columns: plan, segment, stroke, kind, hand, length_m, distance_m, ratio, straight_way_blocked, reversals,
# reversing_joint, jerk/path, jerk/straight, duration_s, peak_speed_m_s, duration_over_mtm, leading.
awk -F, '
  $17 == 1 && $6 >= 0.10 && $6 <= 0.61 { n++; if ($16 < 0.75 || $16 > 1.25) { miss++; print "MTM:  " $1 " segment " $2 " stroke " $3 " " $4 ", " $6 " m" ($9 ? " round an obstacle" : "") ": " $14 " s, " $16 " x MTM-1 case B" } }
  $17 == 1 && $6 >= 0.10 { m++; if ($15 < 0.5 || $15 > 1.2) { slow++; print "peak: " $1 " segment " $2 " stroke " $3 ", " $15 " m/s" } }
  END { printf "%d of %d leading strokes of 10-61 cm within 25 %% of MTM-1 case B; %d of %d of 10 cm or more peak at 0.5-1.2 m/s (files in '"$out"')\n", n - miss, n, m - slow, m }' "$out/strokes.csv"
