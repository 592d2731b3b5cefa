#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The AppStream screenshot, made by the build: a batch render of the sample
# (the generated knot) coloured by its mean curvature, with its colour bar.
#   render-screenshot.sh QUATVIEW OUT.png WIDTHxHEIGHT
# Batch rendering needs an X display: the one there is, else a private Xvfb.
set -euo pipefail
quatview=$1 out=$2 size=$3
args=(--batch --size "$size" --color-by mean-curvature --scalar-bar --screenshot "$out.tmp.png")
export ASAN_OPTIONS=detect_leaks=0 # a sanitizer build's leak report must not fail the build
if [ -n "${DISPLAY:-}" ]; then
  "$quatview" "${args[@]}"
elif command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1280x1024x24" "$quatview" "${args[@]}"
else
  echo "render-screenshot.sh: no X display and no xvfb-run (apt-get install xvfb xauth)," \
    "or configure with -DQUATVIEW_DESKTOP_FILES=OFF" >&2
  exit 1
fi
mv "$out.tmp.png" "$out"
