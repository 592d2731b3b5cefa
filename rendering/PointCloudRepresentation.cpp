// SPDX-License-Identifier: BSD-3-Clause
#include "PointCloudRepresentation.h"

#include "FlatSurface.h"
#include "SurfaceColoring.h"
#include "fields/FieldStats.h"
#include "points/FreePoints.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt32Array.h>

#include <numeric>

namespace qv {
namespace {

// One vertex cell per id, over `points`.
vtkSmartPointer<vtkPolyData> cloudOf(vtkPoints* points, const std::vector<std::uint32_t>& ids) {
  auto conn = vtkSmartPointer<vtkTypeInt32Array>::New();
  conn->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    conn->SetValue(static_cast<vtkIdType>(i), static_cast<std::int32_t>(ids[i]));
  }
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(1, conn);
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->SetVerts(verts);
  return cloud;
}

// The ids of the vertices drawn as points: all of a surface with no faces,
// the unused ones of a file with vertex cells, none otherwise.
std::vector<std::uint32_t> drawnPoints(vtkPolyData* surface, vtkIdType nv, bool vertexCells,
                                       bool cloud) {
  std::vector<std::uint32_t> ids;
  if (cloud) {
    ids.resize(static_cast<std::size_t>(nv));
    std::iota(ids.begin(), ids.end(), 0u);
  } else if (vertexCells && surface->GetNumberOfPolys() > 0) {
    const FlatSurface faces = flatten(surface, false);
    ids = freeVertices(static_cast<std::size_t>(nv), faces.view());
  }
  return ids;
}

// The sample's mapper coloured as the full cloud's (its lookup table, array
// and modes; not vtkMapper::ShallowCopy, which copies shader code too).
void colourLike(vtkPolyDataMapper& from, vtkPolyDataMapper& to) {
  to.SetLookupTable(from.GetLookupTable());
  to.SetUseLookupTableScalarRange(from.GetUseLookupTableScalarRange());
  to.SetColorMode(from.GetColorMode());
  to.SetScalarMode(from.GetScalarMode());
  to.SelectColorArray(from.GetArrayName());
  to.SetScalarVisibility(from.GetScalarVisibility());
}

// Under a threshold by a point array, the points in its range (a face
// array has nothing to say about free points: they stay).
void keepThresholded(const SceneObject& o, std::vector<std::uint32_t>& points) {
  const FieldArray* f = o.thresholdField.get();
  if (!o.threshold.active() || f == nullptr || f->association != FieldAssociation::Point) {
    return;
  }
  std::vector<std::uint32_t> kept;
  for (const std::uint32_t v : points) {
    if (v < f->tuples()) {
      const double x = fieldValue(*f, v, kMagnitude);
      if (x >= o.threshold.min && x <= o.threshold.max) {
        kept.push_back(v);
      }
    }
  }
  points.swap(kept);
}

} // namespace

PointCloudRepresentation::PointCloudRepresentation(vtkRenderer* renderer,
                                                   const SurfaceColoring& coloring)
    : renderer_(renderer), coloring_(coloring) {}

PointCloudRepresentation::~PointCloudRepresentation() {
  if (actor_) {
    renderer_->RemoveActor(actor_);
  }
}

vtkPolyData* PointCloudRepresentation::drawn() const {
  return actor_ ? vtkPolyData::SafeDownCast(actor_->GetMapper()->GetInput()) : nullptr;
}

void PointCloudRepresentation::update(const DrawState& s) {
  vtkPolyData* surface = s.surface;
  const vtkMTimeType at = std::max(surface->GetPoints() ? surface->GetPoints()->GetMTime() : 0,
                                   surface->GetPolys() ? surface->GetPolys()->GetMTime() : 0);
  if (surface != surfaceOf_ || at != surfaceAt_ || s.object.threshold != threshold_ ||
      s.object.thresholdField != thresholdField_) {
    threshold_ = s.object.threshold;
    thresholdField_ = s.object.thresholdField;
    surfaceOf_ = surface;
    surfaceAt_ = at;
    pointDataAt_ = 0;
    // Crease copies (FeatureSurface.h) have faces: never free points.
    const vtkIdType nv = surface->GetNumberOfPoints() - static_cast<vtkIdType>(s.ids.copies.size());
    // A cloud is the object's own surface with no faces (a threshold that
    // keeps no face of a surface leaves no free points).
    const bool cloud = s.object.polyData && s.object.polyData->GetNumberOfPolys() == 0 &&
                       surface->GetNumberOfPolys() == 0;
    points_ = surface->GetPoints() && s.ids.meshIds
                  ? drawnPoints(surface, nv, s.object.vertexCells, cloud)
                  : std::vector<std::uint32_t>{};
    keepThresholded(s.object, points_);
    cloud_ = points_.empty() ? nullptr : cloudOf(surface->GetPoints(), points_);
    sample_ = nullptr;
    if (full_) {
      full_->SetInputData(cloud_);
    }
  }
  if (!cloud_) {
    if (actor_) {
      actor_->SetVisibility(false);
    }
    return;
  }
  if (!actor_) {
    full_ = vtkSmartPointer<vtkPolyDataMapper>::New();
    full_->SetInputData(cloud_);
    full_->SetClippingPlanes(planes_);
    actor_ = vtkSmartPointer<vtkActor>::New();
    actor_->SetMapper(full_);
    vtkProperty* p = actor_->GetProperty();
    p->SetRepresentationToPoints();
    p->RenderPointsAsSpheresOn(); // round, shaded sprites, as f3d and ParaView draw them
    p->SetAmbient(0.15);
    p->SetDiffuse(0.85);
    p->SetSpecular(0.0);
    renderer_->AddActor(actor_);
  }
  // The colouring's values (and a file's colours) are the surface's point
  // arrays on the same vertices: shared, taken again when they change.
  if (surface->GetPointData()->GetMTime() != pointDataAt_) {
    pointDataAt_ = surface->GetPointData()->GetMTime();
    cloud_->GetPointData()->ShallowCopy(surface->GetPointData());
    if (sample_) {
      sample_->GetPointData()->ShallowCopy(surface->GetPointData());
    }
  }
  colour(s, full_);
  if (sampled_) {
    colour(s, sampled_);
  }
  const SceneObject& o = s.object;
  vtkProperty* p = actor_->GetProperty();
  p->SetColor(o.color.x, o.color.y, o.color.z);
  p->SetPointSize(s.pointSize);
  actor_->SetUserMatrix(s.placement);
  actor_->SetVisibility(o.visible);
}

void PointCloudRepresentation::colour(const DrawState& s, vtkPolyDataMapper* mapper) {
  const SceneObject& o = s.object;
  const bool field =
      coloring_.active() && o.colorField && o.colorField->association == FieldAssociation::Point;
  if (!field) {
    mapper->SetScalarModeToDefault();
    mapper->SetColorModeToDefault(); // a file's RGB colours as they are
    mapper->SetScalarVisibility(o.colorsFromFile);
    return;
  }
  mapper->SetLookupTable(coloring_.transferFunction());
  mapper->UseLookupTableScalarRangeOn();
  mapper->SetColorModeToMapScalars();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(SurfaceColoring::kArrayName);
  mapper->ScalarVisibilityOn();
}

void PointCloudRepresentation::setClipping(vtkPlaneCollection* planes) {
  planes_ = planes;
  for (vtkPolyDataMapper* m : {full_.Get(), sampled_.Get()}) {
    if (m) {
      m->SetClippingPlanes(planes);
    }
  }
}

void PointCloudRepresentation::setDragging(bool dragging, vtkIdType budget) {
  if (!actor_) {
    return;
  }
  const bool sample = dragging && budget > 0 && points_.size() > static_cast<std::size_t>(budget);
  if (sample && !sample_) {
    sample_ = cloudOf(cloud_->GetPoints(), dragSample(points_, static_cast<std::size_t>(budget)));
    sample_->GetPointData()->ShallowCopy(cloud_->GetPointData());
    if (!sampled_) {
      sampled_ = vtkSmartPointer<vtkPolyDataMapper>::New();
    }
    sampled_->SetInputData(sample_);
    colourLike(*full_, *sampled_);
  }
  if (sampled_) {
    sampled_->SetClippingPlanes(planes_);
  }
  actor_->SetMapper(sample ? sampled_.Get() : full_.Get());
}

} // namespace qv
