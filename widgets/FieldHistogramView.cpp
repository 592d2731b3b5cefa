#include "FieldHistogramView.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace qv {

FieldHistogramView::FieldHistogramView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("fieldHistogram"));
  setMinimumHeight(70);
}

void FieldHistogramView::setHistogram(std::vector<std::size_t> counts, const QString& colormap) {
  counts_ = std::move(counts);
  colormap_ = colormap;
  update();
}

void FieldHistogramView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QRectF area = QRectF(rect()).adjusted(2, 2, -2, -2);
  p.fillRect(rect(), palette().base());
  const std::size_t most = counts_.empty() ? 0 : *std::max_element(counts_.begin(), counts_.end());
  const ColormapTable* map = findColormap(colormap_.toStdString());
  if (most == 0 || map == nullptr) {
    p.setPen(palette().color(QPalette::Disabled, QPalette::Text));
    p.drawText(rect(), Qt::AlignCenter, tr("no values to show"));
    return;
  }
  const double top = std::log1p(static_cast<double>(most));
  const double w = area.width() / static_cast<double>(counts_.size());
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    if (counts_[i] == 0) {
      continue;
    }
    const Rgb c = colormapColor(*map, (static_cast<double>(i) + 0.5) / counts_.size());
    const double h = area.height() * std::log1p(static_cast<double>(counts_[i])) / top;
    // An outline, so bars the colour of the background (white, black) show.
    p.setPen(QPen(palette().color(QPalette::Mid), 1.0));
    p.setBrush(QColor::fromRgbF(c.r, c.g, c.b));
    p.drawRect(QRectF(area.left() + i * w, area.bottom() - h, std::max(w - 1.0, 1.0), h));
  }
}

} // namespace qv
