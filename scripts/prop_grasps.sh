#!/bin/sh
# Draws the right hand's generated grasps of every prop of the library (docs/formats.md,
# "Props"; docs/plan3d.md, "Generated grasps"): each prop put in place of the mug of
# tests/data/scenes/human_mug.yaml, 15 cm to the right of the person's middle, and drawn with
# `taskanim grasps` into DIR/PROP_grasps.jpg (default docs/images/props).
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
  scene=$tmp/$prop.yaml
  # The scene's relative paths stay right: it is written beside the mug scene's folder.
  sed -e "s#prop: mug#prop: $prop#" -e "s#$start#object: {xyz: [0.50, -0.15, 0.72], rpy: [0, 0, 90]}#" \
      -e "s#\.\./\.\./\.\./assets/#$here/assets/#" "$here/tests/data/scenes/human_mug.yaml" > "$scene"
  echo "$prop:"
  if "$taskanim" grasps "$scene" --hand person.right -o "$tmp/$prop.png" | tail -1; then
    ffmpeg -loglevel error -y -i "$tmp/$prop.png" -q:v 4 "$out/${prop}_grasps.jpg"
  fi
done
