// The shared law skeleton on its own, with a law that can be made to misbehave: whatever the
// law computes, update() gives a finite command within the torque limit, commits the law's
// state only when it is finite, and configure() changes nothing when it fails.

#include "seaforce/control/law_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "seaforce/model/nominal_model.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// tau_m = gain (tau_d - tau_s) + offset, where offset can be NaN; the state sums the errors
/// and can be poisoned with NaN through poison_state.
struct ProbeLaw {
  struct Parameters {
    NominalModel nominal;
    double torque_limit = 2.0;
    double gain = 1.0;
    double offset = 0.0;        ///< added to the command; NaN or Inf to test the guard
    double poison_state = 0.0;  ///< added to the state; NaN to test the commit
    double initial_sum = 0.5;
    bool refuse = false;  ///< configure() throws after validate() passed
    [[nodiscard]] std::optional<std::string> validate(
        const std::string& prefix = "controller") const {
      if (!(gain >= 0.0)) return prefix + ".gain = " + std::to_string(gain) + " must be >= 0";
      return std::nullopt;
    }
  };
  struct State {
    double error_sum = 0.0;
    double last_tau_s = 0.0;
    [[nodiscard]] bool finite() const noexcept { return is_finite(error_sum); }
  };

  Parameters configure(const Parameters& p, double /*dt*/) {
    if (p.refuse) throw ConfigError("controller.refuse: refused by the law");
    gain = p.gain;
    offset = p.offset;
    poison = p.poison_state;
    return p;
  }
  [[nodiscard]] State initial_state(const Parameters& p) const noexcept {
    return {p.initial_sum, 0.0};
  }
  double command(const LawStep<Parameters, State>& step) const noexcept {
    const auto& [p, in, measured, next, out] = step;
    const double error = in.tau_d - measured.tau_s;
    next.error_sum += error + poison;
    next.last_tau_s = measured.tau_s;
    out.w = error;
    return gain * error + offset;
  }

  double gain = 0.0;
  double offset = 0.0;
  double poison = 0.0;
};

class ProbeController final : public LawController<ProbeLaw> {
 public:
  using LawController::LawController;
};
static_assert(RealtimeController<ProbeController>);

ControllerInput at_rest_with(double tau_d) {
  ControllerInput in;
  in.tau_d = tau_d;
  return in;
}

TEST(LawController, StartsFromTheLawsInitialStateAndMeasuresTheSpringTorque) {
  ProbeController c;
  EXPECT_EQ(c.state().error_sum, 0.5);
  EXPECT_EQ(c.dt(), kDefaultControlPeriod);
  ControllerInput in = at_rest_with(0.3);
  in.theta_m = 0.1;  // tau_s = k (theta_m - theta_h)
  const ControllerOutput out = c.update(in);
  const double tau_s = c.parameters().nominal.spring_stiffness * 0.1;
  EXPECT_DOUBLE_EQ(c.state().last_tau_s, tau_s);
  EXPECT_DOUBLE_EQ(out.tau_m, 0.3 - tau_s);
  EXPECT_DOUBLE_EQ(c.state().error_sum, 0.5 + 0.3 - tau_s);
  c.reset();
  EXPECT_EQ(c.state().error_sum, 0.5);
}

TEST(LawController, ANonFiniteInputGivesZeroTorqueAndLeavesTheStateAlone) {
  ProbeController c;
  (void)c.update(at_rest_with(0.2));
  const ProbeLaw::State before = c.state();
  for (double bad : {kNaN, kInf, -kInf}) {
    ControllerInput in = at_rest_with(0.2);
    in.omega_h = bad;
    const ControllerOutput out = c.update(in);
    EXPECT_EQ(out.tau_m, 0.0);
    EXPECT_TRUE(out.status.has(kStatusInvalidInput));
    EXPECT_EQ(c.state().error_sum, before.error_sum);
  }
}

TEST(LawController, ANonFiniteCommandIsZeroTorqueAndIsNotCommitted) {
  for (double offset : {kNaN, kInf, -kInf}) {
    ProbeLaw::Parameters p;
    p.offset = offset;
    ProbeController c(p, 1.0e-3);
    const ControllerOutput out = c.update(at_rest_with(0.2));
    EXPECT_EQ(out.tau_m, 0.0);
    EXPECT_TRUE(out.status.has(kStatusNonFiniteOutput));
    EXPECT_EQ(c.state().error_sum, 0.5) << "the state of a failed update is dropped";
  }
}

TEST(LawController, ANonFiniteStateIsNotCommittedEvenWithAFiniteCommand) {
  ProbeLaw::Parameters p;
  p.poison_state = kNaN;
  ProbeController c(p, 1.0e-3);
  const ControllerOutput out = c.update(at_rest_with(0.2));
  EXPECT_EQ(out.tau_m, 0.0);
  EXPECT_TRUE(out.status.has(kStatusNonFiniteOutput));
  EXPECT_EQ(c.state().error_sum, 0.5);
}

TEST(LawController, AHugeCommandIsClampedAndAnOverflowIsZeroTorque) {
  ProbeLaw::Parameters p;
  p.gain = 1.0e6;
  ProbeController c(p, 1.0e-3);
  for (double tau_d : {1.0e10, -1.0e10}) {
    const ControllerOutput out = c.update(at_rest_with(tau_d));
    EXPECT_EQ(out.tau_m, tau_d > 0 ? p.torque_limit : -p.torque_limit) << tau_d;
    EXPECT_TRUE(out.status.has(kStatusSaturated));
  }
  // gain * 1e308 overflows to Inf: not a command, so zero torque and the state is kept.
  const double sum = c.state().error_sum;
  const ControllerOutput out = c.update(at_rest_with(1.0e308));
  EXPECT_EQ(out.tau_m, 0.0);
  EXPECT_TRUE(out.status.has(kStatusNonFiniteOutput));
  EXPECT_EQ(c.state().error_sum, sum);
}

TEST(LawController, AFailedConfigureChangesNothing) {
  ProbeLaw::Parameters p;
  p.gain = 3.0;
  ProbeController c(p, 1.0e-3);
  (void)c.update(at_rest_with(0.2));
  const double sum = c.state().error_sum;

  ProbeLaw::Parameters refused = p;
  refused.gain = 7.0;
  refused.refuse = true;
  EXPECT_THROW(c.configure(refused, 1.0e-3), ConfigError);
  ProbeLaw::Parameters invalid = p;
  invalid.gain = -1.0;
  EXPECT_THROW(c.configure(invalid, 1.0e-3), ConfigError);
  EXPECT_THROW(c.configure(p, 0.0), ConfigError);
  EXPECT_THROW(c.configure(p, kNaN), ConfigError);

  EXPECT_EQ(c.parameters().gain, 3.0);
  EXPECT_EQ(c.dt(), 1.0e-3);
  EXPECT_EQ(c.state().error_sum, sum);
  EXPECT_DOUBLE_EQ(c.update(at_rest_with(0.1)).tau_m, 3.0 * 0.1) << "still the old law";
}

TEST(LawController, UpdateNeverAllocates) {
  ProbeController c;
  const testing::AllocationCounter counter;
  for (int i = 0; i < 1000; ++i) (void)c.update(at_rest_with(0.001 * i));
  EXPECT_EQ(counter.allocations(), 0u);
}

}  // namespace
}  // namespace seaforce
