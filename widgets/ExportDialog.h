// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The settings of Export Frames / Export Video: frames per second and the
// image size. Sizes are even (video encoders reject odd ones) and start at
// the active view's size rounded down to even.
#include <QDialog>

class QDoubleSpinBox;
class QSpinBox;

namespace qv {

class ExportDialog : public QDialog {
  Q_OBJECT
public:
  ExportDialog(const QString& title, double fps, int width, int height, QWidget* parent = nullptr);

  double fps() const;
  int imageWidth() const;
  int imageHeight() const;

  // The nearest even size not above n (at least 2).
  static int evenSize(int n);

  void accept() override;

private:
  QDoubleSpinBox* fps_;
  QSpinBox* width_;
  QSpinBox* height_;
};

} // namespace qv
