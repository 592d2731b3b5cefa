// SPDX-License-Identifier: BSD-3-Clause
// Section planes and measurements as values (issue 18): the plane math, its
// interpolation between key frames, and their place in the session file.
#include "inspect/SectionPlane.h"
#include "math/Quaternion.h"
#include "math/Transforms.h"
#include "session/SessionInterpolation.h"
#include "session/SessionJson.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

using namespace qv;

TEST(SectionPlane, RefusesZeroAndNonFiniteNormals) {
  EXPECT_EQ(sectionPlaneProblem(Vec3(0.0), Vec3(0.0)), "the normal is zero");
  EXPECT_NE(sectionPlaneProblem(Vec3(0.0), Vec3(NAN, 0, 1)), "");
  EXPECT_NE(sectionPlaneProblem(Vec3(INFINITY, 0, 0), Vec3(0, 0, 1)), "");
  EXPECT_THROW(makeSectionPlane(Vec3(0.0), Vec3(0.0)), std::invalid_argument);
  const SectionPlane p = makeSectionPlane(Vec3(1, 2, 3), Vec3(0, 0, 2));
  EXPECT_EQ(p.normal, Vec3(0, 0, 1));
  EXPECT_TRUE(p.enabled);
  EXPECT_DOUBLE_EQ(signedDistance(p, Vec3(0, 0, 5)), 2.0);
  EXPECT_EQ(flipped(p).normal, Vec3(0, 0, -1));
}

TEST(SectionPlane, InObjectSpaceKeepsTheSameWorldPoints) {
  const SectionPlane world = makeSectionPlane(Vec3(0.3, -0.2, 0.5), Vec3(1, 2, -0.5));
  const Mat4 m =
      compose(translation(Vec3(1, -2, 0.5)), compose(rotationY(0.8), scaling(Vec3(2.0, 0.5, 1.5))));
  const SectionPlane local = planeInObjectSpace(world, m);
  for (const Vec3 y : {Vec3(0.1, 0.2, 0.3), Vec3(-1, 2, 0.5), Vec3(3, -1, -2)}) {
    const double dw = signedDistance(world, transformPoint(m, y));
    const double dl = signedDistance(local, y);
    EXPECT_EQ(dw > 0, dl > 0); // the same side, though not the same distance (scale)
  }
  EXPECT_NEAR(signedDistance(world, transformPoint(m, local.origin)), 0.0, 1e-12);
}

TEST(SectionPlane, FrameRoundTripsAndInterpolationSlerpsTheNormal) {
  const SectionPlane a = makeSectionPlane(Vec3(0, 0, 0), Vec3(1, 0, 0));
  const SectionPlane b = makeSectionPlane(Vec3(2, 0, 0), Vec3(0, 1, 0));
  const SectionPlane back = planeFromFrame(planeFrame(b), true);
  EXPECT_NEAR(glm::length(back.normal - b.normal), 0.0, 1e-15);
  const SectionPlane mid = interpolatePlane(a, b, 0.5);
  EXPECT_NEAR(glm::length(mid.normal - glm::normalize(Vec3(1, 1, 0))), 0.0, 1e-12);
  EXPECT_EQ(mid.origin, Vec3(1, 0, 0));
  EXPECT_EQ(interpolatePlane(a, b, 1.0), b);
  // Opposite normals (9.4) turn through a perpendicular axis: unit all the way.
  const SectionPlane c = makeSectionPlane(Vec3(0.0), Vec3(-1, 0, 0));
  for (double u : {0.25, 0.5, 0.75}) {
    const SectionPlane p = interpolatePlane(a, c, u);
    EXPECT_NEAR(glm::length(p.normal), 1.0, 1e-12);
    EXPECT_NEAR(std::acos(glm::dot(p.normal, a.normal)), u * kPi, 1e-9);
  }
}

TEST(SectionPlane, SessionSamplesKeyedPlanesAndTurnsUnkeyedOnesOff) {
  Session s;
  Keyframe k0, k1, k2;
  k0.time = 0;
  k1.time = 1;
  k2.time = 2;
  k0.interpolation = k1.interpolation = Interpolation::Linear;
  k0.clip = makeSectionPlane(Vec3(-1, 0, 0), Vec3(1, 0, 0));
  k1.clip = makeSectionPlane(Vec3(1, 0, 0), Vec3(1, 0, 0));
  s.keyframes = {k0, k1, k2};
  EXPECT_NEAR(sample(s, 0.5).clip->origin.x, 0.0, 1e-12);
  EXPECT_TRUE(sample(s, 1.5).clip->enabled);  // held from k1 until k2
  EXPECT_FALSE(sample(s, 2.0).clip->enabled); // k2 keys none: off there
  Session none;
  none.keyframes = {Keyframe{}};
  EXPECT_FALSE(sample(none, 0.0).clip.has_value()); // a session without planes leaves it alone
}

TEST(SectionPlane, PlanesAndMeasurementsRoundTripThroughTheFileByteForByte) {
  Session s;
  Keyframe k;
  k.clip = makeSectionPlane(Vec3(0.1, 0.2, 0.3), Vec3(0.3, -0.7, 0.2));
  s.keyframes = {k};
  Measurement m;
  m.name = "m1";
  m.a = {1, Vec3(0.1, 0.2, 0.3)};
  m.b = {1, Vec3(-0.4, 1.0 / 3.0, 2.0)};
  s.meshes = {{"bunny", "bunny.ply"}};
  s.meshes[0].id = 1; // the ends' object
  m.distance = 1.2345678901234567;
  s.measurements = {m};
  const std::string text = sessionToJson(s);
  const Session back = sessionFromJson(text, "test");
  EXPECT_EQ(back, s);
  EXPECT_EQ(sessionToJson(back), text);
  // Bad input names the field.
  auto refused = [](const std::string& json) {
    try {
      sessionFromJson(json, "bad.json");
    } catch (const SessionError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string zero = text;
  const std::size_t at = zero.find("\"normal\": [");
  zero.replace(at, zero.find(']', at) - at + 1, "\"normal\": [0, 0, 0]");
  EXPECT_NE(refused(zero).find("keyframes[0].clip: the normal is zero"), std::string::npos)
      << refused(zero);
  Session twice = s;
  twice.measurements.push_back(m);
  EXPECT_THROW(sessionToJson(twice), SessionError); // two measurements named m1
}
