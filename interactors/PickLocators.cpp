// SPDX-License-Identifier: BSD-3-Clause
#include "PickLocators.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCellLocator.h>
#include <vtkCellPicker.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace qv {

PickLocators::PickLocators() = default;

PickLocators::~PickLocators() {
  if (pick_) {
    // Its props are the scene renderer's: let them go without releasing
    // their graphics resources, which are the scene's.
    pick_->GetViewProps()->RemoveAllItems();
  }
}

vtkRenderer* PickLocators::pickRenderer(vtkRenderer* scene) {
  if (!pick_) {
    pick_ = vtkSmartPointer<vtkRenderer>::New();
  }
  if (pick_->GetRenderWindow() != scene->GetRenderWindow()) {
    pick_->GetViewProps()->RemoveAllItems();          // (as in the destructor)
    pick_->SetRenderWindow(scene->GetRenderWindow()); // not added to it: never drawn
  }
  pick_->SetViewport(scene->GetViewport());
  pick_->SetActiveCamera(scene->GetActiveCamera());
  // The same props, in the same order (the collection only: adding a prop
  // to a renderer the ordinary way would make it a consumer of this one).
  vtkPropCollection* mine = pick_->GetViewProps();
  vtkPropCollection* theirs = scene->GetViewProps();
  mine->RemoveAllItems();
  vtkCollectionSimpleIterator it;
  theirs->InitTraversal(it);
  while (vtkProp* p = theirs->GetNextProp(it)) {
    mine->AddItem(p);
  }
  return pick_;
}

void PickLocators::prepare(vtkCellPicker* picker, vtkRenderer* renderer) {
  picker->RemoveAllLocators();
  std::vector<Entry> kept;
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it)) {
    vtkMapper* mapper = actor->GetMapper();
    auto* poly = mapper ? vtkPolyData::SafeDownCast(mapper->GetInput()) : nullptr;
    if (!actor->GetVisibility() || !actor->GetPickable() || !poly ||
        poly->GetNumberOfPolys() < kFromCells) {
      continue;
    }
    const auto same = [&](const Entry& e) {
      return e.data.Get() == poly;
    };
    if (std::any_of(kept.begin(), kept.end(), same)) {
      continue; // another actor of the same data
    }
    auto found = std::find_if(entries_.begin(), entries_.end(), same);
    Entry e;
    if (found != entries_.end() && found->meshAt == poly->GetMeshMTime()) {
      e = std::move(*found);
    } else {
      e.data = poly;
      e.meshAt = poly->GetMeshMTime();
      e.locator = vtkSmartPointer<vtkCellLocator>::New();
      e.locator->SetDataSet(poly);
      e.locator->BuildLocator();
      ++builds_;
    }
    if (found != entries_.end()) {
      entries_.erase(found);
    }
    picker->AddLocator(e.locator);
    kept.push_back(std::move(e));
  }
  entries_ = std::move(kept); // a surface no longer drawn lets its locator go
}

} // namespace qv
