// SPDX-License-Identifier: BSD-3-Clause
#include "MeasurementsDock.h"

#include "DockScroll.h"
#include "InspectionEdits.h"
#include "SceneDocument.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

namespace qv {
namespace {
QString point(const Vec3& p) {
  return QStringLiteral("(%1, %2, %3)").arg(p.x, 0, 'g', 5).arg(p.y, 0, 'g', 5).arg(p.z, 0, 'g', 5);
}
} // namespace

MeasurementsDock::MeasurementsDock(SceneDocument* document, InspectionEdits* edits, QWidget* parent)
    : QDockWidget(tr("Measurements"), parent), document_(document), edits_(edits),
      table_(new QTableWidget(0, 4)) {
  setObjectName(QStringLiteral("MeasurementsDock"));
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  table_->setHorizontalHeaderLabels({tr("Name"), tr("Distance"), tr("From"), tr("To")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  layout->addWidget(table_);
  auto* buttons = new QHBoxLayout;
  auto* copy = new QPushButton(tr("Copy"));
  auto* remove = new QPushButton(tr("Delete"));
  buttons->addWidget(copy);
  buttons->addWidget(remove);
  layout->addLayout(buttons);
  setWidget(scrollable(body));

  // Ctrl+C and Delete in the table act on measurements, not on the view.
  auto* copyAction = new QAction(tr("Copy Measurements"), table_);
  copyAction->setShortcut(QKeySequence::Copy);
  copyAction->setShortcutContext(Qt::WidgetShortcut);
  table_->addAction(copyAction);
  auto* deleteAction = new QAction(tr("Delete Measurements"), table_);
  deleteAction->setShortcut(QKeySequence::Delete);
  deleteAction->setShortcutContext(Qt::WidgetShortcut);
  table_->addAction(deleteAction);
  connect(copyAction, &QAction::triggered, this, &MeasurementsDock::copySelection);
  connect(deleteAction, &QAction::triggered, this, &MeasurementsDock::deleteSelection);
  connect(copy, &QPushButton::clicked, this, &MeasurementsDock::copySelection);
  connect(remove, &QPushButton::clicked, this, &MeasurementsDock::deleteSelection);
  connect(table_, &QTableWidget::cellChanged, this, &MeasurementsDock::onCellChanged);
  // Queued: a rename arrives from the table's own cellChanged, whose item a
  // rebuild would delete under it.
  connect(edits_, &InspectionEdits::measurementsChanged, this, &MeasurementsDock::rebuild,
          Qt::QueuedConnection);
  rebuild();
}

void MeasurementsDock::rebuild() {
  const QScopedValueRollback<bool> guard(updating_, true);
  const Scene& scene = document_->scene();
  table_->setRowCount(static_cast<int>(scene.measurements().size()));
  for (std::size_t i = 0; i < scene.measurements().size(); ++i) {
    const Measurement& m = scene.measurements()[i];
    const auto a = scene.worldPoint(m.a), b = scene.worldPoint(m.b);
    const int row = static_cast<int>(i);
    auto* name = new QTableWidgetItem(QString::fromStdString(m.name));
    table_->setItem(row, 0, name);
    const QString gone = tr("(object removed)");
    const QString cells[3] = {a && b ? QString::number(glm::length(*b - *a), 'g', 6) : gone,
                              a ? point(*a) : gone, b ? point(*b) : gone};
    for (int c = 0; c < 3; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      item->setToolTip(
          c == 0 ? QString()
                 : QString::fromStdString(scene.nameOf(c == 1 ? m.a.object : m.b.object)));
      table_->setItem(row, c + 1, item);
    }
  }
  table_->resizeColumnsToContents();
}

void MeasurementsDock::onCellChanged(int row, int column) {
  if (updating_ || column != 0 || row < 0) {
    return;
  }
  edits_->renameMeasurement(static_cast<std::size_t>(row), table_->item(row, 0)->text());
}

QString MeasurementsDock::selectionText() const {
  std::set<int> rows;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows()) {
    rows.insert(i.row());
  }
  const Scene& scene = document_->scene();
  QStringList lines;
  for (std::size_t i = 0; i < scene.measurements().size(); ++i) {
    const Measurement& m = scene.measurements()[i];
    const auto a = scene.worldPoint(m.a), b = scene.worldPoint(m.b);
    if ((rows.empty() || rows.count(static_cast<int>(i))) && a && b) {
      lines << QString::fromStdString(measurementText(m.name, *a, *b));
    }
  }
  return lines.join('\n');
}

void MeasurementsDock::copySelection() const {
  QApplication::clipboard()->setText(selectionText());
}

void MeasurementsDock::deleteSelection() {
  std::vector<int> rows;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows()) {
    rows.push_back(i.row());
  }
  std::sort(rows.rbegin(), rows.rend()); // from the end, so the indices stay valid
  for (int r : rows) {
    edits_->removeMeasurement(static_cast<std::size_t>(r));
  }
}

} // namespace qv
