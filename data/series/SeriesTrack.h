// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a scene object that is a time series holds beside the step it shows
// (scene/SceneObject.h): the listing, the cache its steps load through, and
// which step is shown and which is on its way.
#include "series/SeriesFiles.h"
#include "series/StepCache.h"

#include <cstddef>
#include <memory>
#include <optional>

namespace qv {

struct SeriesTrack {
  SeriesListing listing;
  std::shared_ptr<StepCache> cache;
  std::size_t shown = 0;              // the step drawn
  std::optional<std::size_t> pending; // asked for, not loaded yet
  // A step shown since the last bake is the cache's own mesh; a bake gives
  // the object a copy first (scene/GeometryEdit.cpp), so the cache's stays
  // as the file has it.
  bool sharesCachedMesh = true;

  double shownTime() const { return listing.steps.at(shown).time; }
};

} // namespace qv
