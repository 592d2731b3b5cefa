// SPDX-License-Identifier: BSD-3-Clause
// Time series in the window (issue 31): the data time bar in the Session
// strip scrubs the series, the status bar says the time, Play plays data
// time alone; and a journey by real X input (xdotool): open a .pvd, scrub
// it, key frames at two data times, play them. Screenshots are kept under
// build/tests/journey/series-*.png.
#include "BatchHarness.h"
#include "ColorDock.h"
#include "DataTimeBar.h"
#include "FileReload.h"
#include "JourneyUtil.h"
#include "SeriesFixture.h"
#include "SessionController.h"
#include "SessionDock.h"
#include "WindowStatusBar.h"

#include <vtkPolyData.h>

#include <QFileDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolButton>
#include <QUndoStack>

#include <set>

using namespace qvtest;

namespace {

// run.pvd: steps 0..3 at times 0..3, a sheet of resolution k + 2 whose
// "temp" is the time, written by VTK's writer (tests/series/SeriesFixture.h).
std::string writeRun(const TempDir& dir) {
  const std::vector<double> times = {0.0, 1.0, 2.0, 3.0};
  std::vector<std::string> names;
  for (const std::string& f : writeNumbered(dir.path().string(), times)) {
    names.push_back(std::filesystem::path(f).filename().string());
  }
  writeFile(dir.file("run.pvd"), pvdText(names, times));
  return dir.file("run.pvd");
}

std::size_t shownStep(TestWindow& w) {
  return w.document.scene().at(0).series->shown;
}

void colourByTemp(TestWindow& w) {
  qv::Coloring c;
  c.array = "temp";
  c.range = std::array<double, 2>{0.0, 3.0};
  ASSERT_TRUE(w.document.setColoring(0, c).isEmpty());
}

} // namespace

TEST(DataTimeWindow, TheBarScrubsTheSeriesAndTheStatusBarSaysTheTime) {
  TempDir dir;
  const std::string run = writeRun(dir);
  TestWindow w;
  qv::DataTimeBar* bar = w.window.dataTimeBar();
  EXPECT_FALSE(bar->isVisibleTo(&w.window)) << "no series yet: no time bar";
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(run)}).isEmpty());
  ASSERT_EQ(w.document.scene().size(), 1u);
  EXPECT_EQ(w.document.scene().at(0).name, "run");
  EXPECT_TRUE(bar->isVisibleTo(&w.window));
  EXPECT_EQ(bar->slider()->maximum(), 3);
  colourByTemp(w);
  const QImage first = viewImage(w.window.activeView());

  bar->stepBox()->setValue(2);
  ASSERT_TRUE(waitFor([&] { return shownStep(w) == 2; }));
  EXPECT_EQ(w.document.scene().at(0).polyData->GetNumberOfPoints(), 25) << "step 2's sheet";
  EXPECT_EQ(bar->slider()->value(), 2);
  w.window.activeView()->render();
  EXPECT_GT(differingPixels(first, viewImage(w.window.activeView())), 1000)
      << "step 2 is drawn in its own colour";
  ASSERT_TRUE(
      waitFor([&] { return !w.window.findChild<qv::WindowStatusBar*>()->dataTime().isEmpty(); }));
  EXPECT_EQ(w.window.findChild<qv::WindowStatusBar*>()->dataTime(),
            QStringLiteral("t = 2 (step 2 of 0..3)"));

  // Play: every step in turn, wrapping round.
  std::set<std::size_t> seen;
  QSignalSpy times(&w.document, &qv::SceneDocument::dataTimeChanged);
  bar->playButton()->setChecked(true);
  ASSERT_TRUE(waitFor([&] {
    seen.insert(shownStep(w));
    return seen.size() == 4 && shownStep(w) == 2;
  }));
  bar->playButton()->setChecked(false);
  EXPECT_GE(times.count(), 4);

  // Undo the colouring, then the Open: no series, no bar.
  w.document.undoStack()->undo();
  EXPECT_TRUE(bar->isVisibleTo(&w.window));
  w.document.undoStack()->undo();
  EXPECT_EQ(w.document.scene().size(), 0u);
  EXPECT_FALSE(bar->isVisibleTo(&w.window));
}

TEST(WindowJourneyTimeSeries, OpenScrubKeyTwoDataTimesAndPlay) {
  REQUIRE_XDOTOOL();
  TempDir dir;
  const std::string run = writeRun(dir);
  TestWindow w(1100, 800);
  ASSERT_TRUE(XDo::focus(&w.window));
  QSignalSpy loaded(&w.window, &qv::MainWindow::loadFinished);
  ASSERT_TRUE(XDo::key(QStringLiteral("ctrl+o")));
  ASSERT_TRUE(waitFor([&] { return visibleDialog<QFileDialog>() != nullptr; }, 5000));
  ASSERT_TRUE(XDo::type(QString::fromStdString(run)));
  ASSERT_TRUE(XDo::key(QStringLiteral("Return")));
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(10000));
  ASSERT_EQ(w.document.scene().size(), 1u);
  ASSERT_TRUE(w.document.scene().at(0).series);
  colourByTemp(w);
  qv::DataTimeBar* bar = w.window.dataTimeBar();
  ASSERT_TRUE(waitFor([&] { return bar->isVisible(); }));
  shot(w.window, "series-1-opened");

  // Scrub: drag the slider's handle to the far end.
  QSlider* s = bar->slider();
  ASSERT_TRUE(XDo::drag(s, QPoint(4, s->height() / 2), QPoint(s->width() - 2, s->height() / 2)));
  ASSERT_TRUE(waitFor([&] { return shownStep(w) == 3; })) << "shown " << shownStep(w);
  shot(w.window, "series-2-scrubbed-to-3");

  // Key frames at two data times: 'k' over the view at step 3, then at step 0.
  QWidget* view = w.window.activeView();
  ASSERT_TRUE(XDo::moveTo(view, view->rect().center()));
  ASSERT_TRUE(XDo::key(QStringLiteral("k")));
  ASSERT_TRUE(XDo::click(s, QPoint(3, s->height() / 2)));
  ASSERT_TRUE(waitFor([&] { return shownStep(w) == 0; })) << "shown " << shownStep(w);
  ASSERT_TRUE(XDo::moveTo(view, view->rect().center()));
  ASSERT_TRUE(XDo::key(QStringLiteral("k")));
  const qv::Session& session = w.window.session()->session();
  ASSERT_EQ(session.keyframes.size(), 2u);
  EXPECT_EQ(session.keyframes[0].dataTime, 3.0);
  EXPECT_EQ(session.keyframes[1].dataTime, 0.0);
  shot(w.window, "series-3-two-keys");

  // Play the session: the data time runs from 3 back to 0 with the camera.
  std::set<std::size_t> seen;
  QPushButton* play = nullptr;
  for (QPushButton* b : w.window.sessionDock()->findChildren<QPushButton*>()) {
    play = b->text() == QStringLiteral("Play") ? b : play;
  }
  ASSERT_NE(play, nullptr);
  ASSERT_TRUE(XDo::clickCentre(play));
  ASSERT_TRUE(waitFor(
      [&] {
        seen.insert(shownStep(w));
        return !w.window.session()->playing();
      },
      15000));
  EXPECT_TRUE(seen.count(1) != 0 || seen.count(2) != 0)
      << "the steps between the key frames' times were shown";
  EXPECT_EQ(shownStep(w), 0u) << "the session ends at its last key frame's data time";
  shot(w.window, "series-4-played");
}

TEST(DataTimeWindow, WatchingShowsTheStepsASimulationGoesOnWriting) {
  TempDir dir;
  const std::string run = writeRun(dir);
  TestWindow w;
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(run)}).isEmpty());
  w.window.fileReload()->setWatching(true);
  EXPECT_TRUE(w.action("actionWatchFiles")->isChecked());
  EXPECT_TRUE(w.window.fileReload()->watchedFiles().contains(QString::fromStdString(run)));
  qv::DataTimeBar* bar = w.window.dataTimeBar();
  bar->stepBox()->setValue(3);
  ASSERT_TRUE(waitFor([&] { return shownStep(w) == 3; }));
  // The simulation writes step 4 and rewrites its .pvd.
  const std::vector<double> times = {0.0, 1.0, 2.0, 3.0, 4.0};
  std::vector<std::string> names;
  for (const std::string& f : writeNumbered(dir.path().string(), times)) {
    names.push_back(std::filesystem::path(f).filename().string());
  }
  writeFile(dir.file("run.pvd.tmp"), pvdText(names, times));
  std::filesystem::rename(dir.file("run.pvd.tmp"), run); // as a careful writer replaces it
  ASSERT_TRUE(waitFor([&] { return bar->slider()->maximum() == 4; }))
      << "the new step did not appear";
  EXPECT_EQ(shownStep(w), 3u) << "the step shown stays";
  EXPECT_EQ(w.document.scene().size(), 1u);
  // F5 reads every file again too.
  std::filesystem::remove(dir.file("run_0004.vtp"));
  w.action("actionReload")->trigger();
  EXPECT_EQ(w.document.scene().at(0).series->listing.usableSteps(), 4u) << "step 4 is missing now";
}

TEST(DataTimeWindow, TheColourRangeOverAllStepsComesFromTheBackground) {
  TempDir dir;
  const std::string run = writeRun(dir);
  TestWindow w;
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(run)}).isEmpty());
  qv::Coloring c;
  c.array = "temp";
  ASSERT_TRUE(w.document.setColoring(0, c).isEmpty());
  w.window.colorDock()->show();
  w.window.colorDock()->raise();
  w.window.colorDock()->setObject(0);
  QPushButton* all = w.window.colorDock()->allStepsButton();
  ASSERT_TRUE(all->isVisibleTo(w.window.colorDock())) << "offered for a series";
  all->click();
  ASSERT_TRUE(waitFor([&] { return w.document.scene().at(0).coloring.range.has_value(); }));
  EXPECT_EQ(*w.document.scene().at(0).coloring.range, (std::array<double, 2>{0.0, 3.0}));
  w.document.undoStack()->undo();
  EXPECT_FALSE(w.document.scene().at(0).coloring.range) << "one undo step";
}

TEST(DataTimeWindow, OneNumberedFileOpenedAloneOffersItsSeries) {
  TempDir dir;
  writeRun(dir);
  TestWindow w;
  ASSERT_TRUE(w.window.openFilesNow({QString::fromStdString(dir.file("run_0001.vtp"))}).isEmpty());
  EXPECT_FALSE(w.document.scene().at(0).series) << "one file opens as itself, as in f3d";
  const QString shown = w.window.statusBar()->currentMessage() + w.window.statusBar()->toolTip();
  EXPECT_NE(shown.indexOf(QStringLiteral("run_0001.vtp is file 2 of 4 numbered files")), -1)
      << shown.toStdString();
  EXPECT_NE(shown.indexOf(QStringLiteral("Open Time Series")), -1);
}
