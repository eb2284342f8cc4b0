#include "seaforce/model/builtin_plant_engine.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/model/unilateral_contact.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce {
namespace {

constexpr double kPeriod = 1.0 / 3000.0;

/// A load source with a fixed load, counting its calls.
class FixedLoad final : public LinkLoadSource {
 public:
  explicit FixedLoad(LinkLoad l) : load_(l) {}
  LinkLoad load(double t, const SeaState&) noexcept override {
    ++calls;
    last_time = t;
    return load_;
  }
  int calls = 0;
  double last_time = -1.0;

 private:
  LinkLoad load_;
};

ContactParameters contact_at(double position, double side) {
  ContactParameters c;
  c.enabled = true;
  c.position = position;
  c.side = side;
  c.stiffness = 30.0;
  c.damping = 0.02;
  return c;
}

TEST(UnilateralContact, PushesOnlyPastItsPositionOnItsSide) {
  const UnilateralContact plus(contact_at(0.3, 1.0));
  EXPECT_EQ(plus.torque({0, 0, 0.29, 0.0}), 0.0);
  EXPECT_NEAR(plus.torque({0, 0, 0.31, 0.0}), 30.0 * 0.01, 1e-12);
  const UnilateralContact minus(contact_at(-0.3, -1.0));
  EXPECT_EQ(minus.torque({0, 0, -0.29, 0.0}), 0.0);
  // Past -0.3 it pushes towards positive angles: negative in the tau_load convention.
  EXPECT_NEAR(minus.torque({0, 0, -0.31, 0.0}), -30.0 * 0.01, 1e-12);
  ContactParameters off = contact_at(0.3, 1.0);
  off.enabled = false;
  EXPECT_EQ(UnilateralContact(off).torque({0, 0, 0.5, 0.0}), 0.0);
}

TEST(UnilateralContact, NeverPullsWhileSeparatingFast) {
  const UnilateralContact contact(contact_at(0.3, 1.0));
  // 0.001 rad inside but leaving at 5 rad/s: k p + d p' = 0.03 - 0.1 < 0.
  const SeaState leaving{0, 0, 0.301, -5.0};
  EXPECT_EQ(contact.torque(leaving), 0.0);
  EXPECT_EQ(contact.load(leaving).stiffness, 0.0);
  // Entering: the damper adds to the spring.
  EXPECT_NEAR(contact.torque({0, 0, 0.301, 5.0}), 0.03 + 0.1, 1e-12);
}

TEST(BuiltinPlantEngine, CallsTheLoadOncePerSubStepAtTheSubStepStart) {
  BuiltinPlantEngine engine(SeaParameters{}, ContactParameters{});
  FixedLoad load({});
  engine.reset({}, {});
  engine.advance(0.1, 2.0, kPeriod, 4, load);
  EXPECT_EQ(load.calls, 4);
  EXPECT_NEAR(load.last_time, 2.0 + 3.0 * kPeriod / 4.0, 1e-15);
}

TEST(BuiltinPlantEngine, ContactOnlyPushesAndTheLinkBouncesBack) {
  SeaParameters p;
  p.motor_friction = 0.0;
  BuiltinPlantEngine engine(p, contact_at(0.05, 1.0));
  FixedLoad free_load({});
  // Link and motor fly towards the body at 2 rad/s.
  engine.reset({0.0, 2.0, 0.0, 2.0}, {});
  double min_side_torque = 0.0;
  double max_penetration = 0.0;
  bool touched = false;
  for (int i = 0; i < 3000; ++i) {
    engine.advance(0.0, i * kPeriod, kPeriod, 4, free_load);
    const double tau = engine.contact_torque();
    min_side_torque = std::fmin(min_side_torque, tau);  // side = +1: never negative
    max_penetration = std::fmax(max_penetration, engine.state().theta_h - 0.05);
    touched = touched || tau > 0.0;
  }
  EXPECT_TRUE(touched);
  EXPECT_EQ(min_side_torque, 0.0);
  EXPECT_LT(max_penetration, 0.05);
  EXPECT_LT(engine.state().omega_h + engine.state().omega_m, 0.0);  // moving away afterwards
}

TEST(BuiltinPlantEngine, AConstantPushSettlesAtForceOverContactStiffness) {
  SeaParameters p;
  p.motor_friction = 0.0;
  p.spring_damping = 0.005;
  p.link_viscous_friction = 0.01;
  p.motor_viscous_friction = 0.005;
  BuiltinPlantEngine engine(p, contact_at(0.05, 1.0));
  FixedLoad free_load({});
  engine.reset({}, {});
  for (int i = 0; i < 9000; ++i) engine.advance(0.3, i * kPeriod, kPeriod, 4, free_load);
  EXPECT_NEAR(engine.state().theta_h, 0.05 + 0.3 / 30.0, 1e-6);
  EXPECT_NEAR(engine.contact_torque(), 0.3, 1e-5);
  EXPECT_NEAR(engine.spring_torque(), 0.3, 1e-5);
}

TEST(BuiltinPlantEngine, HumanTorqueIncludesTheInertialReaction) {
  SeaParameters p;
  p.motor_friction = 0.0;
  BuiltinPlantEngine engine(p, ContactParameters{});
  const LinkLoad human{4.0, 0.1, 0.002, 0.0, 0.01};
  FixedLoad load(human);
  engine.reset({0.05, 0.0, 0.0, 0.0}, human);
  engine.advance(0.0, 0.0, kPeriod, 4, load);
  const SeaState& s = engine.state();
  // Eq. (8) on the link: Jl theta_h'' = tau_s - tau_human - b_l theta_h'.
  EXPECT_NEAR(p.link_inertia * engine.link_acceleration(),
              engine.spring_torque() - engine.human_torque() - p.link_viscous_friction * s.omega_h,
              1e-12);
}

TEST(BuiltinPlantEngine, AdvanceAllocatesNothing) {
  BuiltinPlantEngine engine(SeaParameters{}, contact_at(0.01, 1.0), PlantIntegrator::kExact);
  FixedLoad load({10.0, 0.1, 0.001, 0.0, 0.0});
  engine.reset({}, {});
  testing::AllocationCounter counter;
  for (int i = 0; i < 3000; ++i) engine.advance(0.5, i * kPeriod, kPeriod, 4, load);
  EXPECT_EQ(counter.allocations(), 0u);
}

}  // namespace
}  // namespace seaforce
