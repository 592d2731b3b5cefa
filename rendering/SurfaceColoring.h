// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Draws one object coloured by its field in one view: the chosen number of
// each tuple as a float array on the view's own copy of the object's surface
// (ObjectView: the points and cells are shared, the arrays are the view's, so
// views and exports never write into the scene's data), mapped through a colour transfer
// function built from the colormap's control points over the colouring's
// scale (log or linear, NaN colour, ends clamped). Point fields are
// interpolated across faces before mapping (a texture, as ParaView does), so
// a face between two values shows the map between them; cell fields are flat.
#include "ObjectRepresentation.h"
#include "scene/SceneObject.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <memory>
#include <vector>

class vtkColorTransferFunction;
class vtkFloatArray;
class vtkMapper;
class vtkPolyData;

namespace qv {

// The transfer function of a colormap over a scale: its control points placed
// at the values they stand for (log-spaced on a log scale).
vtkSmartPointer<vtkColorTransferFunction> makeTransferFunction(const Coloring& coloring,
                                                               const ColorScale& scale);

class SurfaceColoring {
public:
  SurfaceColoring();
  ~SurfaceColoring();
  SurfaceColoring(const SurfaceColoring&) = delete;
  SurfaceColoring& operator=(const SurfaceColoring&) = delete;

  // Colours `mapper`, which draws `drawn` (the view's copy of o.polyData,
  // related to the mesh by `ids`), by o.coloring, or gives it back its
  // plain look when the colouring is off. A copy not of the mesh's ids (a
  // volume's thresholded surface) is coloured by its own array of the
  // field's name, when it has one.
  void apply(const SceneObject& o, vtkPolyData* drawn, const SurfaceIds& ids, vtkMapper* mapper);
  // `drawn` was copied afresh from the object (its arrays replaced): the
  // values are added again on the next apply().
  void forget();
  bool active() const { return active_; }
  vtkColorTransferFunction* transferFunction() const;
  // The scale the values are mapped over (colorScale() of the colouring).
  const ColorScale& scale() const { return scale_; }
  // Whether some value drawn is NaN or infinite (the bar then explains the NaN colour).
  bool hasNonFinite() const { return nonFinite_; }

  // What a level-of-detail proxy is made from while the colouring is on:
  // `full`'s points and faces with the values as cell data (a face's point
  // values averaged), since clustering can carry cell data only.
  vtkSmartPointer<vtkPolyData> proxySource(vtkPolyData* full) const;
  // The proxy's mapper coloured the same way (cell values), or plain.
  void applyToProxy(vtkMapper* proxyMapper) const;

  static constexpr const char* kArrayName = "quatview colouring";

private:
  void removeValues();
  vtkSmartPointer<vtkColorTransferFunction> lut_;
  vtkSmartPointer<vtkFloatArray> values_;
  vtkSmartPointer<vtkPolyData> on_; // the polydata the values were added to
  // What they were made from, held so its address cannot be reused by
  // another field while this one is compared against it.
  std::shared_ptr<const FieldArray> field_;
  int component_ = kMagnitude;
  Coloring applied_; // the settings the transfer function was made for
  ColorScale scale_;
  bool active_ = false;
  bool nonFinite_ = false;
};

} // namespace qv
