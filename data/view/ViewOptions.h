// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How a view shows the scene, as one plain value: the grid, the background,
// the projection views start in, the trackball's rotation mode and step,
// spin, level of detail and the orientation axes. The window's View menu
// edits one (widgets/ViewActions) and applies it to every view; batch mode
// makes one from the command line (--grid, --background, --rotation, ...);
// an export takes the value of the view it exports. Applied by
// ViewController::applyViewOptions.
#include "math/MathTypes.h"
#include "math/NavigationMath.h"
#include "mesh/FeatureNormals.h"
#include "scene/SceneLook.h"

#include <optional>
#include <string>
#include <string_view>

namespace qv {

// A vertical gradient from bottom to top, or one colour when they are equal.
struct Background {
  Vec3 bottom = kDefaultBackgroundBottom;
  Vec3 top = kDefaultBackgroundTop;
  bool operator==(const Background& o) const { return bottom == o.bottom && top == o.top; }
  bool operator!=(const Background& o) const { return !(*this == o); }
};

// Which edges are drawn as lines over every surface (View > Show Edges):
// none, the feature edges (creases sharper than the feature angle, open
// boundaries, non-manifold edges) or all of them.
enum class EdgeDisplay { None, Feature, All };

// Pixels a point of a point cloud is drawn across (MeshLab's default 3).
inline constexpr double kDefaultPointSize = 3.0;

struct ViewOptions {
  bool grid = false;
  Background background;
  bool parallel = false; // the projection a view starts in (o toggles a view's own)
  RotationMode rotation = RotationMode::Incremental;
  double rotationStep = 15.0; // degrees an arrow key turns
  bool spin = true;           // a drag released while moving keeps turning
  bool levelOfDetail = true;  // big meshes are drawn with a proxy while dragging
  bool axes = true;           // the orientation axes in a corner (the window's views)
  // Normals are split where faces meet sharper than this (degrees; 180:
  // smooth everywhere), as vtkPolyDataNormals and MeshLab split them.
  double featureAngle = kDefaultFeatureAngle;
  EdgeDisplay edges = EdgeDisplay::None;
  double pointSize = kDefaultPointSize; // points of point clouds (View > Point Size)

  bool operator==(const ViewOptions& o) const {
    return grid == o.grid && background == o.background && parallel == o.parallel &&
           rotation == o.rotation && rotationStep == o.rotationStep && spin == o.spin &&
           levelOfDetail == o.levelOfDetail && axes == o.axes && featureAngle == o.featureAngle &&
           edges == o.edges && pointSize == o.pointSize;
  }
  bool operator!=(const ViewOptions& o) const { return !(*this == o); }
};

// A background by name: "gradient" (quatview's), "dark", "black", "white",
// "#rrggbb", or "r,g,b" with components in [0, 1]. Unset for anything else.
std::optional<Background> parseBackground(std::string_view text);
// "gradient" for quatview's, else "#rrggbb" of the bottom colour (as the
// settings and --background spell it).
std::string backgroundName(const Background& b);
// "none", "feature", "all" (as --edges and the settings spell them).
std::optional<EdgeDisplay> parseEdgeDisplay(std::string_view text);
const char* edgeDisplayName(EdgeDisplay e);

} // namespace qv
