#include "seaforce/model/plant_stability.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "seaforce/model/sea_plant.hpp"

namespace seaforce {
namespace {

// The stiff spring: the top of plant.spring_stiffness's range.
SeaParameters stiff_plant() {
  SeaParameters p;
  p.spring_stiffness = 1.0e6;
  return p;
}

// The largest |angle| over `steps` sub-steps from a small twist, the human released (the
// fastest load of the default schedule: only the wood frame on the link).
double largest_excursion(const SeaParameters& p, PlantIntegrator integrator, double h, int steps) {
  SeaPlant plant(p, integrator);
  plant.reset({1.0e-6, 0.0, 0.0, 0.0});
  double largest = 0.0;
  for (int i = 0; i < steps; ++i) {
    plant.step(0.0, {}, h);
    const SeaState& x = plant.state();
    const double m = std::fmax(std::fabs(x.theta_m), std::fabs(x.theta_h));
    largest = std::isfinite(m) ? std::fmax(largest, m) : kInf;
  }
  return largest;
}

TEST(PlantStability, TheTable1PlantIsStableWithFourRk4SubSteps) {
  const PlantStability s = plant_stability({}, {}, {}, {});
  EXPECT_TRUE(s.stable());
  EXPECT_EQ(s.rk4_substeps_needed, 1);
  EXPECT_FALSE(integrator_stability_error({}, {}, {}, {}).has_value());
}

TEST(PlantStability, PredictsTheRk4BlowUpOfAStiffSpringAndTheSubStepsThatCureIt) {
  const PlantIntegration sim;  // 3 kHz, 4 RK4 sub-steps
  const PlantStability s = plant_stability(stiff_plant(), {}, {}, sim);
  // The twist mode sqrt(k (1/Jm + 1/Jl)) of the released frame dominates.
  const SeaParameters p = stiff_plant();
  const double twist =
      std::sqrt(p.spring_stiffness * (1.0 / p.motor_inertia + 1.0 / p.link_inertia));
  EXPECT_EQ(s.fastest_load, "released human");
  EXPECT_NEAR(std::abs(s.fastest_mode), twist, 0.01 * twist);
  EXPECT_FALSE(s.stable());
  ASSERT_GT(s.rk4_substeps_needed, sim.substeps);

  // The prediction is the integrator's behaviour: it grows without bound below the count and
  // stays at the initial twist's scale from it on.
  const int steps = 12000;
  const double h_short = sim.control_period / s.rk4_substeps_needed;
  const double h_long = sim.control_period / (s.rk4_substeps_needed - 1);
  EXPECT_LT(largest_excursion(p, PlantIntegrator::kRk4, h_short, steps), 1.0e-5);
  EXPECT_GT(largest_excursion(p, PlantIntegrator::kRk4, h_long, steps), 1.0);
}

TEST(PlantStability, TheExactIntegratorStaysBoundedForTheStiffestSpringEvenWithAStuckMotor) {
  // A friction that holds the motor: the stuck sub-step integrates only the link, whose mode
  // sqrt(k / Jl) is also far beyond RK4's limit at h = 1/12000 s.
  SeaParameters p = stiff_plant();
  p.motor_friction = 100.0;
  PlantIntegration sim;
  sim.integrator = PlantIntegrator::kExact;
  EXPECT_TRUE(plant_stability(p, {}, {}, sim).stable());
  EXPECT_LT(largest_excursion(p, PlantIntegrator::kExact, sim.substep(), 12000), 1.0e-5);
  // And the free motor without friction: the exact map of a passive plant never amplifies.
  SeaParameters frictionless = stiff_plant();
  frictionless.motor_friction = 0.0;
  EXPECT_LT(largest_excursion(frictionless, PlantIntegrator::kExact, sim.substep(), 12000), 1.0e-5);
}

TEST(PlantStability, TheRefusalNamesTheIntegratorTheModeAndTheRemedies) {
  const auto error = integrator_stability_error(stiff_plant(), {}, {}, {});
  ASSERT_TRUE(error.has_value());
  for (const char* part : {"sim.plant_substeps = 4", "RK4", "sim.integrator", "fastest mode",
                           "released human", "sim.plant_substeps >= ", "sim.integrator = exact"}) {
    EXPECT_NE(error->find(part), std::string::npos) << part << " in " << *error;
  }
  // A damping whose mode no sub-step count within the range can follow: exact is the remedy.
  SeaParameters damped;
  damped.spring_damping = 1.0e3;
  PlantIntegration slow;
  slow.control_period = 1.0 / 100.0;
  const auto only_exact = integrator_stability_error(damped, {}, {}, slow);
  ASSERT_TRUE(only_exact.has_value());
  EXPECT_NE(only_exact->find("more than 1000 sub-steps"), std::string::npos) << *only_exact;
  // The MuJoCo engine has its own integrator: not this check's business.
  slow.engine = PlantEngineKind::kMujoco;
  EXPECT_FALSE(integrator_stability_error(damped, {}, {}, slow).has_value());
}

TEST(PlantStability, TheContactAndTheReleaseRampAreIncluded) {
  // A stiff contact makes the link mode the fastest one only while it pushes.
  ContactParameters contact;
  contact.enabled = true;
  contact.stiffness = 1.0e6;
  const PlantStability with_contact = plant_stability({}, {}, contact, {});
  EXPECT_NE(with_contact.fastest_load.find("contact pushing"), std::string::npos)
      << with_contact.fastest_load;
  EXPECT_FALSE(with_contact.stable());
  contact.enabled = false;
  EXPECT_TRUE(plant_stability({}, {}, contact, {}).stable());

  // Released human with a stiffer grip than the held one: the released load counts too.
  HumanParameters human;
  human.released_stiffness = 1.0e4;
  human.released_inertia = 0.0;
  SeaParameters p;
  p.link_inertia = 1.0e-6;
  const PlantStability released = plant_stability(p, human, {}, {});
  EXPECT_NE(released.fastest_load.find("released"), std::string::npos) << released.fastest_load;
}

}  // namespace
}  // namespace seaforce
