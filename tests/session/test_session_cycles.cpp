// SPDX-License-Identifier: BSD-3-Clause
// Tests of cycles (once, repeat, pingpong; closed loops) and of the editing
// helpers that keep a session's key frames in time order.
#include "SessionTestUtil.h"
#include "session/Session.h"
#include "session/SessionInterpolation.h"

#include <gtest/gtest.h>
#include <stdexcept>

using namespace qv;
using namespace sessiontest;

namespace {

Session keysAt(std::initializer_list<double> times) {
  Session s;
  int i = 0;
  for (double t : times) {
    addKeyframe(s, t, camera(axisAngle(Vec3(0, 1, 0), 0.3 * i++), Vec3(0.0), 5.0, Vec3(0.0)));
  }
  return s;
}

} // namespace

TEST(SessionCycles, DurationCountsTheClosingSegmentWhenClosed) {
  Session s = keysAt({1.0, 2.0, 5.0});
  EXPECT_DOUBLE_EQ(sessionDuration(s), 4.0);
  s.closed = true;
  EXPECT_DOUBLE_EQ(sessionDuration(s), 5.0); // default: the key frame spacing, 1 s
  s.keyframeSpacing = 0.5;
  EXPECT_DOUBLE_EQ(sessionDuration(s), 4.5);
  s.closingDuration = 2.0;
  EXPECT_DOUBLE_EQ(sessionDuration(s), 6.0);
}

TEST(SessionCycles, OnceClampsToTheSession) {
  Session s = keysAt({10.0, 12.0, 14.0}); // starts at 10: playback 0 is t = 10
  s.cycle = CycleMode::Once;
  EXPECT_DOUBLE_EQ(localTime(s, -3.0), 10.0);
  EXPECT_DOUBLE_EQ(localTime(s, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(localTime(s, 2.5), 12.5);
  EXPECT_DOUBLE_EQ(localTime(s, 4.0), 14.0);
  EXPECT_DOUBLE_EQ(localTime(s, 100.0), 14.0);
}

TEST(SessionCycles, RepeatWraps) {
  Session s = keysAt({0.0, 1.0, 4.0});
  s.cycle = CycleMode::Repeat;
  EXPECT_DOUBLE_EQ(localTime(s, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(localTime(s, 4.0), 0.0);
  EXPECT_DOUBLE_EQ(localTime(s, 9.0), 1.0);
  EXPECT_DOUBLE_EQ(localTime(s, -1.0), 3.0);
  for (double p = -20.0; p < 20.0; p += 0.37) {
    const double t = localTime(s, p);
    EXPECT_GE(t, 0.0);
    EXPECT_LT(t, 4.0);
  }
  s.closed = true; // the period now includes the closing segment
  EXPECT_DOUBLE_EQ(localTime(s, 4.5), 4.5);
  EXPECT_DOUBLE_EQ(localTime(s, 5.5), 0.5);
}

TEST(SessionCycles, PingPongGoesBackAndForth) {
  Session s = keysAt({2.0, 3.0, 6.0}); // duration 4
  s.cycle = CycleMode::PingPong;
  EXPECT_DOUBLE_EQ(localTime(s, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(localTime(s, 4.0), 6.0);
  EXPECT_DOUBLE_EQ(localTime(s, 5.0), 5.0);
  EXPECT_DOUBLE_EQ(localTime(s, 8.0), 2.0);
  EXPECT_DOUBLE_EQ(localTime(s, 9.0), 3.0);
  EXPECT_DOUBLE_EQ(localTime(s, -1.0), 3.0); // symmetric
  // Continuous: no jumps at the turning points.
  for (double p = 0.0; p < 17.0; p += 0.01) {
    EXPECT_LE(std::abs(localTime(s, p + 0.01) - localTime(s, p)), 0.01 + 1e-12) << p;
  }
}

TEST(SessionCycles, ZeroDurationAndBadTimesStayAtTheStart) {
  Session s = keysAt({3.0});
  for (CycleMode c : {CycleMode::Once, CycleMode::Repeat, CycleMode::PingPong}) {
    s.cycle = c;
    EXPECT_EQ(localTime(s, 7.0), 3.0);
    EXPECT_EQ(localTime(s, std::nan("")), 3.0);
  }
}

TEST(SessionCycles, RepeatOfAClosedLoopPlaysSmoothlyThroughTheWrap) {
  Session s = keysAt({0.0, 1.0, 2.0});
  s.closed = true;
  s.cycle = CycleMode::Repeat;
  const double d = sessionDuration(s);
  const auto at = [&s](double p) {
    return sampleCamera(s, localTime(s, p)).qRot;
  };
  // Just before and after a whole period: the same place, nearly.
  EXPECT_TRUE(sameRotation(at(d - 1e-7), at(d + 1e-7), 1e-6));
  EXPECT_TRUE(sameRotation(at(d), s.keyframes[0].camera.qRot, 1e-12));
}

TEST(SessionEdit, AddKeepsTheOrderAndEqualTimesGoLast) {
  Session s;
  const CameraState a = camera(quatIdentity(), Vec3(0.0), 1.0, Vec3(0.0));
  CameraState b = a, c = a;
  b.zEye = 2.0;
  c.zEye = 3.0;
  EXPECT_EQ(addKeyframe(s, 2.0, a), 0u);
  EXPECT_EQ(addKeyframe(s, 1.0, b), 0u);
  EXPECT_EQ(addKeyframe(s, 2.0, c), 2u); // after the existing 2.0: the jump's target
  EXPECT_EQ(s.keyframes[0].camera, b);
  EXPECT_EQ(s.keyframes[2].camera, c);
  EXPECT_EQ(s.keyframes[1].interpolation, Interpolation::Smooth);
  EXPECT_EQ(s.keyframes[1].ease, Ease::None);
  EXPECT_THROW(addKeyframe(s, std::nan(""), a), std::invalid_argument);
  EXPECT_NO_THROW(validateSession(s));
}

TEST(SessionEdit, RemoveAndMove) {
  Session s = keysAt({0.0, 1.0, 2.0, 3.0});
  const Keyframe second = s.keyframes[1];
  EXPECT_EQ(moveKeyframe(s, 1, 2.5), 2u);
  EXPECT_EQ(s.keyframes[2].camera, second.camera);
  EXPECT_DOUBLE_EQ(s.keyframes[2].time, 2.5);
  EXPECT_EQ(moveKeyframe(s, 2, -1.0), 0u);
  EXPECT_DOUBLE_EQ(s.keyframes[0].time, -1.0);
  removeKeyframe(s, 0);
  ASSERT_EQ(s.keyframes.size(), 3u);
  EXPECT_DOUBLE_EQ(s.keyframes[0].time, 0.0);
  EXPECT_THROW(removeKeyframe(s, 3), std::out_of_range);
  EXPECT_THROW(moveKeyframe(s, 7, 1.0), std::out_of_range);
  EXPECT_THROW(moveKeyframe(s, 0, INFINITY), std::invalid_argument);
  EXPECT_EQ(s.keyframes.size(), 3u); // a refused move changes nothing
  EXPECT_NO_THROW(validateSession(s));
}

TEST(SessionEdit, NextKeyframeTimeIsLastPlusSpacing) {
  Session s;
  EXPECT_EQ(nextKeyframeTime(s), 0.0);
  s.keyframeSpacing = 0.75;
  addKeyframe(s, nextKeyframeTime(s), CameraState{});
  addKeyframe(s, nextKeyframeTime(s), CameraState{});
  EXPECT_DOUBLE_EQ(s.keyframes[1].time, 0.75);
  EXPECT_DOUBLE_EQ(nextKeyframeTime(s), 1.5);
}

TEST(SessionEdit, ValidateNamesTheProblem) {
  Session s = keysAt({0.0, 1.0});
  s.keyframes[1].time = -1.0;
  try {
    validateSession(s);
    FAIL() << "accepted unsorted key frames";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("keyframes[1]"), std::string::npos) << e.what();
  }
  s = keysAt({0.0});
  s.keyframeSpacing = 0.0;
  EXPECT_THROW(validateSession(s), std::invalid_argument);
  s = keysAt({0.0});
  s.keyframes[0].camera.zEye = -1.0;
  EXPECT_THROW(validateSession(s), std::invalid_argument);
}

TEST(SessionEdit, EnumNamesRoundTrip) {
  for (Interpolation i : {Interpolation::Constant, Interpolation::Linear, Interpolation::Smooth}) {
    EXPECT_EQ(interpolationFromName(interpolationName(i)), i);
  }
  for (Ease e : {Ease::None, Ease::In, Ease::Out, Ease::InOut}) {
    EXPECT_EQ(easeFromName(easeName(e)), e);
  }
  for (CycleMode c : {CycleMode::Once, CycleMode::Repeat, CycleMode::PingPong}) {
    EXPECT_EQ(cycleModeFromName(cycleModeName(c)), c);
  }
  EXPECT_FALSE(interpolationFromName("cubic"));
  EXPECT_FALSE(easeFromName("In"));
}
