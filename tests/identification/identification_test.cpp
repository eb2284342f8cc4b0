// Identification recovers the plant and the hand that made a log, from the log alone, and says so
// when a log cannot tell a parameter.

#include "seaforce/identification/identification.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/identification/simulated_log.hpp"

namespace seaforce {
namespace {

// A held hand, a chirp from 1 to 15 Hz, the prototype's encoders (0.018 deg) with 2e-5 rad of
// noise on top: what a bench log of two seconds would hold.
Scenario truth() {
  Scenario s;
  for (const auto& [path, value] : std::vector<std::pair<std::string, std::string>>{
           {"human.schedule", "held"},
           {"plant.spring_stiffness", "1.2"},
           {"plant.motor_inertia", "0.00045"},
           {"plant.motor_friction", "0.05"},
           {"plant.torque_constant", "0.4"},
           {"human.stiffness", "8"},
           {"human.damping", "0.12"},
           {"human.inertia", "0.002"},
           {"reference.kind", "chirp"},
           {"reference.amplitude", "0.2"},
           {"reference.frequency", "1"},
           {"reference.frequency_end", "15"},
           {"sensors.encoder_resolution_deg", "0.018"},
           {"sensors.angle_noise", "2e-5"},
           {"sim.duration", "2"},
       }) {
    set_field(s, path, value);
  }
  s.validate_or_throw();
  return s;
}

double value(const Scenario& s, const std::string& path) { return std::stod(get_field(s, path)); }

// The starting guesses: every fitted field off by the given factor.
Scenario perturbed(const Scenario& s, const std::vector<std::pair<std::string, double>>& factors) {
  Scenario start = s;
  for (const auto& [path, factor] : factors) {
    set_field(start, path, std::to_string(value(s, path) * factor));
  }
  return start;
}

std::vector<FittedParameter> parameters(const Scenario& start,
                                        const std::vector<std::string>& specs) {
  std::vector<FittedParameter> p;
  for (const std::string& spec : specs) p.push_back(fitted_parameter(start, spec));
  return p;
}

// The loops below assert on every estimate and every fitted signal: a result with none would
// pass them all. One estimate per fitted parameter, in their order, and the two angles the
// default output compares.
void expect_complete(const IdentificationResult& r, const std::vector<FittedParameter>& p) {
  ASSERT_EQ(r.estimates.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(r.estimates[i].parameter.path, p[i].path) << i;
  }
  ASSERT_EQ(r.signals.size(), 2u);
  EXPECT_EQ(r.signals[0].name, "theta_m");
  EXPECT_EQ(r.signals[1].name, "theta_h");
  for (const SignalFit& s : r.signals) EXPECT_FALSE(s.fitted.empty()) << s.name;
}

TEST(Identification, RecoversThePlantFromAQuantisedNoisyLog) {
  const Scenario real = truth();
  const LoggedRun log = simulate_logged_run(real);
  const Scenario start = perturbed(real, {{"plant.spring_stiffness", 1.3},
                                          {"plant.motor_inertia", 0.75},
                                          {"plant.motor_friction", 1.6},
                                          {"plant.torque_constant", 1.15}});
  const auto p = parameters(start, {"plant.spring_stiffness=0.3:3", "plant.motor_inertia",
                                    "plant.motor_friction=0:0.5", "plant.torque_constant"});
  const IdentificationResult r = identify(start, log, p);
  ASSERT_TRUE(r.solver.converged) << r.solver.message;
  ASSERT_NO_FATAL_FAILURE(expect_complete(r, p));
  for (const ParameterEstimate& e : r.estimates) {
    const double truth_value = value(real, e.parameter.path);
    EXPECT_EQ(e.identifiability, Identifiability::kIdentified) << e.parameter.path << e.reason;
    // 1 % for the spring, inertia and torque constant, 5 % for the Coulomb friction.
    const double tolerance = e.parameter.path == "plant.motor_friction" ? 0.05 : 0.01;
    EXPECT_NEAR(e.estimate, truth_value, tolerance * truth_value) << e.parameter.path;
    EXPECT_NEAR(value(r.identified, e.parameter.path), e.estimate, 1e-12 * truth_value);
  }
  // The fit leaves the encoder's quantisation and the noise: 0.018 deg / sqrt(12) = 9.1e-5 rad
  // and 2e-5 rad.
  for (const SignalFit& s : r.signals) {
    EXPECT_LT(s.rms_fitted, 1.0e-4) << s.name;
    EXPECT_GT(s.rms_initial, 3.0 * s.rms_fitted) << s.name;
  }
}

TEST(Identification, RecoversTheHandFromAQuantisedNoisyLog) {
  const Scenario real = truth();
  const LoggedRun log = simulate_logged_run(real);
  const Scenario start =
      perturbed(real, {{"human.stiffness", 0.7}, {"human.damping", 1.4}, {"human.inertia", 0.6}});
  const auto p = parameters(start, {"human.stiffness", "human.damping", "human.inertia"});
  const IdentificationResult r = identify(start, log, p);
  ASSERT_TRUE(r.solver.converged) << r.solver.message;
  ASSERT_NO_FATAL_FAILURE(expect_complete(r, p));
  for (const ParameterEstimate& e : r.estimates) {
    const double truth_value = value(real, e.parameter.path);
    EXPECT_EQ(e.identifiability, Identifiability::kIdentified) << e.parameter.path << e.reason;
    EXPECT_NEAR(e.estimate, truth_value, 0.01 * truth_value) << e.parameter.path;
    EXPECT_LT(e.interval_upper - e.interval_lower, 0.02 * truth_value) << e.parameter.path;
    EXPECT_GT(e.effect_counts, 1.0) << e.parameter.path;
  }
}

TEST(Identification, EncodersThatReadTheNearestCountAreFitWhenTheScenarioSaysSo) {
  // A log from encoders that read the nearest count is half a count above a flooring one's, on
  // average. Told so (sensors.encoder_reading = nearest), the fit recovers the hand as from a
  // flooring log; assuming floor, it fits worse and moves the estimates.
  Scenario real = truth();
  set_field(real, "sensors.encoder_reading", "nearest");
  const LoggedRun log = simulate_logged_run(real);
  const std::vector<std::pair<std::string, double>> off = {
      {"human.stiffness", 0.7}, {"human.damping", 1.4}, {"human.inertia", 0.6}};
  const std::vector<std::string> specs = {"human.stiffness", "human.damping", "human.inertia"};

  const Scenario told = perturbed(real, off);
  const IdentificationResult right = identify(told, log, parameters(told, specs));
  ASSERT_TRUE(right.solver.converged) << right.solver.message;
  ASSERT_NO_FATAL_FAILURE(expect_complete(right, parameters(told, specs)));
  Scenario assumed = told;
  set_field(assumed, "sensors.encoder_reading", "floor");
  const IdentificationResult wrong = identify(assumed, log, parameters(assumed, specs));
  ASSERT_TRUE(wrong.solver.converged) << wrong.solver.message;
  ASSERT_NO_FATAL_FAILURE(expect_complete(wrong, parameters(assumed, specs)));

  // Measured when this was written: K 7.99975 in [7.99903, 8.00047] told, 7.99286 in
  // [7.99143, 7.99429] assuming floor; B and J alike; residual 9.2e-5 against 1.8e-4 rad.
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const ParameterEstimate& e = right.estimates[i];
    const ParameterEstimate& biased = wrong.estimates[i];
    const double truth_value = value(real, specs[i]);
    EXPECT_EQ(e.identifiability, Identifiability::kIdentified) << specs[i] << e.reason;
    EXPECT_NEAR(e.estimate, truth_value, 0.01 * truth_value) << specs[i];
    EXPECT_LE(e.interval_lower, truth_value) << specs[i];
    EXPECT_GE(e.interval_upper, truth_value) << specs[i];
    EXPECT_TRUE(biased.interval_upper < truth_value || biased.interval_lower > truth_value)
        << specs[i] << ": the half-count offset, absorbed, moves the interval off the truth";
  }
  for (std::size_t k = 0; k < right.signals.size(); ++k) {
    EXPECT_LT(right.signals[k].rms_fitted, 1.0e-4) << right.signals[k].name;
    EXPECT_LT(right.signals[k].rms_fitted, 0.6 * wrong.signals[k].rms_fitted)
        << right.signals[k].name;
  }
}

TEST(Identification, HandInertiaOfALinkThatNeverMovesIsNotGivenANumber) {
  // The hand holds the link rigidly (K = 10^4 Nm/rad): the link moves less than one encoder
  // count, so nothing in the log depends on the hand's inertia; the spring still is.
  Scenario real = truth();
  set_field(real, "human.stiffness", "10000");
  const LoggedRun log = simulate_logged_run(real);
  const Scenario start = perturbed(real, {{"plant.spring_stiffness", 1.2}, {"human.inertia", 2.0}});
  const auto p = parameters(start, {"plant.spring_stiffness", "human.inertia"});
  const IdentificationResult r = identify(start, log, p);
  ASSERT_TRUE(r.solver.converged) << r.solver.message;
  ASSERT_NO_FATAL_FAILURE(expect_complete(r, p));
  EXPECT_EQ(r.estimates[0].identifiability, Identifiability::kIdentified) << r.estimates[0].reason;
  EXPECT_NEAR(r.estimates[0].estimate, 1.2, 0.012);
  EXPECT_EQ(r.estimates[1].identifiability, Identifiability::kBelowResolution)
      << r.estimates[1].reason;
  EXPECT_LT(r.estimates[1].effect_counts, 1.0);
  EXPECT_TRUE(std::isnan(r.estimates[1].standard_error));
  // Not written as if it were known: identified.yaml keeps the starting value.
  EXPECT_EQ(get_field(r.identified, "human.inertia"), get_field(start, "human.inertia"));
}

TEST(Identification, ARunWithoutMotionIdentifiesNothing) {
  Scenario real = truth();
  set_field(real, "reference.kind", "zero");
  set_field(real, "sensors.angle_noise", "0");
  const LoggedRun log = simulate_logged_run(real);
  const auto p = parameters(real, {"human.inertia", "plant.motor_inertia"});
  const IdentificationResult r = identify(real, log, p);
  ASSERT_NO_FATAL_FAILURE(expect_complete(r, p));
  for (const ParameterEstimate& e : r.estimates) {
    EXPECT_EQ(e.identifiability, Identifiability::kNoEffect) << e.parameter.path;
    EXPECT_TRUE(std::isnan(e.standard_error));
  }
}

TEST(Identification, RejectsALogOfAnotherRate) {
  const Scenario real = truth();
  const LoggedRun log = simulate_logged_run(real);
  Scenario other = real;
  set_field(other, "sim.control_rate", "1000");
  const auto p = parameters(other, {"human.inertia"});
  EXPECT_THROW((void)identify(other, log, p), ConfigError);
}

TEST(Identification, RefusesALogWithAnAbsurdSampleNamingTheRow) {
  const Scenario real = truth();
  const auto p = parameters(real, {"plant.spring_stiffness"});
  // One command of 1e308 Nm among 6000 sane ones; one encoder that jumps a radian.
  for (const auto& [quantity, spoil] : std::vector<std::pair<std::string, void (*)(LoggedRun&)>>{
           {"row 1234 tau_m = 1e+308 Nm, beyond +-25 Nm",
            [](LoggedRun& log) { log.tau_m[1234] = 1e308; }},
           {"row 1234 theta_h = ", [](LoggedRun& log) { log.theta_h[1234] += 1.0; }}}) {
    LoggedRun log = simulate_logged_run(real);
    spoil(log);
    try {
      (void)identify(real, log, p);
      ADD_FAILURE() << "accepted a log with " << quantity;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(quantity), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("of 6000 refused"), std::string::npos) << e.what();
    }
  }
}

TEST(Identification, LeavesAnEncoderGlitchOutOfTheFitInsteadOfFittingIt) {
  const Scenario real = truth();
  LoggedRun log = simulate_logged_run(real);
  // Two glitched readings of 0.02 rad (64 counts): plausible as steps, absurd as residuals.
  log.theta_h[2000] += 0.02;
  log.theta_m[4000] -= 0.02;
  const Scenario start =
      perturbed(real, {{"plant.spring_stiffness", 1.3}, {"human.stiffness", 0.7}});
  const auto p = parameters(start, {"plant.spring_stiffness", "human.stiffness"});
  const IdentificationResult r = identify(start, log, p);
  ASSERT_TRUE(r.solver.converged) << r.solver.message;
  ASSERT_EQ(r.outliers.size(), 2u);
  EXPECT_EQ(r.outliers[0].signal, "theta_m");
  EXPECT_EQ(r.outliers[0].row, 4000u);
  EXPECT_EQ(r.outliers[1].signal, "theta_h");
  EXPECT_EQ(r.outliers[1].row, 2000u);
  ASSERT_EQ(r.estimates.size(), 2u);
  for (const ParameterEstimate& e : r.estimates) {
    const double truth_value = value(real, e.parameter.path);
    // The truth lies inside the 95 % interval, as without the glitches.
    EXPECT_LE(e.interval_lower, truth_value) << e.parameter.path;
    EXPECT_GE(e.interval_upper, truth_value) << e.parameter.path;
  }
}

TEST(Identification, AGlitchFreeLogLeavesNothingOut) {
  const Scenario real = truth();
  const auto p = parameters(real, {"plant.spring_stiffness", "human.stiffness"});
  const IdentificationResult r = identify(real, simulate_logged_run(real), p);
  ASSERT_TRUE(r.solver.converged) << r.solver.message;
  EXPECT_TRUE(r.outliers.empty()) << r.outliers.size() << " left out, first row "
                                  << r.outliers.front().row;
}

}  // namespace
}  // namespace seaforce
