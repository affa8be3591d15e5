#!/bin/sh
# Draws the right hand's generated grasps of every prop of the library (docs/formats.md,
# "Props"; docs/plan3d.md, "Generated grasps"): each prop put in place of the mug of
# tests/data/scenes/human_mug.yaml, in front of the person's right side, and drawn with
# `taskanim grasps` into DIR/PROP_grasps.jpg (default docs/images/props): at the first of a few
# places and turns where the right hand reaches some of its grasps collision-free.
#   scripts/prop_grasps.sh [-b TASKANIM] [-o DIR] [PROP ...]
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
taskanim=$here/build/taskanim
out=$here/docs/images/props
while [ $# -gt 0 ]; do
  case "$1" in
    -b) taskanim=$2; shift 2 ;;
    -o) out=$2; shift 2 ;;
    -*) echo "usage: $0 [-b TASKANIM] [-o DIR] [PROP ...]" >&2; exit 2 ;;
    *) break ;;
  esac
done
props=${*:-"book box chess_box king mug open_box parcel pawn toy_robot"}
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
start="object: {xyz: \[0.50, -0.25, 0.72\], rpy: \[0, 0, 90\]}"
for prop in $props; do
  drawn=0
  # x y z roll pitch yaw: on the table in its first placement; the book, which no hand takes up
  # lying flat, standing on its tail edge (its "standing" placement).
  places="0.50 -0.15 0.72 0 0 90|0.50 -0.15 0.72 0 0 0|0.46 -0.20 0.72 0 0 45|0.46 -0.20 0.72 0 0 135|0.55 -0.10 0.72 0 0 90"
  [ "$prop" = book ] && places="0.50 -0.15 0.84 0 90 0|$places"
  IFS='|'
  for place in $places; do
    unset IFS
    set -- $place
    scene=$tmp/$prop.yaml
    # The scene's relative paths made absolute: it is written to a temporary folder.
    sed -e "s#prop: mug#prop: $prop#" -e "s#$start#object: {xyz: [$1, $2, $3], rpy: [$4, $5, $6]}#" \
        -e "s#\.\./\.\./\.\./assets/#$here/assets/#" "$here/tests/data/scenes/human_mug.yaml" > "$scene"
    if "$taskanim" grasps "$scene" --hand person.right -o "$tmp/$prop.png" > "$tmp/$prop.txt" 2>&1; then
      echo "$prop at ($1, $2, $3) rpy ($4, $5, $6) deg: $(tail -n 1 "$tmp/$prop.txt")"
      ffmpeg -loglevel error -y -i "$tmp/$prop.png" -q:v 4 "$out/${prop}_grasps.jpg"
      drawn=1
      break
    fi
  done
  [ "$drawn" -eq 1 ] || echo "$prop: the right hand reaches none of its grasps at any of the places tried"
done
