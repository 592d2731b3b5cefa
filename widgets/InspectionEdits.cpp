// SPDX-License-Identifier: BSD-3-Clause
#include "InspectionEdits.h"

#include "SceneDocument.h"
#include "SceneEditCommand.h"

#include <QUndoStack>

namespace qv {

InspectionEdits::InspectionEdits(SceneDocument* document, QObject* parent)
    : QObject(parent), document_(document) {
  // Ends follow their objects: the distances after a move, rename or bake.
  const auto follow = [this] {
    if (!document_->scene().measurements().empty()) {
      emit measurementsChanged();
    }
  };
  connect(document_, &SceneDocument::objectChanged, this, follow);
  connect(document_, &SceneDocument::objectMoved, this, follow);
  connect(document_, &SceneDocument::objectsChanged, this, [this, follow] {
    follow();
    emit sectionChanged(); // a new scene has its own plane
  });
  connect(document_, &SceneDocument::geometryChanged, this, follow);
  // Whoever changed the plane or the list (an edit here, a session playing
  // or opened, a drag of the plane): the scene said so.
  connect(document_, &SceneDocument::sectionChanged, this, &InspectionEdits::sectionChanged);
  connect(document_, &SceneDocument::measurementsChanged, this,
          &InspectionEdits::measurementsChanged);
}

void InspectionEdits::applySection(const SectionPlane& plane) {
  document_->scene().setSection(plane);
}

void InspectionEdits::setSectionPlane(const SectionPlane& plane, const QString& what,
                                      bool undoable) {
  const SectionPlane before = document_->scene().section();
  if (plane == before) {
    return;
  }
  if (!undoable) {
    applySection(plane);
    return;
  }
  document_->undoStack()->push(new SceneEditCommand(
      what, [this, plane] { applySection(plane); }, [this, before] { applySection(before); }));
}

void InspectionEdits::recordSectionMove(const SectionPlane& before, const SectionPlane& after) {
  if (before == after) {
    return;
  }
  document_->undoStack()->push(new SceneEditCommand(
      tr("Move Section Plane"), [this, after] { applySection(after); },
      [this, before] { applySection(before); }));
}

void InspectionEdits::setSectionEnabled(bool on) {
  SectionPlane p = document_->scene().section();
  p.enabled = on;
  setSectionPlane(p, on ? tr("Show Section Plane") : tr("Hide Section Plane"));
}

void InspectionEdits::setObjectClipped(std::size_t index, bool clipped) {
  Scene& scene = document_->scene();
  if (index >= scene.size() || scene.at(index).clipped == clipped) {
    return;
  }
  const ObjectId id = scene.at(index).id;
  auto apply = [this, id](bool on) {
    document_->scene().setClipped(id, on);
  };
  const QString name = document_->objectName(index);
  document_->undoStack()->push(new SceneEditCommand(
      clipped ? tr("Cut %1").arg(name) : tr("Keep %1 Whole").arg(name),
      [apply, clipped] { apply(clipped); }, [apply, clipped] { apply(!clipped); }));
}

void InspectionEdits::applyMeasurements(const std::vector<Measurement>& list) {
  document_->scene().setMeasurements(list);
}

void InspectionEdits::pushMeasurements(const std::vector<Measurement>& after, const QString& what) {
  const std::vector<Measurement> before = document_->scene().measurements();
  document_->undoStack()->push(new SceneEditCommand(
      what, [this, after] { applyMeasurements(after); },
      [this, before] { applyMeasurements(before); }));
}

void InspectionEdits::addMeasurement(const Measurement& m) {
  auto after = document_->scene().measurements();
  after.push_back(m);
  pushMeasurements(after, tr("Measure %1").arg(QString::fromStdString(m.name)));
}

void InspectionEdits::removeMeasurement(std::size_t index) {
  auto after = document_->scene().measurements();
  if (index >= after.size()) {
    return;
  }
  const QString name = QString::fromStdString(after[index].name);
  after.erase(after.begin() + static_cast<std::ptrdiff_t>(index));
  pushMeasurements(after, tr("Delete %1").arg(name));
}

void InspectionEdits::renameMeasurement(std::size_t index, const QString& name) {
  auto after = document_->scene().measurements();
  const std::string wanted = name.trimmed().toStdString();
  if (index >= after.size() || wanted.empty() || wanted == after[index].name) {
    emit measurementsChanged(); // the dock shows the name it had
    return;
  }
  for (const Measurement& m : after) {
    if (m.name == wanted) {
      emit measurementsChanged(); // names stay unique: sessions key nothing by them, people do
      return;
    }
  }
  const QString old = QString::fromStdString(after[index].name);
  after[index].name = wanted;
  pushMeasurements(after, tr("Rename %1").arg(old));
}

} // namespace qv
