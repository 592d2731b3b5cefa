// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A view's drawn copy of an object's surface with its normals split at the
// feature angle (mesh/FeatureNormals.h, issue 30): the scene's points, then
// one copy of each crease vertex per extra fan; the scene's faces in their
// order, their corners re-pointed at the copies; every point array of the
// scene's surface carried to the copies, and the split normals. So flat
// faces draw flat and creases sharp, while a face id still names the mesh's
// face and a point id below the vertex count its vertex.
//
// Normals a file brings are drawn as they are, and 180 degrees draws the
// smooth normals: both are the scene's surface shallow-copied, as before.
// Big surfaces in the window are split on a worker thread after the first
// frame, drawn smooth until then (the first frame does not wait for it).
#include "mesh/FeatureNormals.h"
#include "scene/SceneObject.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cstdint>
#include <future>
#include <memory>
#include <vector>

namespace qv {

class FeatureSurface {
public:
  // Surfaces of this many triangles up are split on a worker in the
  // background mode (~10 ms at this size, tests/bench bench_feature_normals).
  static constexpr vtkIdType kBackgroundFrom = 200'000;

  FeatureSurface();
  ~FeatureSurface();
  FeatureSurface(const FeatureSurface&) = delete;
  FeatureSurface& operator=(const FeatureSurface&) = delete;

  // Follows the object's surface (under its threshold: the kept part,
  // ThresholdSurface.h) at `angle` degrees, its normals kept when they are
  // the file's. True when the drawn copy took new arrays (the colouring's
  // values must be set again).
  bool update(const SceneObject& object, double angle, bool background);
  // Takes a worker's split once it is done: true when the copy changed.
  bool takeIfReady();
  bool pending() const { return job_ != nullptr; }

  // What the view draws; the same object for the view's whole life.
  vtkPolyData* surface() const { return surface_; }
  // The scene vertex each point past the source's count repeats.
  const std::vector<std::uint32_t>& copies() const { return copies_; }
  // The scene vertex drawn point `id` is (itself below the vertex count),
  // and the mesh face drawn cell `cell` is; -1 when the copy is not made of
  // the mesh's (a volume's thresholded surface).
  vtkIdType sourcePoint(vtkIdType id) const;
  vtkIdType sourceFace(vtkIdType cell) const;
  const std::vector<std::uint32_t>& faces() const { return faces_; }
  bool meshIds() const { return meshIds_; }
  // The feature edges (sharp, boundary, non-manifold) as lines over the
  // scene's points, made on first ask for the current angle.
  vtkPolyData* featureEdges();

private:
  struct Job;
  void apply(const FeatureSplit& split);

  vtkSmartPointer<vtkPolyData> surface_;
  vtkSmartPointer<vtkPolyData> scene_; // the object's surface
  vtkMTimeType sceneAt_ = 0;
  vtkSmartPointer<vtkPolyData> source_; // what is split: it, or its thresholded part
  Threshold threshold_;
  std::shared_ptr<const FieldArray> thresholdField_;
  std::vector<std::uint32_t> faces_;
  bool meshIds_ = true;
  double angle_ = -1.0;
  bool keepNormals_ = false;
  std::vector<std::uint32_t> copies_;
  vtkSmartPointer<vtkPolyData> edges_;
  std::unique_ptr<Job> job_;
};

} // namespace qv
