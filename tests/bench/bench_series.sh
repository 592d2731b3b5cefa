#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Issue 31's series benchmark: a series of STEPS steps of about TRIANGLES
# triangles each (a wavy sheet whose height and "temp" change with time,
# written by VTK's XML writer as a simulation would), played through
# quatview's step cache (bench_series_play) and loaded step by step by
# ParaView's pvbatch (a PVD reader updated at every time of its animation
# scene), alternating, ROUNDS times. Prints a markdown table of medians.
#   tests/bench/bench_series.sh BUILD_DIR [STEPS] [TRIANGLES] [ROUNDS]
set -euo pipefail
BUILD_DIR=$(cd "$1" && pwd)
STEPS=${2:-50}
TRIANGLES=${3:-1000000}
ROUNDS=${4:-3}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
DIR=${QUATVIEW_BENCH_INPUTS:-$BUILD_DIR/bench-inputs}/series-$STEPS-$TRIANGLES
PV_PATH=$("$ROOT/scripts/setup-paraview.sh" | tail -n1 | cut -d= -f2-)
PYTHON=/usr/bin/python3

if [ ! -f "$DIR/run.pvd" ]; then
  mkdir -p "$DIR"
  echo "bench_series: writing $STEPS steps of $TRIANGLES triangles to $DIR" >&2
  "$PYTHON" - "$DIR" "$STEPS" "$TRIANGLES" <<'PY'
import math, sys
import vtk
from vtk.util import numpy_support as ns
import numpy as np
out, steps, tris = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
n = max(2, int(math.sqrt(tris / 2)))
plane = vtk.vtkPlaneSource()
plane.SetResolution(n, n)
tri = vtk.vtkTriangleFilter()
tri.SetInputConnection(plane.GetOutputPort())
tri.Update()
base = tri.GetOutput()
xyz = ns.vtk_to_numpy(base.GetPoints().GetData()).astype(np.float32)
lines = []
for k in range(steps):
    t = k / max(1, steps - 1)
    pd = vtk.vtkPolyData()
    pd.ShallowCopy(base)
    p = xyz.copy()
    p[:, 2] = 0.05 * np.sin(12 * p[:, 0] + 6.28 * t) * np.cos(9 * p[:, 1])
    pts = vtk.vtkPoints()
    pts.SetData(ns.numpy_to_vtk(p, deep=1))
    pd.SetPoints(pts)
    pd.GetPointData().Initialize()
    temp = ns.numpy_to_vtk((p[:, 2] * 10 + t).astype(np.float64), deep=1)
    temp.SetName("temp")
    pd.GetPointData().AddArray(temp)
    w = vtk.vtkXMLPolyDataWriter()
    w.SetInputData(pd)
    name = "step_%04d.vtp" % k
    w.SetFileName(out + "/" + name)
    w.Write()
    lines.append('<DataSet timestep="%g" part="0" file="%s"/>' % (t, name))
open(out + "/run.pvd", "w").write(
    '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1"><Collection>\n'
    + "\n".join(lines) + "\n</Collection></VTKFile>\n")
PY
fi

PVBATCH_SCRIPT=$(mktemp --suffix=.py)
trap 'rm -f "$PVBATCH_SCRIPT"' EXIT
cat >"$PVBATCH_SCRIPT" <<'PY'
import json, resource, sys, time
from paraview.simple import PVDReader, GetAnimationScene
t0 = time.time()  # after the import: ParaView's start-up is not the series'
reader = PVDReader(FileName=sys.argv[1])
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
times = list(reader.TimestepValues)
for t in times:
    scene.AnimationTime = t
    reader.UpdatePipeline(t)  # the step is read at this time
seconds = time.time() - t0
print(json.dumps({"steps": len(times), "seconds": round(seconds, 3),
                  "steps_per_second": round(len(times) / seconds, 2),
                  "peak_rss_mib": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)}))
PY

median() { sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
field() { "$PYTHON" -c "import json,sys; print(json.loads(sys.stdin.read())['$1'])"; }
declare -a QS QC QR SS SC SR PS PR
for ((r = 1; r <= ROUNDS; r++)); do
  echo "bench_series: round $r of $ROUNDS" >&2
  q=$("$BUILD_DIR/bench/bench_series_play" "$DIR/run.pvd")
  small=$("$BUILD_DIR/bench/bench_series_play" "$DIR/run.pvd" 512)
  p=$(PYTHONPATH=$PV_PATH pvbatch "$PVBATCH_SCRIPT" "$DIR/run.pvd" 2>/dev/null | tail -n1)
  SS+=("$(field steps_per_second <<<"$small")")
  SC+=("$(field cache_peak_mib <<<"$small")")
  SR+=("$(field peak_rss_mib <<<"$small")")
  QS+=("$(field steps_per_second <<<"$q")")
  QC+=("$(field cache_peak_mib <<<"$q")")
  QR+=("$(field peak_rss_mib <<<"$q")")
  PS+=("$(field steps_per_second <<<"$p")")
  PR+=("$(field peak_rss_mib <<<"$p")")
done
qs=$(printf '%s\n' "${QS[@]}" | median)
ps=$(printf '%s\n' "${PS[@]}" | median)
echo "| $STEPS steps of $TRIANGLES triangles | steps/s | cache peak (MiB) | process peak RSS (MiB) |"
echo "|---|---:|---:|---:|"
echo "| quatview, default cache (a quarter of RAM) | $qs | $(printf '%s\n' "${QC[@]}" | median) | $(printf '%s\n' "${QR[@]}" | median) |"
echo "| quatview, --series-cache 512 | $(printf '%s\n' "${SS[@]}" | median) | $(printf '%s\n' "${SC[@]}" | median) | $(printf '%s\n' "${SR[@]}" | median) |"
echo "| ParaView pvbatch (PVD reader at each time) | $ps | n/a | $(printf '%s\n' "${PR[@]}" | median) |"
echo "| ratio quatview / ParaView | $("$PYTHON" -c "print(round($qs / $ps, 2))") | | |"
