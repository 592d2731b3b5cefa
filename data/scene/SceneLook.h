// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// quatview's look, in one place: the views (SceneRenderer), the scene's
// objects, the frame exports and the ParaView script all take it from here.
// (Naming is core/ObjectNames.h.)
#include "math/MathTypes.h"

namespace qv {

// The surface colour of a new object.
inline const Vec3 kDefaultSurfaceColor{0.78, 0.80, 0.86};
// The inside of a cut surface (the back faces a section plane exposes).
inline const Vec3 kSectionInsideColor{0.86, 0.42, 0.30};
// The background gradient, bottom and top.
inline const Vec3 kDefaultBackgroundBottom{0.16, 0.17, 0.20};
inline const Vec3 kDefaultBackgroundTop{0.38, 0.40, 0.46};

} // namespace qv
