#pragma once
// quatview's look and naming, in one place: the views (SceneRenderer), the
// scene's objects, the frame exports and the ParaView script all take them
// from here.
#include "math/MathTypes.h"

#include <functional>
#include <string>

namespace qv {

// The surface colour of a new object.
inline const Vec3 kDefaultSurfaceColor{0.78, 0.80, 0.86};
// The inside of a cut surface (the back faces a section plane exposes).
inline const Vec3 kSectionInsideColor{0.86, 0.42, 0.30};
// The background gradient, bottom and top.
inline const Vec3 kDefaultBackgroundBottom{0.16, 0.17, 0.20};
inline const Vec3 kDefaultBackgroundTop{0.38, 0.40, 0.46};

// A name not yet `taken`: `base` itself ("mesh" when empty), else
// "base (2)", "base (3)", ... (as a file manager names copies).
std::string uniqueSceneName(const std::string& base,
                            const std::function<bool(const std::string&)>& taken);

} // namespace qv
