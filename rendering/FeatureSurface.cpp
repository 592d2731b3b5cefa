// SPDX-License-Identifier: BSD-3-Clause
#include "FeatureSurface.h"

#include "FlatSurface.h"
#include "ThresholdSurface.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>

#include <algorithm>
#include <chrono>
#include <limits>

namespace qv {
namespace {

template <class Array> vtkSmartPointer<vtkDataArray> connectivity(const FeatureSplit& split) {
  auto a = vtkSmartPointer<Array>::New();
  a->SetNumberOfTuples(static_cast<vtkIdType>(split.corners.size()));
  std::copy(split.corners.begin(), split.corners.end(), a->GetPointer(0));
  return a;
}

// Copy k is point nv + k and repeats vertex split.copies[k]: VTK's id lists
// of the copies' sources and places.
void copyIds(const FeatureSplit& split, vtkIdType nv, vtkIdList* src, vtkIdList* dst) {
  const auto copies = static_cast<vtkIdType>(split.copies.size());
  src->SetNumberOfIds(copies);
  dst->SetNumberOfIds(copies);
  for (vtkIdType k = 0; k < copies; ++k) {
    src->SetId(k, split.copies[static_cast<std::size_t>(k)]);
    dst->SetId(k, nv + k);
  }
}

// The source's points, then a copy of each split vertex's: plain copies
// when the points are floats (ours always are), VTK's tuple copy otherwise.
// (At 5M triangles of a creased surface VTK's id-list copy alone took
// about a quarter of a second.)
vtkSmartPointer<vtkPoints> pointsWithCopies(vtkPoints* from, const FeatureSplit& split) {
  const vtkIdType nv = from->GetNumberOfPoints();
  const auto copies = static_cast<vtkIdType>(split.copies.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(nv + copies);
  auto* src = vtkFloatArray::FastDownCast(from->GetData());
  auto* dst = vtkFloatArray::FastDownCast(points->GetData());
  if (src && dst && src->GetNumberOfComponents() == 3) {
    const float* s = src->GetPointer(0);
    float* d = dst->GetPointer(0);
    std::copy(s, s + 3 * nv, d);
    for (vtkIdType k = 0; k < copies; ++k) {
      std::copy_n(s + 3 * std::size_t{split.copies[static_cast<std::size_t>(k)]}, 3,
                  d + 3 * (nv + k));
    }
    return points;
  }
  vtkDataArray* to = points->GetData();
  to->InsertTuples(0, nv, 0, from->GetData());
  vtkNew<vtkIdList> srcIds, dstIds;
  copyIds(split, nv, srcIds, dstIds);
  to->InsertTuples(dstIds, srcIds, from->GetData());
  return points;
}

} // namespace

struct FeatureSurface::Job {
  std::future<FeatureSplit> result;
  vtkMTimeType of = 0;
};

FeatureSurface::FeatureSurface() : surface_(vtkSmartPointer<vtkPolyData>::New()) {}

FeatureSurface::~FeatureSurface() {
  if (job_) {
    job_->result.wait(); // the worker reads only its own copies, but finishes first
  }
}

bool FeatureSurface::update(const SceneObject& o, double angle, bool background) {
  vtkPolyData* scene = o.polyData;
  const bool sameThreshold = o.threshold == threshold_ && o.thresholdField == thresholdField_;
  if (scene == scene_.Get() && scene->GetMTime() == sceneAt_ && angle == angle_ &&
      o.normalsFromFile == keepNormals_ && sameThreshold) {
    return false;
  }
  scene_ = scene;
  sceneAt_ = scene->GetMTime();
  threshold_ = o.threshold;
  thresholdField_ = o.thresholdField;
  // Under a threshold, what is split and drawn is the kept part.
  ThresholdedSurface kept = thresholdSurface(o);
  faces_ = std::move(kept.faces);
  meshIds_ = kept.meshIds;
  vtkPolyData* source = kept.surface ? kept.surface.Get() : scene;
  // A volume's thresholded surface has no normals of the file's.
  const bool keepNormals = o.normalsFromFile && meshIds_;
  source_ = source;
  angle_ = angle;
  keepNormals_ = o.normalsFromFile;
  edges_ = nullptr;
  copies_.clear();
  // Drawn as the scene has it until (or unless) the split is there.
  surface_->ShallowCopy(source);
  if (job_) {
    job_->result.wait(); // a stale split: dropped
    job_.reset();
  }
  if (keepNormals || !(angle < kSmoothFeatureAngle) || !splittable(source)) {
    return true;
  }
  if (background && source->GetNumberOfPolys() >= kBackgroundFrom) {
    job_ = std::make_unique<Job>();
    job_->of = sceneAt_;
    job_->result = std::async(std::launch::async, [flat = flatten(source), angle]() {
      return splitAtFeatures(flat.points.data(), flat.points.size() / 3, flat.view(), angle, false);
    });
    return true;
  }
  const FlatSurface flat = flatten(source);
  apply(splitAtFeatures(flat.points.data(), flat.points.size() / 3, flat.view(), angle, false));
  return true;
}

bool FeatureSurface::takeIfReady() {
  if (!job_ || job_->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    return false;
  }
  const FeatureSplit split = job_->result.get();
  job_.reset();
  apply(split);
  return true;
}

void FeatureSurface::apply(const FeatureSplit& split) {
  const auto copies = static_cast<vtkIdType>(split.copies.size());
  if (copies == 0) {
    copies_.clear();
    return; // no crease: the scene's surface as it is, its own normals
  }
  vtkPolyData* source = source_;
  const vtkIdType nv = source->GetNumberOfPoints();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(source);
  out->SetPoints(pointsWithCopies(source->GetPoints(), split));
  // Every point array travels to the copies (a file's colours, fields).
  vtkPointData* pd = out->GetPointData();
  pd->Initialize();
  vtkPointData* sourcePd = source->GetPointData();
  const bool others = sourcePd->GetNumberOfArrays() > (sourcePd->GetNormals() ? 1 : 0);
  if (others) {
    vtkNew<vtkIdList> src, dst;
    copyIds(split, nv, src, dst);
    pd->CopyNormalsOff();
    pd->CopyAllocate(sourcePd, nv + copies);
    pd->CopyData(sourcePd, 0, nv, 0);
    pd->CopyData(sourcePd, src, dst);
  }
  // The scene's normals off the creases (OpenMesh's, as drawn before), the
  // fans' on them and on the copies.
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(nv + copies);
  float* n = normals->GetPointer(0);
  std::copy(split.normals.begin(), split.normals.end(), n);
  vtkDataArray* scene = sourcePd->GetNormals();
  if (scene != nullptr && scene->GetNumberOfTuples() == nv && scene->GetNumberOfComponents() == 3) {
    auto* floats = vtkFloatArray::FastDownCast(scene);
    std::size_t next = 0; // split.creased is in vertex order
    for (vtkIdType v = 0; v < nv; ++v) {
      if (next < split.creased.size() && split.creased[next] == static_cast<std::uint32_t>(v)) {
        ++next;
        continue;
      }
      if (floats) {
        std::copy_n(floats->GetPointer(3 * v), 3, n + 3 * v);
        continue;
      }
      double t[3];
      scene->GetTuple(v, t);
      for (int c = 0; c < 3; ++c) {
        n[3 * v + c] = static_cast<float>(t[c]);
      }
    }
  }
  pd->SetNormals(normals);
  vtkCellArray* polys = source->GetPolys();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const bool wide = polys->IsStorage64Bit();
  vtkSmartPointer<vtkDataArray> conn =
      wide ? connectivity<vtkTypeInt64Array>(split) : connectivity<vtkTypeInt32Array>(split);
  // The offsets are the scene's (the faces are); copied only if their type
  // is not the storage's.
  if (!cells->SetData(polys->GetOffsetsArray(), conn)) {
    vtkSmartPointer<vtkDataArray> offsets;
    offsets.TakeReference(conn->NewInstance());
    offsets->DeepCopy(polys->GetOffsetsArray());
    cells->SetData(offsets, conn);
  }
  out->SetPolys(cells);
  surface_->ShallowCopy(out);
  copies_ = split.copies;
}

vtkIdType FeatureSurface::sourceFace(vtkIdType cell) const {
  if (!meshIds_) {
    return -1;
  }
  if (faces_.empty()) {
    return cell;
  }
  return cell >= 0 && cell < static_cast<vtkIdType>(faces_.size())
             ? faces_[static_cast<std::size_t>(cell)]
             : -1;
}

vtkIdType FeatureSurface::sourcePoint(vtkIdType id) const {
  if (!meshIds_) {
    return -1;
  }
  const vtkIdType nv = surface_->GetNumberOfPoints() - static_cast<vtkIdType>(copies_.size());
  if (id < nv || id - nv >= static_cast<vtkIdType>(copies_.size())) {
    return id;
  }
  return copies_[static_cast<std::size_t>(id - nv)];
}

vtkPolyData* FeatureSurface::featureEdges() {
  if (edges_ || !source_) {
    return edges_;
  }
  edges_ = vtkSmartPointer<vtkPolyData>::New();
  edges_->SetPoints(source_->GetPoints());
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  if (splittable(source_)) {
    const FlatSurface flat = flatten(source_);
    const FeatureSplit s =
        splitAtFeatures(flat.points.data(), flat.points.size() / 3, flat.view(), angle_, true);
    for (std::size_t i = 0; i + 1 < s.edges.size(); i += 2) {
      const vtkIdType line[2] = {s.edges[i], s.edges[i + 1]};
      lines->InsertNextCell(2, line);
    }
  }
  edges_->SetLines(lines);
  return edges_;
}

} // namespace qv
