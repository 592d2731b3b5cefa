// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// quatview --info: statistics of each file as JSON, and with --color-by the
// field a colouring names and the colour range it uses. A batch command: the
// meshes are put in a scene so computed fields (a distance to the others)
// see each other.
#include "fields/Coloring.h"

#include <ostream>
#include <string>
#include <vector>

namespace qv {

// Loads every file. When all load, writes a JSON array (one object per file,
// in order) to `out` and returns 0. When any cannot be loaded, writes one line
// "quatview: FILE: problem" to `err` for each such file, writes nothing to
// `out` (so it never holds a partial answer) and returns 1. No files: "[]", 0.
// With a colouring (--color-by) each file's arrays also list that field when
// it is a computed one ("distance": to the other files' meshes), and the
// field's entry says which colour range the colouring uses; a name that is
// neither an array nor a computed field fails like a file that cannot load.
// A .pvd or .series (or, with `series`, the files as one --series) also
// gets "series": its steps and every array's range over all of them
// (batch/SeriesInfo.h); its statistics are its first loadable step's.
int runInfoCommand(const std::vector<std::string>& files, std::ostream& out, std::ostream& err,
                   const Coloring& coloring = {}, bool series = false);

} // namespace qv
