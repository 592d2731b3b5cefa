// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The undoable edits of what looks inside the scene (issue 18): the section
// plane and the measurements. The views' c, Shift+C and m keys, the Scene
// dock's plane row and the Measurements dock all go through here, on the
// document's undo stack.
#include "inspect/Measurement.h"
#include "inspect/SectionPlane.h"

#include <QObject>
#include <QString>

namespace qv {

class SceneDocument;

class InspectionEdits : public QObject {
  Q_OBJECT
public:
  explicit InspectionEdits(SceneDocument* document, QObject* parent = nullptr);

  // `undoable` false: as given on the command line, no undo step.
  void setSectionPlane(const SectionPlane& plane, const QString& what, bool undoable = true);
  void setSectionEnabled(bool on);
  // The plane was moved live (a drag in a view) from `before` to where it is,
  // `after`: one undo step (its first redo changes nothing).
  void recordSectionMove(const SectionPlane& before, const SectionPlane& after);
  void addMeasurement(const Measurement& m);
  void removeMeasurement(std::size_t index);
  void renameMeasurement(std::size_t index, const QString& name);
  // Whether the plane cuts object `index` (Inspect > Cut Current Object).
  void setObjectClipped(std::size_t index, bool clipped);

signals:
  void sectionChanged();
  void measurementsChanged();

private:
  void applySection(const SectionPlane& plane);
  void applyMeasurements(const std::vector<Measurement>& list);
  void pushMeasurements(const std::vector<Measurement>& after, const QString& what);

  SceneDocument* document_;
};

} // namespace qv
