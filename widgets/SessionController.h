// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The session being built and played in the window: key frames, the timeline
// cursor, clock-driven playback (right speed whatever the frame rate) and
// continuous recording. Applies samples to a view through SessionPlayback.
#include "session/Session.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <optional>

namespace qv {

class RenderView;
class SceneDocument;

class SessionController : public QObject {
  Q_OBJECT
public:
  SessionController(SceneDocument* document, QObject* parent = nullptr);

  Session& session() { return session_; }
  const Session& session() const { return session_; }
  void setSession(Session s);
  void setView(RenderView* view) { view_ = view; }

  // The cursor: where k adds a key frame and where playback starts. It runs
  // past the session's end while looping and after k (see shownTime()).
  double time() const { return time_; }
  // The session time on screen, in [0, duration()], for the timeline.
  double shownTime() const;
  double duration() const;
  bool playing() const { return timer_.isActive(); }
  bool recording() const { return recording_; }
  bool modified() const { return modified_; }
  void setModified(bool m);
  double speed() const { return speed_; }

  // Edits (each marks the session modified and emits changed()).
  int addKeyframeAtCursor(); // the view's state at the cursor; cursor moves on by the spacing
  void removeKeyframe(int index);
  void retime(int index, double time);
  void setInterpolation(int index, Interpolation mode);
  void setEase(int index, Ease ease);
  void setCycle(CycleMode mode);
  void setClosed(bool closed);
  void addBookmark(const std::string& name);
  void goToBookmark(const std::string& name);

  // The timeline.
  void seek(double time); // shows the session at `time`
  void jumpTo(int index);
  void play();
  void pause();
  void stop();
  void setSpeed(double speed);
  void setRecording(bool on);
  void onCameraChanged(); // while recording: a key frame now and then

signals:
  void changed(); // key frames or settings
  void timeChanged(double time);
  void playingChanged(bool playing);
  void recordingChanged(bool recording);

private:
  void tick();
  void edited();

  SceneDocument* document_;
  RenderView* view_ = nullptr;
  Session session_;
  double time_ = 0.0;
  double speed_ = 1.0;
  bool recording_ = false;
  bool cursorParked_ = false; // after K: past the end, waiting for the next one
  bool applying_ = false;
  bool modified_ = false;
  QTimer timer_;
  QElapsedTimer clock_;
  double playStart_ = 0.0;
  QElapsedTimer recordClock_;
  qint64 lastRecordMs_ = -1000;
  std::optional<Keyframe>
      recordStart_; // the view when Record was pressed, kept at the first motion
};

} // namespace qv
