// SPDX-License-Identifier: BSD-3-Clause
#include "FieldHistogramView.h"

#include "fields/ScaleTicks.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace qv {
namespace {
constexpr int kTickLength = 3;

// "1", "10", "100", "1k", "10k", "100k", "1M", ...
QString countText(double n) {
  if (n >= 1e6) {
    return QStringLiteral("%1M").arg(n / 1e6);
  }
  if (n >= 1e3) {
    return QStringLiteral("%1k").arg(n / 1e3);
  }
  return QString::number(n);
}

std::size_t most(const std::vector<std::size_t>& counts) {
  return counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
}
} // namespace

FieldHistogramView::FieldHistogramView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("fieldHistogram"));
  setMinimumHeight(90);
}

void FieldHistogramView::setHistogram(std::vector<std::size_t> counts, const QString& colormap,
                                      const ColorScale& scale) {
  counts_ = std::move(counts);
  colormap_ = colormap;
  scale_ = scale;
  update();
}

QStringList FieldHistogramView::countLabels() const {
  QStringList out;
  const double top = static_cast<double>(most(counts_));
  for (double p = 1.0; p <= top; p *= 10.0) {
    out << countText(p);
  }
  return out;
}

QStringList FieldHistogramView::valueLabels() const {
  QStringList out;
  for (const ScaleTick& t : scaleTicks(scale_, 5)) {
    out << QString::fromStdString(t.label);
  }
  return out;
}

void FieldHistogramView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  const std::size_t peak = most(counts_);
  const ColormapTable* map = findColormap(colormap_.toStdString());
  if (peak == 0 || map == nullptr) {
    p.setPen(palette().color(QPalette::Disabled, QPalette::Text));
    p.drawText(rect(), Qt::AlignCenter, tr("no values to show"));
    return;
  }
  QFont small = font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
  p.setFont(small);
  const QFontMetrics fm(small);
  // The plot inside its axes: counts to the left, values below.
  const QStringList counts = countLabels();
  int countWidth = 0;
  for (const QString& c : counts) {
    countWidth = std::max(countWidth, fm.horizontalAdvance(c));
  }
  const QRectF plot = QRectF(rect()).adjusted(countWidth + kTickLength + 4, fm.height() / 2.0,
                                              -fm.horizontalAdvance(QStringLiteral("0")) * 2,
                                              -(fm.height() + kTickLength + 2));
  const double top = std::log1p(static_cast<double>(peak));
  const double w = plot.width() / static_cast<double>(counts_.size());
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    if (counts_[i] == 0) {
      continue;
    }
    const Rgb c = colormapColor(*map, (static_cast<double>(i) + 0.5) / counts_.size());
    const double h = plot.height() * std::log1p(static_cast<double>(counts_[i])) / top;
    // An outline, so bars the colour of the background (white, black) show.
    p.setPen(QPen(palette().color(QPalette::Mid), 1.0));
    p.setBrush(QColor::fromRgbF(c.r, c.g, c.b));
    p.drawRect(QRectF(plot.left() + i * w, plot.bottom() - h, std::max(w - 1.0, 1.0), h));
  }
  p.setPen(palette().color(QPalette::Text));
  p.drawLine(plot.bottomLeft(), plot.topLeft());
  p.drawLine(plot.bottomLeft(), plot.bottomRight());
  // Count axis: 1, 10, 100, ... on the log1p scale the bars use.
  double value = 1.0;
  for (const QString& label : counts) {
    const double y = plot.bottom() - plot.height() * std::log1p(value) / top;
    p.drawLine(QPointF(plot.left() - kTickLength, y), QPointF(plot.left(), y));
    p.drawText(QRectF(0, y - fm.height() / 2.0, plot.left() - kTickLength - 2, fm.height()),
               Qt::AlignRight | Qt::AlignVCenter, label);
    value *= 10.0;
  }
  // Value axis: the colour bar's ticks, where they fit.
  double lastRight = -1e9;
  for (const ScaleTick& t : scaleTicks(scale_, 5)) {
    const double x = plot.left() + t.position * plot.width();
    const QString label = QString::fromStdString(t.label);
    const double half = fm.horizontalAdvance(label) / 2.0;
    const double left = std::clamp(x - half, 0.0, width() - 2 * half);
    p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + kTickLength));
    if (left > lastRight + 4) {
      p.drawText(QRectF(left, plot.bottom() + kTickLength, 2 * half + 1, fm.height()),
                 Qt::AlignCenter, label);
      lastRight = left + 2 * half;
    }
  }
}

} // namespace qv
