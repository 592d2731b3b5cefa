#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# How long the view keeps changing on screen after a click stops a spin, as
# another X client sees it (xwd grabs of a private Xvfb). A slow renderer
# shows the problem best: a big mesh with level of detail off.
#   scripts/measure-spin-stop.sh [BUILD_DIR] [MESH] [TRIALS]
# LOD=true runs it with level of detail on (the spin then draws the proxy).
# Prints one line per trial: the last time (ms after the click) at which the
# view's pixels changed, and the grab interval.
set -euo pipefail
build=${1:-build}
mesh=${2:-$build/bench-inputs/grid-1M.ply}
trials=${3:-4}
[ -f "$mesh" ] || "$build/bench/make_inputs" --sizes 1M >/dev/null
work=$(mktemp -d)
trap 'kill $app $xvfb 2>/dev/null || true; [ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
display=:$((90 + RANDOM % 100))
Xvfb "$display" -screen 0 1280x1024x24 -noreset >/dev/null 2>&1 &
xvfb=$!
export DISPLAY=$display
sleep 1
# Its own settings: level of detail off, so every frame draws the whole mesh.
mkdir -p "$work/config/quatview"
printf '[view]\nlevelOfDetail=%s\nspin=true\n' "${LOD:-false}" >"$work/config/quatview/quatview.conf"
XDG_CONFIG_HOME=$work/config "$build/bin/quatview" "$mesh" >/dev/null 2>&1 &
app=$!
sleep 8
xdotool search --sync --name '^quatview$' windowfocus --sync
for trial in $(seq 1 "$trials"); do
  xdotool mousemove 700 350 mousedown 1 mousemove 720 350 mousemove 740 352 \
    mousemove 760 354 mousemove 780 356 mouseup 1
  sleep 1.5
  xdotool click 1
  t0=$(date +%s%N)
  times=()
  for i in $(seq 1 16); do
    xwd -root -silent >"$work/g$i.xwd"
    times[$i]=$((($(date +%s%N) - t0) / 1000000))
  done
  last=0
  for i in $(seq 1 16); do
    convert "xwd:$work/g$i.xwd" -crop 900x600+300+40 +repage "rgb:$work/g$i.rgb"
    if [ "$i" -gt 1 ] && ! cmp -s "$work/g$((i - 1)).rgb" "$work/g$i.rgb"; then
      last=${times[$i]}
    fi
  done
  [ -n "${KEEP:-}" ] && mkdir -p "$KEEP/$trial" && cp "$work"/g*.rgb "$KEEP/$trial/"
  echo "trial $trial: last change ${last} ms after the click (a grab every $((times[16] / 16)) ms)"
done
