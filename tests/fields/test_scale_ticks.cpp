// SPDX-License-Identifier: BSD-3-Clause
// Where a colour scale is labelled (fields/ScaleTicks.h): the colour bar's
// and the histogram's ticks and their words (issue 27).
#include "fields/ScaleTicks.h"

#include <cmath>
#include <gtest/gtest.h>

namespace {

qv::ColorScale scale(double lo, double hi, bool log = false) {
  qv::ColorScale s;
  s.min = lo;
  s.max = hi;
  s.log = log;
  s.valid = true;
  return s;
}

std::vector<std::string> labelsOf(const std::vector<qv::ScaleTick>& ticks) {
  std::vector<std::string> out;
  for (const auto& t : ticks) {
    out.push_back(t.label);
  }
  return out;
}

} // namespace

TEST(ScaleTicks, ALinearScaleIsLabelledAtOneTwoFiveStepsWithNoBarePoint) {
  const auto ticks = qv::scaleTicks(scale(-120.0, 230.0), 7);
  EXPECT_EQ(labelsOf(ticks),
            (std::vector<std::string>{"-100", "-50", "0", "50", "100", "150", "200"}));
  for (const auto& t : ticks) {
    EXPECT_NEAR(t.position, (t.value + 120.0) / 350.0, 1e-12);
  }
  const auto fine = qv::scaleTicks(scale(0.0, 1.0), 5);
  EXPECT_EQ(labelsOf(fine), (std::vector<std::string>{"0", "0.25", "0.5", "0.75", "1"}));
}

TEST(ScaleTicks, ALogScaleIsLabelledAtDecadesInTheirLogPlaces) {
  // The range: an automatic 0.00176 .. 5 on a log scale.
  const auto ticks = qv::scaleTicks(scale(0.00176, 5.0, true), 7);
  EXPECT_EQ(labelsOf(ticks), (std::vector<std::string>{"0.01", "0.1", "1"}));
  const double span = std::log10(5.0) - std::log10(0.00176);
  for (const auto& t : ticks) {
    EXPECT_NEAR(t.position, (std::log10(t.value) - std::log10(0.00176)) / span, 1e-12)
        << t.label << " is not at its place on a log axis";
  }
  // Linear placement would put 0.1 at 2 % of the bar; a log bar at 57 %.
  EXPECT_GT(ticks[1].position, 0.5);
}

TEST(ScaleTicks, AFewDecadesGetOneTwoFiveAndManyAreThinned) {
  EXPECT_EQ(labelsOf(qv::scaleTicks(scale(1.0, 100.0, true), 7)),
            (std::vector<std::string>{"1", "2", "5", "10", "20", "50", "100"}));
  const auto many = qv::scaleTicks(scale(1e-12, 1e12, true), 7);
  EXPECT_LE(many.size(), 7u);
  EXPECT_GE(many.size(), 4u);
  EXPECT_EQ(many.front().label, "1e-12");
  // Within one decade: linear values, at log places.
  const auto narrow = qv::scaleTicks(scale(3.0, 8.0, true), 6);
  EXPECT_GE(narrow.size(), 2u);
  for (const auto& t : narrow) {
    EXPECT_NEAR(t.position, std::log10(t.value / 3.0) / std::log10(8.0 / 3.0), 1e-12);
  }
}

TEST(ScaleTicks, LabelsAreShortAndExact) {
  EXPECT_EQ(qv::tickLabel(200.0, 50.0), "200");
  EXPECT_EQ(qv::tickLabel(-100.0, 50.0), "-100");
  EXPECT_EQ(qv::tickLabel(-0.0, 0.5), "0");
  EXPECT_EQ(qv::tickLabel(0.3, 0.1), "0.3");
  EXPECT_EQ(qv::tickLabel(2.5e6, 5e5), "2.5e+06");
  EXPECT_EQ(qv::tickLabel(1e-5, 1e-5), "1e-05");
  EXPECT_EQ(qv::endLabel(0.00175555), "0.00176");
  EXPECT_EQ(qv::endLabel(-1195.52), "-1.2e+03");
  EXPECT_EQ(qv::endLabel(5.0), "5");
  for (double v : {200.0, -100.0, 1.5, 1e6, 0.001}) {
    const std::string s = qv::endLabel(v);
    EXPECT_NE(s.back(), '.') << s;
  }
}

TEST(ScaleTicks, AnInvalidScaleHasNoTicks) {
  qv::ColorScale s;
  EXPECT_TRUE(qv::scaleTicks(s, 5).empty());
  EXPECT_TRUE(qv::scaleTicks(scale(-1.0, 1.0, true), 5).empty()) << "log through zero";
  EXPECT_TRUE(qv::scaleTicks(scale(1.0, 1.0), 5).empty());
}
