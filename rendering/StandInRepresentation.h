// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a drag draws instead of a big surface (LodProxyRepresentation,
// PointSampleRepresentation): a mapper of its own that the surface's actor
// shows for the drag, made on first use and clipped as the surface is. A
// stand-in follows the surface's MTime rather than its object.
#include "ObjectRepresentation.h"

#include <vtkPlaneCollection.h>
#include <vtkPolyDataMapper.h>
#include <vtkSmartPointer.h>

namespace qv {

class StandInRepresentation : public ObjectRepresentation {
public:
  void update(const DrawState&) override {}
  void setClipping(vtkPlaneCollection* planes) override {
    planes_ = planes;
    if (mapper_) {
      mapper_->SetClippingPlanes(planes);
    }
  }

protected:
  // The mapper, made by `make` the first time.
  template <class Make> vtkPolyDataMapper* mapperMade(Make make) {
    if (!mapper_) {
      mapper_ = make();
      mapper_->SetClippingPlanes(planes_);
    }
    return mapper_;
  }
  vtkSmartPointer<vtkPolyDataMapper> mapper_;

private:
  vtkPlaneCollection* planes_ = nullptr;
};

} // namespace qv
