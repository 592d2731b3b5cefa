// SPDX-License-Identifier: BSD-3-Clause
#include "ThresholdSurface.h"

#include "FlatSurface.h"
#include "VtkMatrix.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkIdList.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkThreshold.h>
#include <vtkTransform.h>
#include <vtkTransformFilter.h>

namespace qv {
namespace {

// The kept cells' outer surface, moved by what was baked into the mesh (the
// grid is in the file's coordinates).
vtkSmartPointer<vtkPolyData> volumeSurface(const SceneObject& o) {
  const FieldArray& f = *o.thresholdField;
  vtkNew<vtkThreshold> keep;
  keep->SetInputData(o.volume);
  keep->SetInputArrayToProcess(0, 0, 0,
                               f.association == FieldAssociation::Point
                                   ? vtkDataObject::FIELD_ASSOCIATION_POINTS
                                   : vtkDataObject::FIELD_ASSOCIATION_CELLS,
                               o.threshold.array.c_str());
  keep->SetLowerThreshold(o.threshold.min);
  keep->SetUpperThreshold(o.threshold.max);
  keep->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  keep->AllScalarsOn(); // a point array: every point of a kept cell in range
  // A vector's magnitude, as fieldValue() takes it.
  keep->SetComponentMode(VTK_COMPONENT_MODE_USE_SELECTED);
  keep->SetSelectedComponent(f.components > 1 ? f.components : 0);
  vtkNew<vtkDataSetSurfaceFilter> outside;
  outside->SetInputConnection(keep->GetOutputPort());
  outside->Update();
  vtkSmartPointer<vtkPolyData> surface = outside->GetOutput();
  if (o.baked != Mat4(1.0)) {
    double m[16];
    toVtkMatrix(o.baked, m);
    vtkNew<vtkTransform> t;
    t->SetMatrix(m);
    vtkNew<vtkTransformFilter> move;
    move->SetInputData(surface);
    move->SetTransform(t);
    move->Update();
    surface = vtkPolyData::SafeDownCast(move->GetOutput());
  }
  return surface;
}

// The surface's kept faces over its own points and point arrays.
ThresholdedSurface surfaceFaces(const SceneObject& o) {
  vtkPolyData* source = o.polyData;
  ThresholdedSurface out;
  const FlatSurface flat = flatten(source, false);
  out.faces = keptFaces(*o.thresholdField, o.threshold, flat.corners.data(),
                        flat.offsets.empty() ? nullptr : flat.offsets.data(), flat.faces);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateEstimate(static_cast<vtkIdType>(out.faces.size()), 3);
  vtkNew<vtkIdList> ids;
  vtkNew<vtkIdList> from, to;
  from->SetNumberOfIds(static_cast<vtkIdType>(out.faces.size()));
  to->SetNumberOfIds(static_cast<vtkIdType>(out.faces.size()));
  for (std::size_t k = 0; k < out.faces.size(); ++k) {
    source->GetCellPoints(out.faces[k], ids);
    polys->InsertNextCell(ids);
    from->SetId(static_cast<vtkIdType>(k), out.faces[k]);
    to->SetId(static_cast<vtkIdType>(k), static_cast<vtkIdType>(k));
  }
  out.surface = vtkSmartPointer<vtkPolyData>::New();
  out.surface->SetPoints(source->GetPoints());
  out.surface->GetPointData()->ShallowCopy(source->GetPointData());
  out.surface->SetPolys(polys);
  vtkCellData* cd = out.surface->GetCellData();
  cd->CopyAllocate(source->GetCellData(), static_cast<vtkIdType>(out.faces.size()));
  cd->CopyData(source->GetCellData(), from, to);
  return out;
}

} // namespace

ThresholdedSurface thresholdSurface(const SceneObject& o) {
  if (!o.threshold.active() || !o.thresholdField || !o.polyData) {
    return {};
  }
  if (o.volume != nullptr) {
    ThresholdedSurface out;
    out.surface = volumeSurface(o);
    out.meshIds = false;
    return out;
  }
  if (!splittable(o.polyData)) {
    return {}; // free points, lines: drawn as they are (a cloud's points are thresholded apart)
  }
  return surfaceFaces(o);
}

} // namespace qv
