#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Sets up what the ParaView export (docs/scaling.md) needs on Debian 12:
#   - pvbatch (package paraview), mpiexec (openmpi-bin), xvfb-run (xvfb, xauth),
#     installed with apt-get when missing;
#   - ParaView's Python modules. Debian's python3-paraview conflicts with
#     python3-vtk9, which quatview's VTK development packages pull in, so it is
#     not installed: its .deb is unpacked into a private folder instead,
#     ${QUATVIEW_PARAVIEW_DIR:-/opt/quatview-paraview}, once per ParaView version.
# Prints the PYTHONPATH to run pvbatch with on its last line, e.g.
#   PYTHONPATH=$(scripts/setup-paraview.sh | tail -n1 | cut -d= -f2-) \
#     xvfb-run -a pvbatch render_session.py
set -euo pipefail

PV_DIR=${QUATVIEW_PARAVIEW_DIR:-/opt/quatview-paraview}
PY_DIR="$PV_DIR/usr/lib/python3/dist-packages"

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
# Other apt runs on a shared machine hold the lock for a while: wait for it.
apt_get() { as_root env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=900 "$@"; }
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

missing=()
for p in paraview openmpi-bin xvfb xauth; do
  installed "$p" || missing+=("$p")
done
updated=0
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-paraview: installing ${missing[*]}" >&2
  apt_get update -q >&2
  updated=1
  apt_get install -y -q --no-install-recommends "${missing[@]}" >&2
fi

version=$(dpkg-query -W -f='${Version}' paraview)
stamp="$PV_DIR/.python3-paraview-version"
if [ -f "$PY_DIR/paraview/simple.py" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$version" ]; then
  echo "setup-paraview: python3-paraview $version already unpacked in $PV_DIR" >&2
else
  echo "setup-paraview: unpacking python3-paraview $version into $PV_DIR" >&2
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  chmod 777 "$work" # apt's sandbox user (_apt) writes the download here
  if ! (cd "$work" && apt-get download "python3-paraview=$version" >&2); then
    [ "$updated" = 1 ] || apt_get update -q >&2
    (cd "$work" && apt-get download "python3-paraview=$version" >&2)
  fi
  dpkg -x "$work"/python3-paraview_*.deb "$work/root"
  echo "$version" >"$work/root/.python3-paraview-version"
  as_root mkdir -p "$(dirname "$PV_DIR")"
  as_root rm -rf "$PV_DIR.new"
  as_root cp -a "$work/root" "$PV_DIR.new"
  as_root rm -rf "$PV_DIR"
  as_root mv "$PV_DIR.new" "$PV_DIR"
fi

if [ ! -f "$PY_DIR/paraview/simple.py" ]; then
  echo "setup-paraview: $PY_DIR/paraview/simple.py missing after unpacking" >&2
  exit 1
fi
echo "setup-paraview: pvbatch $(pvbatch --version 2>/dev/null | head -n1 || true)" >&2
echo "PYTHONPATH=$PY_DIR"
