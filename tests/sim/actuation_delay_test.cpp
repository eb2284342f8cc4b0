#include "seaforce/sim/actuation_delay.hpp"

#include <gtest/gtest.h>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

TEST(ActuationDelay, DelaysByExactlyNSamples) {
  for (const int n : {0, 1, 3, 64}) {
    ActuationDelay delay(n);
    for (int k = 0; k < 200; ++k) {
      const double out = delay.push(static_cast<double>(k + 1));
      EXPECT_EQ(out, k >= n ? static_cast<double>(k + 1 - n) : 0.0) << "n " << n << " k " << k;
    }
  }
}

TEST(ActuationDelay, ResetRefillsTheLine) {
  ActuationDelay delay(2);
  delay.push(1.0);
  delay.push(2.0);
  delay.reset(0.5);
  EXPECT_EQ(delay.push(3.0), 0.5);
  EXPECT_EQ(delay.push(4.0), 0.5);
  EXPECT_EQ(delay.push(5.0), 3.0);
}

TEST(ActuationDelay, RejectsMoreThanItsCapacity) {
  try {
    ActuationDelay delay(65);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "sensors.actuation_delay_samples = 65 is out of range: allowed [0, 64]");
  }
  EXPECT_THROW(ActuationDelay(-1), ConfigError);
}

}  // namespace
}  // namespace seaforce
