#include <gtest/gtest.h>

#include "seaforce/core/config_error.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/sensor_parameters.hpp"
#include "seaforce/sim/simulation_parameters.hpp"

namespace seaforce {
namespace {

TEST(SensorParameters, ValidationRejectsBadValuesNamingTheField) {
  SensorParameters p;
  EXPECT_FALSE(p.validate().has_value());
  p.encoder_resolution_deg = -0.018;
  EXPECT_EQ(*p.validate(),
            "sensors.encoder_resolution_deg = -0.018 is out of range: allowed [0, 10] deg");
  p = {};
  p.actuation_delay_samples = 100;
  EXPECT_NE(p.validate()->find("sensors.actuation_delay_samples = 100"), std::string::npos);
  p = {};
  p.pulse_timer_resolution = 0.0;
  EXPECT_NE(p.validate()->find("sensors.pulse_timer_resolution = 0"), std::string::npos);
  p = {};
  p.velocity_estimator = static_cast<VelocityEstimatorKind>(5);
  EXPECT_NE(p.validate()->find("sensors.velocity_estimator"), std::string::npos);
}

TEST(SimulationParameters, ValidationRejectsBadValuesNamingTheField) {
  SimulationParameters p;
  EXPECT_FALSE(p.validate().has_value());
  EXPECT_EQ(p.control_steps(), 9000u);
  EXPECT_DOUBLE_EQ(p.substep(), 1.0 / 12000.0);
  p.control_rate = 50.0;
  EXPECT_EQ(*p.validate(), "sim.control_rate = 50 is out of range: allowed [100, 1e+05] Hz");
  p = {};
  p.plant_substeps = 0;
  EXPECT_EQ(*p.validate(), "sim.plant_substeps = 0 is out of range: allowed [1, 1000]");
  p = {};
  p.duration = 4000.0;
  EXPECT_NE(p.validate()->find("sim.duration = 4000"), std::string::npos);
  p = {};
  p.duration = 1e-5;
  EXPECT_NE(p.validate()->find("shorter than one control period"), std::string::npos);
  p = {};
  p.integrator = PlantIntegrator::kExact;
  EXPECT_FALSE(p.validate().has_value());
}

TEST(Scenario, CrossChecksNameTheFieldOutOfTheRangeTheOthersSet) {
  Scenario s;
  EXPECT_FALSE(s.validate().has_value());
  s.human.release_time = 5.0;  // beyond the 3 s run
  EXPECT_EQ(*s.validate(),
            "human.release_time = 5 is out of range: allowed [0, 3] s (sim.duration)");
  s.human.schedule = HumanSchedule::kHeld;  // release time unused
  EXPECT_FALSE(s.validate().has_value());

  s = {};
  s.sensors.pulse_timer_resolution = 1e-4;  // coarser than the 83 us sub-step
  EXPECT_NE(s.validate()->find("sensors.pulse_timer_resolution = 1e-04"), std::string::npos);

  s = {};
  s.reference.kind = ReferenceKind::kChirp;
  s.reference.start_time = 3.0;
  EXPECT_NE(s.validate()->find("reference.start_time"), std::string::npos);

  s = {};
  s.plant.link_inertia = 0.0;  // a section's own check comes first, with its prefix
  EXPECT_NE(s.validate()->find("plant.link_inertia = 0"), std::string::npos);
  EXPECT_THROW(s.validate_or_throw(), ConfigError);
}

}  // namespace
}  // namespace seaforce
