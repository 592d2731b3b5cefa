// SPDX-License-Identifier: BSD-3-Clause
#include "LodProxyRepresentation.h"

#include "LevelOfDetail.h"
#include "SurfaceColoring.h"
#include "vtkQuatviewSurfaceMapper.h"

#include <vtkPolyData.h>

#include <chrono>

namespace qv {

LodProxyRepresentation::LodProxyRepresentation() = default;
LodProxyRepresentation::~LodProxyRepresentation() = default; // a worker is waited for

bool LodProxyRepresentation::freshFor(vtkPolyData* full) const {
  return proxy_ && proxyOf_ == full->GetMTime();
}

bool LodProxyRepresentation::buildingFor(vtkPolyData* full) const {
  return build_ && buildOf_ == full->GetMTime();
}

void LodProxyRepresentation::start(vtkPolyData* full, const SurfaceColoring& coloring,
                                   vtkIdType budget) {
  const bool colored = coloring.active();
  // The worker gets a copy: VTK's lazily built caches (bounds, cell links,
  // traversal state) would otherwise be written by two threads. A plain
  // mesh's points and polygons as flat arrays (LodSource); a coloured one,
  // or one with double points, as a deep copy of what its proxy is made of.
  auto flat = std::make_shared<const LodSource>(colored ? LodSource{} : lodSourceOf(full));
  vtkSmartPointer<vtkPolyData> source;
  if (flat->empty()) {
    vtkSmartPointer<vtkPolyData> from =
        colored ? coloring.proxySource(full) : vtkSmartPointer<vtkPolyData>(full);
    source = vtkSmartPointer<vtkPolyData>::New();
    source->DeepCopy(from);
  }
  buildOf_ = full->GetMTime();
  build_ = std::make_shared<std::future<vtkSmartPointer<vtkPolyData>>>(
      std::async(std::launch::async, [flat, source, budget, colored] {
        return source ? makeLodProxy(source, budget, colored) : makeLodProxy(*flat, budget);
      }));
}

void LodProxyRepresentation::prepare(vtkPolyData* full, const SurfaceColoring& coloring,
                                     vtkIdType budget) {
  if (freshFor(full)) {
    return;
  }
  if (build_) {
    if (buildOf_ == full->GetMTime()) {
      return; // on its way
    }
    if (build_->wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      return; // a stale one still running: dropping it now would wait for it
    }
    build_.reset();
  }
  start(full, coloring, budget);
}

bool LodProxyRepresentation::takeIfReady() {
  if (!build_ || build_->wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    return false;
  }
  setProxy(build_->get(), buildOf_);
  build_.reset();
  return true;
}

void LodProxyRepresentation::make(vtkPolyData* full, const SurfaceColoring& coloring,
                                  vtkIdType budget) {
  // After a bake, or a new colouring (its values are on `full`), the old
  // proxy is stale; a coloured one carries the values as cell data.
  const bool colored = coloring.active();
  setProxy(makeLodProxy(colored ? coloring.proxySource(full).Get() : full, budget, colored),
           full->GetMTime());
}

void LodProxyRepresentation::setProxy(vtkSmartPointer<vtkPolyData> proxy, vtkMTimeType of) {
  proxy_ = std::move(proxy);
  proxyOf_ = of;
  mapperMade([] { return vtkSmartPointer<vtkQuatviewSurfaceMapper>::New(); })->SetInputData(proxy_);
}

vtkPolyDataMapper* LodProxyRepresentation::mapper(const SurfaceColoring& coloring) const {
  if (mapper_) {
    coloring.applyToProxy(mapper_);
  }
  return mapper_;
}

} // namespace qv
