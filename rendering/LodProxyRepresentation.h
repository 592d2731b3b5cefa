// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A big surface's level-of-detail proxy (LevelOfDetail.h), drawn by the
// surface's actor while a drag moves it. It is made from the view's copy of
// the surface, again whenever that changed (its MTime: a bake, a new
// colouring), on the drag that needs it or, in the window, on a worker
// thread after a frame that drew the surface.
#include "StandInRepresentation.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <future>
#include <memory>

namespace qv {

class SurfaceColoring;

class LodProxyRepresentation : public StandInRepresentation {
public:
  LodProxyRepresentation();
  ~LodProxyRepresentation() override;

  // A proxy of `full` as it is now.
  bool freshFor(vtkPolyData* full) const;
  // A worker is making one of `full` as it is now.
  bool buildingFor(vtkPolyData* full) const;
  bool pending() const { return build_ != nullptr; }
  // Starts a worker for `full` unless the proxy is fresh or one is on its
  // way; a stale worker still running is left to finish first.
  void prepare(vtkPolyData* full, const SurfaceColoring& coloring, vtkIdType budget);
  // Takes the worker's proxy when it is done; false while it is not.
  bool takeIfReady();
  // Makes the proxy here and now.
  void make(vtkPolyData* full, const SurfaceColoring& coloring, vtkIdType budget);
  // The proxy's mapper, coloured as the surface is; null before a proxy.
  vtkPolyDataMapper* mapper(const SurfaceColoring& coloring) const;

private:
  void setProxy(vtkSmartPointer<vtkPolyData> proxy, vtkMTimeType of);
  void start(vtkPolyData* full, const SurfaceColoring& coloring, vtkIdType budget);

  vtkSmartPointer<vtkPolyData> proxy_;
  vtkMTimeType proxyOf_ = 0; // the surface's MTime the proxy was made from
  std::shared_ptr<std::future<vtkSmartPointer<vtkPolyData>>> build_;
  vtkMTimeType buildOf_ = 0;
};

} // namespace qv
