// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A dock's controls inside a scroll area, so the dock can be narrower and
// lower than its controls: in a small window the view keeps its half and a
// dock scrolls instead of squeezing the view or cutting its controls off
// (issue 27: at 700x500 the docks kept their width and the view was a strip
// of 110 px).
#include <QFrame>
#include <QScrollArea>

namespace qv {

inline QScrollArea* scrollable(QWidget* content) {
  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  return scroll;
}

} // namespace qv
