// SPDX-License-Identifier: BSD-3-Clause
#include "VtkReference.h"

#include "meshio/MeshInfo.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <glm/glm.hpp>

#include <stdexcept>

namespace qvtest {
namespace {

template <class Reader> vtkSmartPointer<vtkPolyData> run(const std::string& path) {
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

} // namespace

MeshSummary readWithVtk(const std::string& path) {
  const std::string ext = qv::meshExtension(path);
  vtkSmartPointer<vtkPolyData> pd;
  if (ext == "ply") {
    pd = run<vtkPLYReader>(path);
  } else if (ext == "stl") {
    pd = run<vtkSTLReader>(path);
  } else if (ext == "obj") {
    pd = run<vtkOBJReader>(path);
  } else {
    throw std::invalid_argument("no VTK reader for " + path);
  }
  return summaryOf(pd);
}

MeshSummary summaryOf(vtkPolyData* pd) {
  MeshSummary s;
  s.points = static_cast<std::size_t>(pd->GetNumberOfPoints());
  s.polygons = static_cast<std::size_t>(pd->GetNumberOfPolys());
  pd->GetBounds(s.bounds.data());
  vtkCellArray* polys = pd->GetPolys();
  vtkNew<vtkIdList> ids;
  polys->InitTraversal();
  while (polys->GetNextCell(ids)) {
    double p0[3], pi[3], pj[3];
    if (ids->GetNumberOfIds() < 3) {
      continue;
    }
    pd->GetPoint(ids->GetId(0), p0);
    for (vtkIdType i = 1; i + 1 < ids->GetNumberOfIds(); ++i) {
      pd->GetPoint(ids->GetId(i), pi);
      pd->GetPoint(ids->GetId(i + 1), pj);
      const glm::dvec3 a(p0[0], p0[1], p0[2]), b(pi[0], pi[1], pi[2]), c(pj[0], pj[1], pj[2]);
      s.area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
  }
  return s;
}

MeshSummary summarize(const qv::LoadedMesh& loaded) {
  const qv::MeshInfo info = qv::computeMeshInfo(loaded);
  MeshSummary s;
  s.points = info.vertices;
  s.polygons = info.faces;
  if (info.bounds) {
    s.bounds = *info.bounds;
  }
  s.area = info.area;
  return s;
}

} // namespace qvtest
