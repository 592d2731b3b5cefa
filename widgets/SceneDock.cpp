// SPDX-License-Identifier: BSD-3-Clause
#include "SceneDock.h"

#include "DockScroll.h"
#include "SceneDocument.h"

#include <QColorDialog>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QVBoxLayout>

namespace qv {
namespace {
QColor toQColor(const Vec3& c) {
  return QColor::fromRgbF(c.x, c.y, c.z);
}
QIcon swatch(const Vec3& c) {
  QPixmap pm(14, 14);
  pm.fill(toQColor(c));
  return QIcon(pm);
}
} // namespace

SceneDock::SceneDock(SceneDocument* document, QWidget* parent)
    : QDockWidget(tr("Scene"), parent), document_(document), list_(new QListWidget) {
  setObjectName(QStringLiteral("SceneDock"));
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  list_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  layout->addWidget(list_);
  auto* buttons = new QHBoxLayout;
  auto* color = new QPushButton(tr("Colour..."));
  auto* remove = new QPushButton(tr("Remove"));
  buttons->addWidget(color);
  buttons->addWidget(remove);
  layout->addLayout(buttons);
  setWidget(scrollable(body));

  connect(color, &QPushButton::clicked, this, &SceneDock::chooseColor);
  connect(remove, &QPushButton::clicked, this, &SceneDock::removeCurrent);
  connect(list_, &QListWidget::itemChanged, this, &SceneDock::onItemChanged);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row == sectionRow()) {
      emit currentChanged(-1);
      if (!updating_) {
        emit sectionChosen();
      }
      return;
    }
    emit currentChanged(row);
  });
  connect(document_, &SceneDocument::objectsChanged, this, &SceneDock::rebuild);
  connect(document_, &SceneDocument::objectChanged, this, &SceneDock::refreshRow);
  rebuild();
}

int SceneDock::currentIndex() const {
  const int row = list_->currentRow();
  return row < static_cast<int>(document_->scene().size()) ? row : -1;
}

int SceneDock::sectionRow() const {
  const int row = static_cast<int>(document_->scene().size());
  return row < list_->count() ? row : -1;
}

void SceneDock::setCurrentIndex(int index) {
  list_->setCurrentRow(index);
}

void SceneDock::setSectionCurrent() {
  const int row = sectionRow();
  if (row >= 0 && list_->currentRow() != row) {
    const QScopedValueRollback<bool> guard(updating_, true);
    list_->setCurrentRow(row);
  }
}

void SceneDock::rebuild() {
  // A newly opened mesh becomes the current object (the docks show it), as
  // a new layer does in MeshLab; otherwise the current row stays.
  const int before = objectRows_;
  int keep = static_cast<int>(document_->scene().size()) > before ? -1 : list_->currentRow();
  {
    // Rows are filled from the scene, not edited by the user: no itemChanged
    // may turn into a command. The rollback keeps the guard up even when a
    // slot reached from here (currentRowChanged -> the docks) refreshes a
    // row itself; a plain flag was reset by that nested call, and the next
    // new row, not yet checked, read as "hide this object".
    const QScopedValueRollback<bool> guard(updating_, true);
    list_->clear();
    const Scene& scene = document_->scene();
    for (std::size_t i = 0; i < scene.size(); ++i) {
      auto* item = new QListWidgetItem;
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsEditable);
      fillRow(item, scene.at(i));
      list_->addItem(item);
    }
    if (scene.section() != SectionPlane{}) { // on, or off after it was shown
      list_->addItem(makeSectionItem());
    }
  }
  const int n = objectRows_ = static_cast<int>(document_->scene().size());
  const int row = n == 0 ? -1 : std::clamp(keep < 0 ? n - 1 : keep, 0, n - 1);
  {
    const QSignalBlocker block(list_); // one currentChanged below, not two
    setCurrentIndex(row);
  }
  emit currentChanged(currentIndex());
}

QListWidgetItem* SceneDock::makeSectionItem() const {
  auto* item = new QListWidgetItem(tr("Section plane"));
  item->setFlags((item->flags() | Qt::ItemIsUserCheckable) & ~Qt::ItemIsEditable);
  item->setCheckState(document_->scene().section().enabled ? Qt::Checked : Qt::Unchecked);
  item->setIcon(swatch(Vec3(0.35, 0.85, 0.95)));
  item->setToolTip(tr("Cuts every object; p over its outline, or select this row, to move it"));
  return item;
}

void SceneDock::refreshSectionRow() {
  const Scene& scene = document_->scene();
  if (objectRows_ != static_cast<int>(scene.size())) {
    rebuild(); // the objects changed too (a new scene): all rows
    return;
  }
  const QScopedValueRollback<bool> guard(updating_, true);
  const QSignalBlocker block(list_);
  const bool wanted = scene.section() != SectionPlane{};
  const int row = sectionRow();
  if (wanted && row < 0) {
    list_->addItem(makeSectionItem());
  } else if (!wanted && row >= 0) {
    const bool wasCurrent = list_->currentRow() == row;
    delete list_->takeItem(row);
    if (wasCurrent && objectRows_ > 0) {
      list_->setCurrentRow(objectRows_ - 1);
    }
  } else if (row >= 0) {
    list_->item(row)->setCheckState(scene.section().enabled ? Qt::Checked : Qt::Unchecked);
  }
}

void SceneDock::fillRow(QListWidgetItem* item, const SceneObject& o) {
  item->setText(QString::fromStdString(o.name));
  item->setCheckState(o.visible ? Qt::Checked : Qt::Unchecked);
  item->setIcon(swatch(o.color));
  item->setToolTip(o.file.empty() ? tr("generated") : QString::fromStdString(o.file));
}

void SceneDock::refreshRow(int index) {
  QListWidgetItem* item = list_->item(index);
  if (!item || index >= static_cast<int>(document_->scene().size())) {
    return;
  }
  const QScopedValueRollback<bool> guard(updating_, true);
  fillRow(item, document_->scene().at(static_cast<std::size_t>(index)));
}

void SceneDock::onItemChanged(QListWidgetItem* item) {
  if (updating_) {
    return;
  }
  const int row = list_->row(item);
  if (row < 0) {
    return;
  }
  if (row == sectionRow()) {
    emit sectionToggled(item->checkState() == Qt::Checked);
    return;
  }
  const auto index = static_cast<std::size_t>(row);
  document_->setVisible(index, item->checkState() == Qt::Checked);
  if (item->text().toStdString() != document_->scene().at(index).name) {
    document_->rename(index, item->text());
    refreshRow(row); // shows the unique name actually given, or the old one
  }
}

void SceneDock::chooseColor() {
  const int row = currentIndex();
  if (row < 0) {
    return;
  }
  const auto index = static_cast<std::size_t>(row);
  const QColor c = QColorDialog::getColor(toQColor(document_->scene().at(index).color), this,
                                          tr("Object Colour"));
  if (c.isValid()) {
    document_->setColor(index, Vec3(c.redF(), c.greenF(), c.blueF()));
  }
}

void SceneDock::removeCurrent() {
  const int row = currentIndex();
  if (row >= 0) {
    document_->remove(static_cast<std::size_t>(row));
  }
}

} // namespace qv
