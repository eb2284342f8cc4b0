#include "seaforce/model/human_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "seaforce/core/config_error.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce {
namespace {

constexpr double kSubstep = 1.0 / 12000.0;

HumanParameters passive_hold_release() {
  HumanParameters p;
  p.schedule = HumanSchedule::kHoldRelease;
  p.stiffness = 10.0;
  p.damping = 0.15;
  p.inertia = 0.0015;
  p.released_stiffness = 0.5;
  p.released_damping = 0.01;
  p.released_inertia = 0.0001;
  p.release_time = 1.0;
  p.release_duration = 0.0;
  return p;
}

TEST(HumanModel, HoldReleaseStepsFromHeldToReleasedImpedance) {
  const HumanModel human(passive_hold_release(), kSubstep, 1);
  const SeaState s{0.0, 0.0, 0.1, 0.2};
  const LinkLoad before = human.current_load(0.999, s);
  EXPECT_EQ(before.stiffness, 10.0);
  EXPECT_EQ(before.damping, 0.15);
  EXPECT_EQ(before.inertia, 0.0015);
  const LinkLoad after = human.current_load(1.0, s);
  EXPECT_EQ(after.stiffness, 0.5);
  EXPECT_EQ(after.damping, 0.01);
  EXPECT_EQ(after.inertia, 0.0001);
}

TEST(HumanModel, ReleaseRampIsAMonotoneCosineOverReleaseDuration) {
  HumanParameters p = passive_hold_release();
  p.release_duration = 0.2;
  const HumanModel human(p, kSubstep, 1);
  EXPECT_EQ(human.release_fraction(1.0), 0.0);
  EXPECT_NEAR(human.release_fraction(1.1), 0.5, 1e-12);
  EXPECT_NEAR(human.release_fraction(1.05), 0.5 * (1.0 - std::cos(kPi * 0.25)), 1e-12);
  EXPECT_EQ(human.release_fraction(1.2), 1.0);
  EXPECT_NEAR(human.impedance(1.1).stiffness, 0.5 * (10.0 + 0.5), 1e-12);
  double previous = 0.0;
  for (double t = 0.9; t < 1.3; t += 1e-3) {
    const double s = human.release_fraction(t);
    EXPECT_GE(s, previous);
    previous = s;
  }
}

TEST(HumanModel, HeldAndFreeSchedulesIgnoreTheReleaseTime) {
  HumanParameters p = passive_hold_release();
  p.schedule = HumanSchedule::kHeld;
  const HumanModel held(p, kSubstep, 1);
  p.schedule = HumanSchedule::kFree;
  const HumanModel free(p, kSubstep, 1);
  for (const double t : {0.0, 0.5, 1.0, 2.0}) {
    EXPECT_EQ(held.impedance(t).stiffness, 10.0);
    EXPECT_EQ(free.impedance(t).stiffness, 0.5);
  }
}

TEST(HumanModel, ReflexRespondsExactlyAfterReflexDelay) {
  HumanParameters p;
  p.schedule = HumanSchedule::kHeld;
  p.reflex_stiffness = 2.0;
  p.reflex_damping = 0.0;
  p.reflex_delay = 0.04;
  HumanModel human(p, kSubstep, 1);
  ASSERT_EQ(human.reflex_delay_substeps(), 480);
  human.reset({});
  // The link is displaced by 0.1 rad at sub-step 100 and stays there.
  std::vector<double> torque;
  for (int i = 0; i < 1000; ++i) {
    const SeaState s{0.0, 0.0, i >= 100 ? 0.1 : 0.0, 0.0};
    torque.push_back(human.load(i * kSubstep, s).torque);
  }
  EXPECT_EQ(torque[579], 0.0);
  EXPECT_NEAR(torque[580], 2.0 * 0.1, 1e-15);
  EXPECT_NEAR(torque[999], 2.0 * 0.1, 1e-15);
}

TEST(HumanModel, ReflexFadesWithTheRelease) {
  HumanParameters p = passive_hold_release();
  p.reflex_stiffness = 2.0;
  p.reflex_delay = 0.0;
  HumanModel human(p, kSubstep, 1);
  const SeaState s{0.0, 0.0, 0.1, 0.0};
  EXPECT_NEAR(human.load(0.5, s).torque, 0.2, 1e-15);
  EXPECT_EQ(human.load(1.5, s).torque, 0.0);
}

TEST(HumanModel, CurrentLoadPredictsLoadWithoutSideEffects) {
  HumanParameters p = passive_hold_release();
  p.reflex_stiffness = 1.0;
  p.reflex_damping = 0.01;
  p.reflex_delay = 0.01;
  p.voluntary = VoluntaryKind::kRandom;
  p.voluntary_amplitude = 0.05;
  p.tremor_amplitude = 0.01;
  HumanModel human(p, kSubstep, 3);
  for (int i = 0; i < 500; ++i) {
    const double t = i * kSubstep;
    const SeaState s{0.0, 0.0, 0.01 * std::sin(30.0 * t), 0.3 * std::cos(30.0 * t)};
    const LinkLoad predicted = human.current_load(t, s);
    const LinkLoad actual = human.load(t, s);
    ASSERT_EQ(predicted.torque, actual.torque) << i;
    ASSERT_EQ(predicted.stiffness, actual.stiffness);
  }
}

TEST(HumanModel, SineVoluntaryTorqueFollowsItsFormula) {
  HumanParameters p;
  p.voluntary = VoluntaryKind::kSine;
  p.voluntary_amplitude = 0.3;
  p.voluntary_frequency = 2.0;
  HumanModel human(p, kSubstep, 1);
  EXPECT_NEAR(human.load(0.125, {}).torque, 0.3, 1e-12);  // a quarter period
}

TEST(HumanModel, RandomVoluntaryTorqueHasTheRequestedRmsAndBandwidth) {
  HumanParameters p;
  p.voluntary = VoluntaryKind::kRandom;
  p.voluntary_amplitude = 0.1;
  p.voluntary_frequency = 2.0;
  const double h = 1e-3;  // a coarse step keeps the 200 s run fast; the filter is exact
  HumanModel human(p, h, 11);
  double sum_square = 0.0;
  int crossings = 0;
  double previous = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double tau = human.load(i * h, {}).torque;
    sum_square += tau * tau;
    if (i > 0 && (tau > 0.0) != (previous > 0.0)) ++crossings;
    previous = tau;
  }
  EXPECT_NEAR(std::sqrt(sum_square / n), 0.1, 0.01);
  // Rice's formula: zero crossings per second = sqrt(m2 / m0) / pi, and a 2nd-order
  // Butterworth spectrum 1 / (1 + (w / wc)^4) has m2 / m0 = wc^2, so 2 f_c = 4 per second
  // (a white sequence would cross n / 2 times).
  const double rate = crossings / (n * h);
  EXPECT_NEAR(rate, 4.0, 0.4);
}

TEST(HumanModel, TremorIsBoundedAndOscillatesNearItsFrequency) {
  HumanParameters p;
  p.tremor_amplitude = 0.02;
  p.tremor_frequency = 10.0;
  HumanModel human(p, kSubstep, 5);
  int crossings = 0;
  double previous = 0.0;
  double peak = 0.0;
  const int n = 120000;  // 10 s
  for (int i = 0; i < n; ++i) {
    const double tau = human.load(i * kSubstep, {}).torque;
    peak = std::fmax(peak, std::fabs(tau));
    if (i > 0 && (tau > 0.0) != (previous > 0.0)) ++crossings;
    previous = tau;
  }
  EXPECT_LE(peak, 0.02);
  EXPECT_GT(peak, 0.019);
  // 2 crossings per period at 10 Hz over 10 s; the 1 Hz-wide phase walk moves it a little.
  EXPECT_NEAR(crossings, 200, 15);
}

TEST(HumanModel, SameSeedRepeatsAndAnotherSeedDiffers) {
  HumanParameters p;
  p.voluntary = VoluntaryKind::kRandom;
  p.voluntary_amplitude = 0.1;
  p.tremor_amplitude = 0.01;
  HumanModel a(p, kSubstep, 42);
  HumanModel b(p, kSubstep, 42);
  HumanModel c(p, kSubstep, 43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double ta = a.load(i * kSubstep, {}).torque;
    ASSERT_EQ(ta, b.load(i * kSubstep, {}).torque);
    differs = differs || ta != c.load(i * kSubstep, {}).torque;
  }
  EXPECT_TRUE(differs);
  a.reset({});
  b.reset({});
  EXPECT_EQ(a.load(0.0, {}).torque, b.load(0.0, {}).torque);
}

TEST(HumanModel, LoadAllocatesNothing) {
  HumanParameters p = passive_hold_release();
  p.voluntary = VoluntaryKind::kRandom;
  p.voluntary_amplitude = 0.1;
  p.tremor_amplitude = 0.01;
  p.reflex_stiffness = 1.0;
  p.reflex_delay = 0.2;
  HumanModel human(p, kSubstep, 1);
  testing::AllocationCounter counter;
  double sum = 0.0;
  for (int i = 0; i < 10000; ++i) sum += human.load(i * kSubstep, {0, 0, 0.01, 0}).torque;
  human.reset({});
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(HumanParameters, ValidationRejectsBadValuesNamingTheField) {
  HumanParameters p;
  EXPECT_FALSE(p.validate().has_value());
  p.stiffness = -1.0;
  EXPECT_EQ(*p.validate(), "human.stiffness = -1 is out of range: allowed [0, 10000] Nm/rad");
  p = {};
  p.reflex_delay = 0.3;
  EXPECT_NE(p.validate()->find("human.reflex_delay = 0.3"), std::string::npos);
  p = {};
  p.voluntary_frequency = 0.0;
  EXPECT_NE(p.validate()->find("human.voluntary_frequency = 0"), std::string::npos);
  p = {};
  p.schedule = static_cast<HumanSchedule>(7);
  EXPECT_NE(p.validate()->find("human.schedule"), std::string::npos);
  p = {};
  p.released_inertia = kNaN;
  EXPECT_THROW(HumanModel(p, kSubstep, 1), ConfigError);
}

TEST(ContactParameters, ValidationRejectsBadValuesNamingTheField) {
  ContactParameters c;
  EXPECT_FALSE(c.validate().has_value());
  c.side = 0.5;
  ASSERT_TRUE(c.validate().has_value());
  EXPECT_NE(c.validate()->find("contact.side"), std::string::npos);
  c = {};
  c.stiffness = 0.0;
  EXPECT_NE(c.validate()->find("contact.stiffness = 0"), std::string::npos);
  c = {};
  c.side = -1.0;
  EXPECT_FALSE(c.validate().has_value());
}

}  // namespace
}  // namespace seaforce
