// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Which files make a time series and at which times (issue 31): a ParaView
// data collection (.pvd), ParaView's file-series JSON (NAME.EXT.series),
// numbered files (run_0000.vtu, run_0001.vtu, ... grouped as ParaView
// groups them), or files given one by one (--series). Only the listing is
// read here; the steps are loaded by StepCache.h.
#include <optional>
#include <string>
#include <vector>

namespace qv {

// A .series or .pvd this large lists far more steps than any run writes.
inline constexpr std::size_t kMaxSeriesListingBytes = 16u << 20;

struct SeriesStep {
  std::string file; // absolute; as written (for messages) when `problem` is set
  double time = 0.0;
  // Why this step cannot be loaded ("" it can): the file is missing, is
  // outside the listing's folder, or failed to load (StepCache sets that).
  std::string problem;
};

struct SeriesListing {
  enum class Kind { Collection, FileSeries, Numbered, Files };
  Kind kind = Kind::Files;
  std::string source;            // the .pvd or .series file; the first step's file otherwise
  std::string part;              // the .pvd part this listing is ("" the only one)
  std::vector<SeriesStep> steps; // increasing time, no time twice
  // What was set right and how ("steps out of time order were sorted"), one
  // line each, for the object's warnings.
  std::vector<std::string> warnings;

  // Steps whose `problem` is empty.
  std::size_t usableSteps() const;
};

// "pvd" and "series": files that list a series.
bool isSeriesListingExtension(const std::string& extension);

// The listings `path` (a .pvd or .series) names, one per part of a .pvd
// ("0", "1", ... in the file's order; a .series has one), each step's path
// resolved within the listing's folder. Steps out of time order are sorted
// (ParaView's reader sorts them too) and of steps with the same time the
// first is kept; each is a warning. A step whose file is missing or outside
// the folder stays in the listing with its problem. Throws MeshLoadError
// naming `path`: unreadable, malformed, or no step that can be loaded.
std::vector<SeriesListing> seriesInFile(const std::string& path);

// The numbered files `path` is one of: the other files in its folder whose
// names differ from it only in the last run of digits ("run_0007.vtu" ->
// "run_*.vtu"), by number. Times are the positions (0, 1, ...) unless every
// step carries a TimeValue (StepTimeValue.h). Unset when `path` has no
// number or is alone.
std::optional<SeriesListing> numberedSeries(const std::string& path);

// Files given one by one as a series: a single file is its numbered series
// (or a series of one step); several are sorted by their numbers when they
// all share one pattern, else kept in the order given. Times as above.
// Throws MeshLoadError naming the first file that is missing.
SeriesListing seriesOfFiles(const std::vector<std::string>& files);

// Where `path` stands among its numbered siblings, for a hint ("step 3 of
// 100"): unset as numberedSeries.
struct NumberedPlace {
  std::size_t index = 0;
  std::size_t count = 0;
};
std::optional<NumberedPlace> numberedPlace(const std::string& path);

// The step in effect at data time `t`: the last whose time is at most t
// (the first before it), as ParaView snaps to time steps. 0 for an empty
// listing.
std::size_t stepAtTime(const std::vector<SeriesStep>& steps, double t);
// The same over increasing times (the scene's: scene/SceneTime.h).
std::size_t stepAtTime(const std::vector<double>& times, double t);

} // namespace qv
