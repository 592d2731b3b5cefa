// SPDX-License-Identifier: BSD-3-Clause
#include "FeatureSurface.h"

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

#include <chrono>
#include <limits>

namespace qv {
namespace {

// A surface's points and faces as flat arrays, copied: a worker must not read
// the scene's polydata while a bake writes into it.
struct FlatSurface {
  std::vector<float> points;
  std::vector<std::uint32_t> corners;
  std::vector<std::size_t> offsets; // empty: all triangles
  std::size_t faces = 0;
  FaceCorners view() const {
    return {corners.data(), offsets.empty() ? nullptr : offsets.data(), faces};
  }
};

// Only polygons are split: a surface with free points, lines or strips is
// drawn as it is, as are ids past 32 bits.
bool splittable(vtkPolyData* s) {
  return s != nullptr && s->GetPolys() != nullptr && s->GetNumberOfPolys() > 0 &&
         s->GetNumberOfVerts() == 0 && s->GetNumberOfLines() == 0 && s->GetNumberOfStrips() == 0 &&
         s->GetPoints() != nullptr &&
         s->GetNumberOfPoints() < std::numeric_limits<std::uint32_t>::max();
}

FlatSurface flatten(vtkPolyData* s) {
  FlatSurface f;
  const vtkIdType nv = s->GetNumberOfPoints();
  f.points.resize(3 * static_cast<std::size_t>(nv));
  vtkDataArray* xyz = s->GetPoints()->GetData();
  if (auto* floats = vtkFloatArray::SafeDownCast(xyz)) {
    std::copy_n(floats->GetPointer(0), f.points.size(), f.points.begin());
  } else {
    for (vtkIdType i = 0; i < nv; ++i) {
      double p[3];
      xyz->GetTuple(i, p);
      for (int c = 0; c < 3; ++c) {
        f.points[3 * static_cast<std::size_t>(i) + c] = static_cast<float>(p[c]);
      }
    }
  }
  vtkCellArray* polys = s->GetPolys();
  vtkDataArray* conn = polys->GetConnectivityArray();
  const vtkIdType corners = conn->GetNumberOfTuples();
  f.corners.resize(static_cast<std::size_t>(corners));
  for (vtkIdType c = 0; c < corners; ++c) {
    f.corners[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(conn->GetComponent(c, 0));
  }
  f.faces = static_cast<std::size_t>(polys->GetNumberOfCells());
  if (polys->IsHomogeneous() != 3) {
    vtkDataArray* offsets = polys->GetOffsetsArray();
    f.offsets.resize(f.faces + 1);
    for (std::size_t i = 0; i <= f.faces; ++i) {
      f.offsets[i] = static_cast<std::size_t>(offsets->GetComponent(static_cast<vtkIdType>(i), 0));
    }
  }
  return f;
}

template <class Array> vtkSmartPointer<vtkDataArray> connectivity(const FeatureSplit& split) {
  auto a = vtkSmartPointer<Array>::New();
  a->SetNumberOfTuples(static_cast<vtkIdType>(split.corners.size()));
  for (std::size_t i = 0; i < split.corners.size(); ++i) {
    a->SetValue(static_cast<vtkIdType>(i), split.corners[i]);
  }
  return a;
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

bool FeatureSurface::update(vtkPolyData* source, double angle, bool keepNormals, bool background) {
  if (source == source_.Get() && source->GetMTime() == sourceAt_ && angle == angle_ &&
      keepNormals == keepNormals_) {
    return false;
  }
  source_ = source;
  sourceAt_ = source->GetMTime();
  angle_ = angle;
  keepNormals_ = keepNormals;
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
    job_->of = sourceAt_;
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
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(nv + copies);
  vtkDataArray* from = source->GetPoints()->GetData();
  vtkDataArray* to = points->GetData();
  to->InsertTuples(0, nv, 0, from);
  vtkNew<vtkIdList> src, dst;
  src->SetNumberOfIds(copies);
  dst->SetNumberOfIds(copies);
  for (vtkIdType k = 0; k < copies; ++k) {
    src->SetId(k, split.copies[static_cast<std::size_t>(k)]);
    dst->SetId(k, nv + k);
  }
  to->InsertTuples(dst, src, from);
  out->SetPoints(points);
  // Every point array travels to the copies (a file's colours, fields).
  vtkPointData* pd = out->GetPointData();
  pd->Initialize();
  pd->CopyNormalsOff();
  pd->CopyAllocate(source->GetPointData(), nv + copies);
  pd->CopyData(source->GetPointData(), 0, nv, 0);
  pd->CopyData(source->GetPointData(), src, dst);
  // The scene's normals off the creases (OpenMesh's, as drawn before), the
  // fans' on them and on the copies.
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(nv + copies);
  float* n = normals->GetPointer(0);
  std::copy(split.normals.begin(), split.normals.end(), n);
  vtkDataArray* scene = source->GetPointData()->GetNormals();
  if (scene != nullptr && scene->GetNumberOfTuples() == nv && scene->GetNumberOfComponents() == 3) {
    std::size_t next = 0; // split.creased is in vertex order
    for (vtkIdType v = 0; v < nv; ++v) {
      if (next < split.creased.size() && split.creased[next] == static_cast<std::uint32_t>(v)) {
        ++next;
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

vtkIdType FeatureSurface::sourcePoint(vtkIdType id) const {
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
