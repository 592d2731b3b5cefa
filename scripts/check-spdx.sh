#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Fails when a source file of ours lacks its SPDX licence line (LICENSE):
# C++, CMake, shell, Python, and the desktop, MIME and icon templates. The
# line sits in the first three lines (after a #! or an <?xml ...?> line).
# Code is BSD-3-Clause; the AppStream metadata is CC0-1.0, as AppStream asks
# of metadata (its <metadata_license>).
set -euo pipefail
cd "$(dirname "$0")/.."
missing=0
checked=0
while IFS= read -r f; do
  [ -f "$f" ] || continue
  checked=$((checked + 1))
  want=BSD-3-Clause
  [[ $f == *.metainfo.xml.in ]] && want=CC0-1.0
  if ! head -n 3 "$f" | grep -q "SPDX-License-Identifier: $want\b"; then
    echo "no 'SPDX-License-Identifier: $want' line: $f" >&2
    missing=$((missing + 1))
  fi
done < <(git ls-files --cached --others --exclude-standard \
  '*.cpp' '*.h' '*.cmake' '*CMakeLists.txt' '*.sh' '*.py' '*.in' '*.svg' '.ci/run')
if [ "$missing" -gt 0 ]; then
  echo "spdx: $missing of $checked files lack their 'SPDX-License-Identifier:' line" >&2
  exit 1
fi
echo "spdx: $checked files ok"
