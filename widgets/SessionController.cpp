// SPDX-License-Identifier: BSD-3-Clause
#include "SessionController.h"

#include "RenderView.h"
#include "SceneDocument.h"
#include "SessionPlayback.h"
#include "ViewController.h"
#include "session/SessionInterpolation.h"
#include "vtkQuatviewTrackballStyle.h"

#include <algorithm>
#include <cmath>

namespace qv {
namespace {
constexpr int kTickMs = 16;            // ~60 Hz redraws while playing
constexpr qint64 kRecordEveryMs = 250; // continuous recording: 4 key frames a second
} // namespace

SessionController::SessionController(SceneDocument* document, QObject* parent)
    : QObject(parent), document_(document) {
  timer_.setInterval(kTickMs);
  connect(&timer_, &QTimer::timeout, this, &SessionController::tick);
}

void SessionController::setSession(Session s) {
  stop();
  session_ = std::move(s);
  time_ = 0.0;
  modified_ = false;
  emit changed();
  if (!session_.keyframes.empty()) {
    seek(0.0);
  }
}

double SessionController::duration() const {
  return session_.keyframes.empty() ? 0.0 : sessionDuration(session_);
}

void SessionController::setModified(bool m) {
  modified_ = m;
}

void SessionController::edited() {
  modified_ = true;
  emit changed();
}

int SessionController::addKeyframeAtCursor() {
  if (!view_) {
    return -1;
  }
  // At the cursor, which then moves on by the spacing, so repeated K presses
  // lay out an evenly timed session. A key frame already at the cursor is
  // replaced rather than doubled.
  const double t = time_;
  Keyframe k = captureKeyframe(t, view_->controller(), document_->scene());
  std::size_t index = 0;
  auto same = std::find_if(session_.keyframes.begin(), session_.keyframes.end(),
                           [t](const Keyframe& e) { return e.time == t; });
  if (same != session_.keyframes.end()) {
    k.interpolation = same->interpolation;
    k.ease = same->ease;
    *same = k;
    index = static_cast<std::size_t>(same - session_.keyframes.begin());
  } else {
    index = qv::addKeyframe(session_, std::move(k));
  }
  time_ = t + session_.keyframeSpacing;
  cursorParked_ = true; // waits past the end for the next K
  edited();
  emit timeChanged(time_);
  return static_cast<int>(index);
}

void SessionController::removeKeyframe(int index) {
  if (index >= 0 && index < static_cast<int>(session_.keyframes.size())) {
    qv::removeKeyframe(session_, static_cast<std::size_t>(index));
    edited();
  }
}

void SessionController::retime(int index, double time) {
  if (index >= 0 && index < static_cast<int>(session_.keyframes.size()) && time >= 0.0) {
    moveKeyframe(session_, static_cast<std::size_t>(index), time);
    edited();
  }
}

void SessionController::setInterpolation(int index, Interpolation mode) {
  if (index >= 0 && index < static_cast<int>(session_.keyframes.size())) {
    session_.keyframes[static_cast<std::size_t>(index)].interpolation = mode;
    edited();
  }
}

void SessionController::setEase(int index, Ease ease) {
  if (index >= 0 && index < static_cast<int>(session_.keyframes.size())) {
    session_.keyframes[static_cast<std::size_t>(index)].ease = ease;
    edited();
  }
}

void SessionController::setCycle(CycleMode mode) {
  session_.cycle = mode;
  edited();
}

void SessionController::setClosed(bool closed) {
  session_.closed = closed;
  edited();
}

void SessionController::addBookmark(const std::string& name) {
  if (view_ && !name.empty()) {
    session_.bookmarks[name] = view_->controller().style()->GetCameraState();
    edited();
  }
}

void SessionController::goToBookmark(const std::string& name) {
  const auto it = session_.bookmarks.find(name);
  if (view_ && it != session_.bookmarks.end()) {
    view_->controller().style()->SetCameraState(it->second);
  }
}

double SessionController::shownTime() const {
  const double d = duration();
  if (session_.keyframes.empty()) {
    return 0.0;
  }
  if (cursorParked_) {
    return d; // the view shows the last key frame; the cursor waits past it
  }
  // Playback time runs on while looping; the session shows this moment.
  return std::clamp(localTime(session_, time_) - session_.keyframes.front().time, 0.0, d);
}

void SessionController::seek(double time) {
  time_ = std::max(0.0, time);
  cursorParked_ = false;
  if (view_ && !session_.keyframes.empty()) {
    applying_ = true; // our own camera changes are not recorded
    const SessionSample now = sample(session_, localTime(session_, time_));
    {
      // The other views and docks follow what the session moved, once a frame.
      const SceneDocument::Batch batch(document_);
      // Steps still loading come when loaded: playback never waits.
      applySessionSample(now, view_->controller(), document_->scene(), false);
    }
    applying_ = false;
  }
  emit timeChanged(time_);
}

void SessionController::jumpTo(int index) {
  if (index >= 0 && index < static_cast<int>(session_.keyframes.size())) {
    seek(session_.keyframes[static_cast<std::size_t>(index)].time);
  }
}

void SessionController::play() {
  if (session_.keyframes.empty()) {
    return;
  }
  // From the start after the end of a Once session, and after K parked the
  // cursor past the end (in Repeat that cursor would wrap to mid-session).
  if (cursorParked_ || (session_.cycle == CycleMode::Once && time_ >= duration())) {
    time_ = 0.0;
  }
  cursorParked_ = false;
  playStart_ = time_;
  clock_.start();
  timer_.start();
  emit playingChanged(true);
}

void SessionController::pause() {
  if (timer_.isActive() && !session_.keyframes.empty()) {
    // The cursor stays where the picture is: within the session, not at a
    // playback time that looped past its end (a K now lands there).
    time_ = localTime(session_, time_) - session_.keyframes.front().time;
  }
  timer_.stop();
  emit playingChanged(false);
}

void SessionController::stop() {
  timer_.stop();
  emit playingChanged(false);
  if (!session_.keyframes.empty()) {
    seek(0.0);
  }
}

void SessionController::setSpeed(double speed) {
  if (speed > 0.0) {
    // Keep the time shown now; the clock restarts from here.
    playStart_ = time_;
    clock_.restart();
    speed_ = speed;
  }
}

void SessionController::tick() {
  // Driven by the clock, not the frame count: a slow frame skips ahead.
  const double t = playStart_ + speed_ * static_cast<double>(clock_.elapsed()) / 1000.0;
  if (session_.cycle == CycleMode::Once && t >= duration()) {
    seek(duration());
    pause();
    return;
  }
  seek(t);
}

void SessionController::setRecording(bool on) {
  if (on == recording_) {
    return;
  }
  recording_ = on;
  emit recordingChanged(on);
  if (on) {
    time_ = session_.keyframes.empty() ? 0.0 : nextKeyframeTime(session_);
    playStart_ = time_;
    // The view as it is now starts the take, at the cursor (0 in a new
    // session). It is kept once the camera first moves, and the take's clock
    // starts then: the seconds before the first motion are no still.
    if (view_) {
      recordStart_ = captureKeyframe(time_, view_->controller(), document_->scene());
    }
  } else {
    recordStart_.reset();
  }
}

void SessionController::onCameraChanged() {
  if (!recording_ || applying_ || !view_) {
    return;
  }
  if (recordStart_) {
    qv::addKeyframe(session_, std::move(*recordStart_));
    recordStart_.reset();
    recordClock_.start();
    lastRecordMs_ = 0;
    edited();
    emit timeChanged(time_);
    return;
  }
  const qint64 now = recordClock_.elapsed();
  if (now - lastRecordMs_ < kRecordEveryMs) {
    return;
  }
  lastRecordMs_ = now;
  // Key frames at the real time of the motion, so replay has its pace.
  const double t = playStart_ + static_cast<double>(now) / 1000.0;
  qv::addKeyframe(session_, captureKeyframe(t, view_->controller(), document_->scene()));
  time_ = t;
  edited();
  emit timeChanged(time_);
}

} // namespace qv
