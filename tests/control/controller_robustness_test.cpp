// Property tests over every controller kind: whatever the input, update() returns a finite torque
// within the limit with the right status flags, keeps its state finite, and never allocates.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <string_view>
#include <type_traits>

#include "control_test_support.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/core/field_spec.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce {
namespace {

using testing::config_of;
using testing::kDt;
using testing::PlausibleInputs;

/// Whether every number a State declares in its visit() is finite (nested states too).
class FiniteFields {
 public:
  template <class M>
  void field(std::string_view, const M& value, const FieldSpec&) {
    if constexpr (std::is_floating_point_v<M>) finite = finite && std::isfinite(value);
  }
  template <class S>
  void section(std::string_view, S& nested) {
    nested.visit(*this);
  }
  bool finite = true;
};
template <class S>
bool finite_state(S s) {
  FiniteFields fields;
  s.visit(fields);
  return fields.finite;
}
bool finite_state(const AnyController::State& s) {
  return std::visit([](const auto& x) { return finite_state(x); }, s);
}

/// The eight fields of an input, addressable by index.
double& field(ControllerInput& in, int i) {
  std::array<double*, 8> fields{&in.tau_d,   &in.tau_d_dot, &in.tau_d_ddot, &in.theta_m,
                                &in.theta_h, &in.omega_m,   &in.omega_h,    &in.alpha_h};
  return *fields[static_cast<std::size_t>(i)];
}

void expect_safe(const ControllerOutput& out, double limit, const std::string& what) {
  ASSERT_TRUE(std::isfinite(out.tau_m)) << what;
  ASSERT_LE(std::abs(out.tau_m), limit) << what;
  if (out.status.has(kStatusSaturated)) {
    ASSERT_EQ(std::abs(out.tau_m), limit) << what;
  }
  if (out.status.has(kStatusNonFiniteOutput)) {
    ASSERT_EQ(out.tau_m, 0.0) << what;
  }
}

class EveryController : public ::testing::TestWithParam<ControllerKind> {
 protected:
  AnyController make() const { return make_controller(config_of(GetParam()), kDt); }
  std::string name() const { return std::string(to_string(GetParam())); }
};

TEST_P(EveryController, NonFiniteInputGivesZeroTorqueAndLeavesTheStateUntouched) {
  AnyController twin = make();
  AnyController tested = make();
  PlausibleInputs inputs(11);
  const double bad_values[] = {kNaN, kInf, -kInf};
  for (int i = 0; i < 400; ++i) {
    const ControllerInput good = inputs.next();
    if (i % 4 == 1) {
      ControllerInput bad = good;
      field(bad, (i / 4) % 8) = bad_values[(i / 32) % 3];
      const ControllerOutput out = tested.update(bad);
      ASSERT_EQ(out.tau_m, 0.0) << name();
      ASSERT_EQ(out.status.flags, kStatusInvalidInput) << name();
    }
    const ControllerOutput a = twin.update(good);
    const ControllerOutput b = tested.update(good);
    // Bit-identical continuation: the bad samples left no trace.
    ASSERT_EQ(std::memcmp(&a.tau_m, &b.tau_m, sizeof(double)), 0) << name() << " sample " << i;
    ASSERT_EQ(a.status.flags, b.status.flags) << name();
  }
}

TEST_P(EveryController, HugeFiniteInputsGiveABoundedTorqueAndAFiniteState) {
  AnyController c = make();
  const double limit = c.parameters().torque_limit();
  PlausibleInputs inputs(12);
  for (int i = 0; i < 8; ++i) {
    for (double huge : {1e300, -1e300, 1e150, -1e12}) {
      ControllerInput in = inputs.next();
      field(in, i) = huge;
      const ControllerOutput out = c.update(in);
      expect_safe(out, limit, name() + " field " + std::to_string(i));
      EXPECT_FALSE(out.status.has(kStatusInvalidInput));
      EXPECT_TRUE(out.status.has(kStatusSaturated) || out.status.has(kStatusNonFiniteOutput) ||
                  std::abs(out.tau_m) < limit)
          << name();
      ASSERT_TRUE(finite_state(c.state())) << name() << " field " << i;
    }
  }
  ControllerInput all_huge;
  for (int i = 0; i < 8; ++i) field(all_huge, i) = i % 2 == 0 ? 1e300 : -1e300;
  expect_safe(c.update(all_huge), limit, name() + " all fields");
  ASSERT_TRUE(finite_state(c.state()));
  // Back to plausible inputs: still safe and finite.
  for (int i = 0; i < 3000; ++i) {
    const ControllerOutput out = c.update(inputs.next());
    expect_safe(out, limit, name() + " after the burst");
    ASSERT_FALSE(out.status.has(kStatusNonFiniteOutput)) << name();
  }
  EXPECT_TRUE(finite_state(c.state()));
}

TEST_P(EveryController, RandomInputsOfEveryScaleGiveABoundedTorque) {
  AnyController c = make();
  const double limit = c.parameters().torque_limit();
  std::mt19937_64 rng(2024 + static_cast<unsigned>(GetParam()));
  std::uniform_real_distribution<double> exponent(-6.0, 30.0);
  std::uniform_int_distribution<int> coin(0, 1);
  for (int i = 0; i < 20000; ++i) {
    ControllerInput in;
    for (int f = 0; f < 8; ++f) {
      field(in, f) = (coin(rng) ? 1.0 : -1.0) * std::pow(10.0, exponent(rng));
    }
    const ControllerOutput out = c.update(in);
    expect_safe(out, limit, name() + " sample " + std::to_string(i));
    ASSERT_FALSE(out.status.has(kStatusInvalidInput));
  }
  EXPECT_TRUE(finite_state(c.state()));
}

TEST_P(EveryController, PlausibleRandomInputsKeepTheFlagsConsistent) {
  ControllerConfig config = config_of(GetParam());
  config.torque_limit() = 1.5;
  AnyController c = make_controller(config, kDt);
  PlausibleInputs inputs(99);
  int saturated = 0;
  for (int i = 0; i < 20000; ++i) {
    const ControllerOutput out = c.update(inputs.next());
    expect_safe(out, 1.5, name());
    ASSERT_FALSE(out.status.has(kStatusNonFiniteOutput)) << name();
    ASSERT_FALSE(out.status.has(kStatusInvalidInput)) << name();
    saturated += out.status.has(kStatusSaturated) ? 1 : 0;
  }
  EXPECT_GT(saturated, 0) << name();  // the random inputs do reach the limit
}

TEST_P(EveryController, UpdateAndResetNeverAllocate) {
  AnyController c = make();
  PlausibleInputs inputs(5);
  std::vector<ControllerInput> batch;
  for (int i = 0; i < 4096; ++i) batch.push_back(inputs.next());
  batch[100].tau_d = kNaN;
  batch[200].theta_m = 1e300;
  double sink = 0.0;
  const testing::AllocationCounter counter;
  for (int repeat = 0; repeat < 5; ++repeat) {
    for (const ControllerInput& in : batch) sink += c.update(in).tau_m;
    c.reset();
  }
  EXPECT_EQ(counter.allocations(), 0u) << name();
  EXPECT_TRUE(std::isfinite(sink));
}

TEST_P(EveryController, ResetRestoresTheInitialBehaviour) {
  AnyController c = make();
  PlausibleInputs a(3);
  std::vector<ControllerInput> batch;
  for (int i = 0; i < 500; ++i) batch.push_back(a.next());
  std::vector<double> first;
  for (const auto& in : batch) first.push_back(c.update(in).tau_m);
  c.reset();
  for (std::size_t i = 0; i < batch.size(); ++i) {
    ASSERT_EQ(c.update(batch[i]).tau_m, first[i]) << name() << " sample " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(AllKinds, EveryController, ::testing::ValuesIn(testing::kAllKinds),
                         [](const auto& param_info) {
                           return std::string(to_string(param_info.param));
                         });

}  // namespace
}  // namespace seaforce
