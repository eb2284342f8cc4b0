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

TEST(EncoderQuantizer, ReadingTheNearestCountCentresTheCountsOnTheirAngles) {
  const EncoderQuantizer q(0.018, EncoderReading::kNearest);
  const double r = q.resolution();
  EXPECT_EQ(q.counts(0.0), 0);
  EXPECT_EQ(q.counts(0.49 * r), 0);
  EXPECT_EQ(q.counts(-0.49 * r), 0);
  EXPECT_EQ(q.counts(0.51 * r), 1);
  EXPECT_EQ(q.counts(-0.51 * r), -1);
  EXPECT_EQ(q.counts(2.6 * r), 3);
  EXPECT_EQ(q.counts(-2.6 * r), -3);
  EXPECT_EQ(q.counts(1.0), 3183);  // 3183.1 counts
  EXPECT_EQ(q.counts(-1.0), -3183);
  EXPECT_NEAR(q.quantize(2.6 * r), 3.0 * r, 1e-18);
  // Count n is read from its lower edge (n - 1/2) r on; a floored count from n r.
  EXPECT_NEAR(q.lower_edge(3), 2.5 * r, 1e-18);
  EXPECT_EQ(EncoderQuantizer(0.018).lower_edge(3), EncoderQuantizer(0.018).angle(3));
  EXPECT_EQ(q.counts(q.lower_edge(3) + 1e-12), 3);
  EXPECT_EQ(q.counts(q.lower_edge(3) - 1e-12), 2);
  EXPECT_EQ(q.counts(kNaN), 0);
  EXPECT_EQ(q.counts(1.0e300), 4000000000000000000);
}

TEST(EncoderQuantizer, TheMeanReadingErrorIsMinusHalfACountForFloorAndZeroForNearest) {
  // Angles spread evenly over many counts: the mean of (reading - angle) is what the
  // identification's replay adds to its true angles.
  for (const EncoderReading reading : {EncoderReading::kFloor, EncoderReading::kNearest}) {
    const EncoderQuantizer q(0.018, reading);
    const double r = q.resolution();
    double sum = 0.0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
      const double angle = -50.0 * r + 100.0 * r * (i + 0.5) / n;
      sum += q.quantize(angle) - angle;
    }
    EXPECT_NEAR(sum / n, q.mean_reading_offset(), 1e-4 * r);
    EXPECT_NEAR(q.mean_reading_offset(), reading == EncoderReading::kFloor ? -0.5 * r : 0.0, 1e-18);
  }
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
