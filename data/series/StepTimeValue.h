// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The TimeValue a step file carries in its field data, which ParaView takes
// as the step's time when it groups numbered files. Only the start of the
// file is read (a series of a hundred files is listed without reading them):
//  - VTK XML: the FieldData's one-tuple TimeValue array, from its text
//    (format="ascii"), its RangeMin (VTK's writers put the value there
//    whatever the format), or its inline uncompressed base64 bytes;
//  - legacy .vtk: "FIELD FieldData N" then "TimeValue 1 1 double", ASCII or
//    binary (big-endian).
// Anything else (a compressed array without a range, another format) has no
// time here, and the series counts its steps instead.
#include <optional>
#include <string>
#include <string_view>

namespace qv {

// How much of a file's start is looked at.
inline constexpr std::size_t kTimeValueHeadBytes = 256u << 10;

std::optional<double> stepTimeValue(const std::string& path);
// The same for a file's first bytes (`head`) of format `extension`.
std::optional<double> timeValueInHead(std::string_view head, const std::string& extension);

} // namespace qv
