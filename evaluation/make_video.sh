#!/usr/bin/env bash
# Turns the PNG frames of `xpmarl-sumo --gui --screenshot-dir DIR` into a video with Debian's ffmpeg.
# usage: evaluation/make_video.sh DIR OUT.mp4|OUT.gif [FPS]
# FPS defaults to 20, real time for one frame per 50 ms step; with --screenshot-every N give 20/N.
set -euo pipefail
if [[ $# -lt 2 || $# -gt 3 ]]; then
  echo "usage: $0 DIR OUT.mp4|OUT.gif [FPS]" >&2
  exit 2
fi
dir=$1 out=$2 fps=${3:-20}
command -v ffmpeg >/dev/null || { echo "$0: error: ffmpeg not found (apt-get install ffmpeg)" >&2; exit 2; }
compgen -G "$dir/frame_*.png" >/dev/null || { echo "$0: error: no frame_*.png in '$dir'" >&2; exit 2; }
input=(-y -loglevel error -framerate "$fps" -pattern_type glob -i "$dir/frame_*.png")
case "$out" in
  *.mp4) ffmpeg "${input[@]}" -vf "scale=trunc(iw/2)*2:trunc(ih/2)*2" -c:v libx264 -pix_fmt yuv420p "$out" ;;
  *.gif) ffmpeg "${input[@]}" -vf "scale=640:-1:flags=lanczos,split[a][b];[a]palettegen[p];[b][p]paletteuse" "$out" ;;
  *) echo "$0: error: OUT must end in .mp4 or .gif, got '$out'" >&2; exit 2 ;;
esac
echo "$out"
