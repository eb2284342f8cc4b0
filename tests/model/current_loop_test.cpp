#include "seaforce/model/current_loop.hpp"

#include <gtest/gtest.h>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

TEST(CurrentLoop, TorqueConstantMismatchIsALoopGainError) {
  SeaParameters plant;
  plant.torque_constant = 0.42 * 1.05;  // the true motor is 5 % stronger than believed
  const CurrentLoop loop(plant, 0.42);
  EXPECT_NEAR(loop.current(0.42), 1.0, 1e-15);
  EXPECT_NEAR(loop.deliver(1.0), 1.05, 1e-15);
  EXPECT_NEAR(loop.gain(), 1.05, 1e-15);
}

TEST(CurrentLoop, SaturatesAtTheDriveLimitAndMapsNaNToZero) {
  SeaParameters plant;
  plant.motor_torque_limit = 2.5;
  const CurrentLoop loop(plant, plant.torque_constant);
  EXPECT_EQ(loop.deliver(10.0), 2.5);
  EXPECT_EQ(loop.deliver(-10.0), -2.5);
  EXPECT_EQ(loop.deliver(kNaN), 0.0);
  EXPECT_EQ(loop.deliver(kInf), 2.5);
}

TEST(CurrentLoop, RejectsANonPositiveNominalTorqueConstant) {
  try {
    const CurrentLoop loop(SeaParameters{}, 0.0);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.nominal.torque_constant = 0"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace seaforce
