// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the xdotool journeys share: screenshots kept under build/tests/journey/
// to look at, a view's picture, and menus opened by clicking them.
#include "GuiTestUtil.h"
#include "RenderView.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QImage>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>

#include <filesystem>
#include <string>

#define REQUIRE_XDOTOOL()                                                                          \
  do {                                                                                             \
    if (!XDo::available()) {                                                                       \
      if (std::getenv("QUATVIEW_REQUIRE_DISPLAY")) {                                               \
        FAIL() << "xdotool is missing (./dev.sh installs it)";                                     \
      }                                                                                            \
      GTEST_SKIP() << "xdotool is not installed";                                                  \
    }                                                                                              \
  } while (0)

namespace qvtest {

inline std::string journeyDir() {
  const std::string d = std::string(QUATVIEW_BINARY_DIR) + "/tests/journey";
  std::filesystem::create_directories(d);
  return d;
}

// Saves the whole window (render views included) and returns it.
inline QImage shot(QWidget& window, const std::string& name) {
  QTest::qWait(150);
  const QImage img = window.grab().toImage().convertToFormat(QImage::Format_RGB888);
  img.save(QString::fromStdString(journeyDir() + "/" + name + ".png"));
  return img;
}

inline QImage viewImage(qv::RenderView* v) {
  v->render();
  return v->vtkWidget()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
}

inline int differingPixels(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) {
    return a.width() * a.height();
  }
  int n = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      n += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
    }
  }
  return n;
}

// Clicks a menu bar entry, then an item of the menu (and of a submenu).
inline void clickMenu(QMainWindow& window, const QString& menuTitle, const QStringList& path) {
  QMenuBar* bar = window.menuBar();
  QMenu* menu = nullptr;
  for (QAction* a : bar->actions()) {
    if (a->text().remove(QLatin1Char('&')) == menuTitle) {
      ASSERT_TRUE(XDo::click(bar, bar->actionGeometry(a).center()));
      menu = a->menu();
    }
  }
  ASSERT_NE(menu, nullptr) << menuTitle.toStdString();
  for (const QString& item : path) {
    ASSERT_TRUE(waitFor([&] { return menu->isVisible(); }, 3000))
        << "menu did not open before " << item.toStdString();
    QAction* found = nullptr;
    for (QAction* a : menu->actions()) {
      if (a->text().remove(QLatin1Char('&')).section(QLatin1Char('\t'), 0, 0) == item) {
        found = a;
      }
    }
    QStringList seen;
    for (QAction* a : menu->actions()) {
      seen << a->text();
    }
    ASSERT_NE(found, nullptr) << item.toStdString() << " not in " << seen.join(", ").toStdString();
    ASSERT_TRUE(XDo::click(menu, menu->actionGeometry(found).center()));
    menu = found->menu(); // a submenu opens on the click
  }
}

} // namespace qvtest
