// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Cell locators for the big surfaces a cell picker tests (the probe, m,
// double-click focus). Without one, vtkCellPicker intersects the ray with
// every cell of every actor: 0.5-0.7 s a pick at 1.2M triangles on this
// machine; through a vtkCellLocator, 0.04 ms (0.12 ms at 5M; tests/bench
// bench_probe). VTK 9.1's vtkStaticCellLocator builds faster but its line
// intersection took a neighbouring face at 7 of 41 pixels of the test, so
// the classic locator it is (built in 0.2 s at 1M triangles, 1 s at 5M, on
// the first pick, or when the probe is turned on). It is kept while the surface's points and cells
// stay the same; the actor's placement does not matter (the picker brings the ray into the data's
// coordinates), so moving an object or the camera never rebuilds one.
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <vector>

class vtkCellPicker;
class vtkDataSet;
class vtkRenderer;
class vtkCellLocator;

namespace qv {

class PickLocators {
public:
  // Surfaces of fewer cells are left to the picker's own loop, as fast there.
  static constexpr vtkIdType kFromCells = 20000;

  PickLocators();
  ~PickLocators();
  PickLocators(const PickLocators&) = delete;
  PickLocators& operator=(const PickLocators&) = delete;

  // Gives `picker` a locator for the polygonal data of each visible,
  // pickable actor of `renderer` with kFromCells cells or more, building
  // those it lacks or whose mesh changed; forgets the others.
  void prepare(vtkCellPicker* picker, vtkRenderer* renderer);

  // A renderer for the pickers that sees what `scene` sees (its window,
  // viewport, camera and props) and is never drawn. A picker converts
  // coordinates through the renderer it is given, which marks that renderer
  // modified and so throws away the scene renderer's backing store, the
  // picture the probe's label is drawn over (InspectionTools).
  vtkRenderer* pickRenderer(vtkRenderer* scene);

  // How many locators were built so far (a test's count of rebuilds).
  int builds() const { return builds_; }

private:
  struct Entry {
    vtkSmartPointer<vtkDataSet> data;
    vtkMTimeType meshAt = 0;
    vtkSmartPointer<vtkCellLocator> locator;
  };
  std::vector<Entry> entries_;
  int builds_ = 0;
  vtkSmartPointer<vtkRenderer> pick_;
};

} // namespace qv
