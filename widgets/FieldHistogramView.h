#pragma once
// The histogram in the Colour dock: one bar per bin of the colour scale,
// each painted in the colormap's colour there, so the dock shows at a glance
// how much of the surface takes which colour (a log count axis: a few
// outliers stay visible beside a peak).
#include "fields/Colormap.h"

#include <QWidget>

#include <cstddef>
#include <vector>

namespace qv {

class FieldHistogramView : public QWidget {
  Q_OBJECT
public:
  explicit FieldHistogramView(QWidget* parent = nullptr);
  // Empty counts: "no values" is drawn.
  void setHistogram(std::vector<std::size_t> counts, const QString& colormap);
  const std::vector<std::size_t>& counts() const { return counts_; }
  QSize sizeHint() const override { return {220, 90}; }

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  std::vector<std::size_t> counts_;
  QString colormap_;
};

} // namespace qv
