// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The histogram in the Colour dock: one bar per bin of the colour scale,
// each painted in the colormap's colour there, so the dock shows at a glance
// how much of the surface takes which colour. A log count axis (a few
// outliers stay visible beside a peak) with ticks at powers of ten, and a
// value axis with the colour bar's ticks (fields/ScaleTicks.h).
#include "fields/ColorScale.h"
#include "fields/Colormap.h"

#include <QWidget>

#include <cstddef>
#include <vector>

namespace qv {

class FieldHistogramView : public QWidget {
  Q_OBJECT
public:
  explicit FieldHistogramView(QWidget* parent = nullptr);
  // Empty counts: "no values" is drawn. The scale is what the bins span.
  void setHistogram(std::vector<std::size_t> counts, const QString& colormap,
                    const ColorScale& scale = {});
  const std::vector<std::size_t>& counts() const { return counts_; }
  // The axes' labels as drawn: counts bottom to top, values left to right.
  QStringList countLabels() const;
  QStringList valueLabels() const;
  QSize sizeHint() const override { return {220, 120}; }

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  std::vector<std::size_t> counts_;
  QString colormap_;
  ColorScale scale_;
};

} // namespace qv
