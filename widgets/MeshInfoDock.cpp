// SPDX-License-Identifier: BSD-3-Clause
#include "MeshInfoDock.h"

#include "SceneDocument.h"
#include "meshio/MeshInfo.h"
#include "scene/SceneTime.h"

#include <vtkDataSet.h>
#include <vtkPolyData.h>

#include <QFontDatabase>
#include <QTextBlockFormat>
#include <QTextCursor>
#include <QTextEdit>

namespace qv {

MeshInfoDock::MeshInfoDock(SceneDocument* document, QWidget* parent)
    : QDockWidget(tr("Mesh Info"), parent), document_(document), text_(new QTextEdit) {
  setObjectName(QStringLiteral("MeshInfoDock"));
  text_->setReadOnly(true);
  text_->setLineWrapMode(QTextEdit::WidgetWidth);
  text_->setWordWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere); // a path anywhere
  text_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  text_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  setWidget(text_);
  connect(document_, &SceneDocument::objectsChanged, this, [this] { showObject(index_); });
  connect(document_, &SceneDocument::meshBuilt, this, [this](int i, bool) {
    if (i == index_) {
      showObject(index_);
    }
  });
}

QString MeshInfoDock::text() const {
  return text_->toPlainText();
}

void MeshInfoDock::setText(const QString& text) {
  text_->setPlainText(text);
  // A hanging indent: a wrapped line goes on under the values.
  const qreal labels =
      text_->fontMetrics().horizontalAdvance(QString(kLabelColumn, QLatin1Char(' ')));
  QTextBlockFormat hanging;
  hanging.setLeftMargin(labels);
  hanging.setTextIndent(-labels);
  QTextCursor all(text_->document());
  all.select(QTextCursor::Document);
  all.mergeBlockFormat(hanging);
}

void MeshInfoDock::showObject(int index) {
  index_ = index;
  const Scene& scene = document_->scene();
  if (index < 0 || index >= static_cast<int>(scene.size())) {
    setText(tr("No object selected."));
    text_->setToolTip(QString());
    return;
  }
  const SceneObject& o = scene.at(static_cast<std::size_t>(index));
  text_->setToolTip(o.file.empty() ? QString() : QString::fromStdString(o.file));
  if (!document_->meshReady(static_cast<std::size_t>(index))) {
    // Drawn from the file's arrays; the statistics need OpenMesh's mesh,
    // which is being built (a few hundred ms for millions of faces).
    setText(tr("Name        %1\nFile        %2\nVertices    %3\nFaces       %4\n\n"
               "Statistics: computing…")
                .arg(QString::fromStdString(o.name))
                .arg(QString::fromStdString(o.file))
                .arg(o.polyData->GetNumberOfPoints())
                .arg(o.polyData->GetNumberOfPolys()));
    return;
  }
  const MeshInfo info = computeMeshInfo(*o.mesh);
  QString faceSizes;
  for (const auto& [size, count] : info.faceSizes) {
    faceSizes += QStringLiteral("%1-gons: %2  ").arg(size).arg(count);
  }
  QString s;
  s += tr("Name        %1\n").arg(QString::fromStdString(o.name));
  s += tr("File        %1\n")
           .arg(o.file.empty() ? tr("(generated)") : QString::fromStdString(o.file));
  if (o.series) {
    // Which step these statistics are of, and the steps that cannot be shown.
    const SeriesListing& l = o.series->listing;
    s += tr("Series      %1\n            %2\n")
             .arg(QString::fromStdString(stepLabel(o)),
                  QString::fromStdString(l.steps[o.series->shown].file));
    const std::size_t missing = l.steps.size() - l.usableSteps();
    if (missing > 0) {
      s += tr("            %n step(s) missing\n", nullptr, static_cast<int>(missing));
    }
  }
  s += tr("Vertices    %1\nFaces       %2\nEdges       %3\n")
           .arg(info.vertices)
           .arg(info.faces)
           .arg(info.edges);
  s += tr("Face sizes  %1\n").arg(faceSizes.trimmed());
  if (info.faces == 0 && info.vertices > 0) {
    s += tr("Kind        point cloud of %1 points\n").arg(info.vertices);
  } else if (o.vertexCells && info.isolatedVertices > 0) {
    s += tr("Kind        surface and %1 free points\n").arg(info.isolatedVertices);
  }
  if (info.bounds) {
    const auto& b = *info.bounds;
    s += tr("Bounds      x %1 .. %2\n            y %3 .. %4\n            z %5 .. %6\n")
             .arg(b[0])
             .arg(b[1])
             .arg(b[2])
             .arg(b[3])
             .arg(b[4])
             .arg(b[5]);
  }
  s += tr("Area        %1\n").arg(info.area, 0, 'g', 8);
  s += tr("Volume      %1\n")
           .arg(info.volume ? QString::number(*info.volume, 'g', 8) +
                                  (info.facesInward ? tr(" (faces point inward)") : QString())
                            : tr("(not closed)"));
  s += tr("Closed      %1\n").arg(info.closed ? tr("yes") : tr("no"));
  if (o.volume) {
    // The grid the surface is the outside of, kept for solid sections.
    s += tr("3-D cells   %1 (%2 points), cut solid by the section plane\n")
             .arg(o.volume->GetNumberOfCells())
             .arg(o.volume->GetNumberOfPoints());
  }
  s += tr("Boundary    %1 edges in %2 loops\n").arg(info.boundaryEdges).arg(info.boundaryLoops);
  s += tr("Non-manifold vertices %1\nIsolated vertices     %2\n")
           .arg(info.nonManifoldVertices)
           .arg(info.isolatedVertices);
  s += tr("Euler characteristic  %1\n").arg(info.eulerCharacteristic);
  s += tr("Normals     %1\nColours     %2\n")
           .arg(o.normalsFromFile ? tr("from file") : tr("computed"))
           .arg(o.colorsFromFile ? tr("from file") : tr("none"));
  for (const FieldSummary& a : summarizeFields(o.fields)) {
    s += tr("Array       %1 (%2%3)%4\n")
             .arg(QString::fromStdString(a.name))
             .arg(QString::fromLatin1(associationName(a.association)))
             .arg(a.components > 1 ? tr(", %1 components").arg(a.components) : QString())
             .arg(a.range.valid()
                      ? tr(" %1 .. %2").arg(a.range.min, 0, 'g', 6).arg(a.range.max, 0, 'g', 6)
                      : tr(" no finite values"));
  }
  for (const auto& w : o.loadWarnings) {
    s += tr("Warning: %1\n").arg(QString::fromStdString(w));
  }
  setText(s);
}

} // namespace qv
