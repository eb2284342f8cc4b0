#include "seaforce/sim/encoder_quantizer.hpp"

#include <gtest/gtest.h>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

TEST(EncoderQuantizer, FloorsToWholeCountsOnBothSidesOfZero) {
  const EncoderQuantizer q(0.018);
  const double r = 0.018 * kPi / 180.0;
  EXPECT_NEAR(q.resolution(), 3.14159265358979e-4, 1e-15);
  EXPECT_EQ(q.counts(0.0), 0);
  EXPECT_EQ(q.counts(0.5 * r), 0);
  EXPECT_EQ(q.counts(2.5 * r), 2);
  EXPECT_EQ(q.counts(-0.5 * r), -1);  // floor, not truncation
  EXPECT_EQ(q.counts(-2.5 * r), -3);
  EXPECT_NEAR(q.quantize(2.5 * r), 2.0 * r, 1e-18);
  EXPECT_NEAR(q.quantize(-0.1 * r), -r, 1e-18);
  // One radian is 3183.1 counts.
  EXPECT_EQ(q.counts(1.0), 3183);
  EXPECT_EQ(q.counts(-1.0), -3184);
}

TEST(EncoderQuantizer, CountsAreInt64AndSaturateInsteadOfOverflowing) {
  const EncoderQuantizer q(0.018);
  EXPECT_EQ(q.counts(1.0e6), 3183098861);  // beyond int32
  EXPECT_EQ(q.counts(1.0e300), 4000000000000000000);
  EXPECT_EQ(q.counts(-1.0e300), -4000000000000000000);
  EXPECT_EQ(q.counts(kNaN), 0);
}

TEST(EncoderQuantizer, ZeroResolutionPassesTheAngleThrough) {
  const EncoderQuantizer q(0.0);
  EXPECT_FALSE(q.enabled());
  EXPECT_EQ(q.quantize(0.123456789), 0.123456789);
}

TEST(EncoderQuantizer, RejectsANegativeResolution) {
  EXPECT_THROW(EncoderQuantizer(-0.01), ConfigError);
}

}  // namespace
}  // namespace seaforce
