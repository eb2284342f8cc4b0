// The robust tuner on small problems: it beats the start on held-out samples, never chooses an
// infeasible candidate (a broken limit, an analytic rejection), gives the same result for the
// same seed whatever the thread count, and rejects bad specs naming the option.

#include "seaforce/tune/tuner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

// ILA holding a hand for 0.5 s at 3 kHz on a 10 Hz reference: a few milliseconds a run.
TuneSpec small_ila_problem() {
  TuneSpec spec;
  spec.controller = "ila";
  spec.overrides = {"sim.duration=0.5", "human.schedule=held", "reference.frequency=10"};
  spec.parameters = {"controller.boundary_layer=5:40"};
  spec.monte_carlo = 4;
  spec.perturbations = {"human.stiffness=50%", "human.inertia=50%", "plant.torque_constant=5%"};
  spec.seed = 3;
  spec.budget = 12;
  return spec;
}

TEST(Tuner, TunedBeatsTheStartOnHeldOutSamples) {
  const Tuner tuner(ScenarioBuilder{}, small_ila_problem());
  const TuneResult r = tuner.run();
  ASSERT_TRUE(r.best.has_value());
  EXPECT_LE(r.evaluations.size(), 12u);
  EXPECT_EQ(r.held_out_seed, 4u);
  ASSERT_TRUE(r.held_out_start.feasible);
  ASSERT_TRUE(r.held_out_tuned.feasible);
  // The error shrinks with the layer (alpha = g k/Jm / Phi): the tuner moves Phi down and the
  // held-out error by far more than the sample spread.
  EXPECT_LT(r.evaluations[*r.best].outcome.values[0], 20.0);
  EXPECT_LT(r.held_out_tuned.objective, 0.8 * r.held_out_start.objective);
  // The evaluation log: the start first, the best-so-far never worse than any earlier feasible.
  EXPECT_EQ(r.evaluations.front().outcome.values[0], 20.0);
  for (std::size_t i = 1; i < r.evaluations.size(); ++i) {
    EXPECT_LE(r.evaluations[i].best_so_far, r.evaluations[i - 1].best_so_far);
  }
}

TEST(Tuner, CandidatesBreakingALimitAreNeverChosen) {
  // A chattering budget between the start's and the smallest layer's: the lowest errors are
  // then infeasible and the choice must respect the budget on every sample.
  TuneSpec spec = small_ila_problem();
  const Tuner free_tuner(ScenarioBuilder{}, spec);
  const CandidateOutcome at_start = free_tuner.evaluate(std::vector<double>{20.0}, spec.seed);
  spec.metric = "chattering.rms_above_cutoff";
  const Tuner chattering(ScenarioBuilder{}, spec);
  const double start_chattering =
      chattering.evaluate(std::vector<double>{20.0}, spec.seed).objective;
  const double thin_chattering = chattering.evaluate(std::vector<double>{5.0}, spec.seed).objective;
  ASSERT_LT(start_chattering, thin_chattering);
  const double budget = 0.5 * (start_chattering + thin_chattering);

  spec = small_ila_problem();
  spec.limits = {"chattering.rms_above_cutoff<=" + std::to_string(budget)};
  const Tuner tuner(ScenarioBuilder{}, spec);
  const TuneResult r = tuner.run();
  ASSERT_TRUE(r.best.has_value());
  const TuneEvaluation& best = r.evaluations[*r.best];
  EXPECT_TRUE(best.outcome.feasible);
  std::size_t infeasible_and_better = 0;
  for (const TuneEvaluation& e : r.evaluations) {
    if (e.outcome.feasible) {
      EXPECT_GE(e.outcome.objective, best.outcome.objective);
      continue;
    }
    EXPECT_NE(e.outcome.infeasible_reason.find("limit chattering.rms_above_cutoff"),
              std::string::npos)
        << e.outcome.infeasible_reason;
    double mean = 0.0;
    for (const double v : e.outcome.sample_values) mean += v / 4.0;
    if (mean < best.outcome.objective) ++infeasible_and_better;
  }
  // The limit did bite: some rejected candidates tracked better than the choice.
  EXPECT_GT(infeasible_and_better, 0u);
  EXPECT_LT(best.outcome.objective, at_start.objective);
}

TEST(Tuner, AnalyticallyRejectedCandidatesAreNotSimulatedNorChosen) {
  // ILAR at psi = 0.3: the k_r window ends at about 0.106 s/Nm, so most of 0..0.4 is rejected
  // by Eq. (25) before any simulation.
  TuneSpec spec = small_ila_problem();
  spec.controller = "ilar";
  spec.overrides.push_back("controller.resonator.damping=0.3");
  spec.overrides.push_back("controller.resonator.gain=0.05");
  spec.overrides.push_back("controller.resonator.frequency=10");
  spec.parameters = {"controller.resonator.gain=0:0.4"};
  const TuneResult r = Tuner(ScenarioBuilder{}, spec).run();
  ASSERT_TRUE(r.best.has_value());
  std::size_t rejected = 0;
  for (const TuneEvaluation& e : r.evaluations) {
    if (e.outcome.infeasible_reason.rfind("analytic:", 0) != 0) continue;
    ++rejected;
    EXPECT_FALSE(e.outcome.simulated);
    EXPECT_EQ(e.outcome.samples, 0u);
    EXPECT_NE(*r.best, e.index);
  }
  EXPECT_GT(rejected, 0u);
  EXPECT_LT(r.evaluations[*r.best].outcome.values[0], 0.106);
}

TEST(Tuner, SameSeedGivesTheSameResultWhateverTheThreads) {
  TuneSpec spec = small_ila_problem();
  spec.parameters.push_back("controller.switching_gain=0.3:0.8");
  spec.budget = 18;  // three generations of six
  spec.threads = 1;
  const TuneResult a = Tuner(ScenarioBuilder{}, spec).run();
  spec.threads = 2;
  const TuneResult b = Tuner(ScenarioBuilder{}, spec).run();
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  for (std::size_t i = 0; i < a.evaluations.size(); ++i) {
    EXPECT_EQ(a.evaluations[i].outcome.values, b.evaluations[i].outcome.values) << i;
    EXPECT_EQ(a.evaluations[i].outcome.sample_values, b.evaluations[i].outcome.sample_values);
  }
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.held_out_tuned.objective, b.held_out_tuned.objective);
  // Another seed searches differently.
  spec.seed = 9;
  const TuneResult c = Tuner(ScenarioBuilder{}, spec).run();
  EXPECT_NE(a.evaluations[1].outcome.values, c.evaluations[1].outcome.values);
}

// What a cluster does with a generation: evaluates each candidate, here in reverse order, and
// hands the outcomes back in the candidates' order.
struct CountingBatches {
  const Tuner* tuner = nullptr;
  std::vector<std::size_t> sizes;
  std::vector<std::uint64_t> seeds;

  std::vector<CandidateOutcome> operator()(const std::vector<std::vector<double>>& candidates,
                                           std::uint64_t seed) {
    sizes.push_back(candidates.size());
    seeds.push_back(seed);
    std::vector<CandidateOutcome> out(candidates.size());
    for (std::size_t i = candidates.size(); i-- > 0;) out[i] = tuner->evaluate(candidates[i], seed);
    return out;
  }
};

void expect_same_outcome(const CandidateOutcome& a, const CandidateOutcome& b,
                         const std::string& what) {
  EXPECT_EQ(a.values, b.values) << what;
  EXPECT_EQ(a.feasible, b.feasible) << what;
  EXPECT_EQ(a.infeasible_reason, b.infeasible_reason) << what;
  EXPECT_EQ(a.sample_values, b.sample_values) << what;
  EXPECT_TRUE(a.objective == b.objective || (std::isnan(a.objective) && std::isnan(b.objective)))
      << what;
}

TEST(Tuner, BatchedGenerationsGiveTheLocalResult) {
  // Two parameters (population 6) and three (population 7, an odd number of normal draws per
  // generation), with analytic rejections in the second.
  TuneSpec two = small_ila_problem();
  two.parameters.push_back("controller.switching_gain=0.3:0.8");
  two.budget = 18;
  TuneSpec three = small_ila_problem();
  three.controller = "ilar";
  three.overrides.push_back("controller.resonator.damping=0.3");
  three.overrides.push_back("controller.resonator.gain=0.05");
  three.overrides.push_back("controller.resonator.frequency=10");
  three.parameters = {"controller.resonator.gain=0:0.4", "controller.boundary_layer=5:40",
                      "controller.switching_gain=0.3:0.8"};
  three.monte_carlo = 2;
  three.budget = 21;
  for (const TuneSpec& spec : {two, three}) {
    const Tuner tuner(ScenarioBuilder{}, spec);
    const TuneResult local = tuner.run();
    CountingBatches batches{&tuner, {}, {}};
    std::vector<std::size_t> seen;
    const TuneResult batched =
        tuner.run_batched([&](const std::vector<std::vector<double>>& c,
                              std::uint64_t seed) { return batches(c, seed); },
                          [&](const TuneEvaluation& e) { seen.push_back(e.index); });
    ASSERT_EQ(batched.evaluations.size(), local.evaluations.size());
    for (std::size_t i = 0; i < local.evaluations.size(); ++i) {
      expect_same_outcome(batched.evaluations[i].outcome, local.evaluations[i].outcome,
                          "evaluation " + std::to_string(i));
      EXPECT_EQ(seen[i], i);
    }
    EXPECT_EQ(batched.best, local.best);
    expect_same_outcome(batched.held_out_start, local.held_out_start, "held-out start");
    expect_same_outcome(batched.held_out_tuned, local.held_out_tuned, "held-out tuned");
    // One batch per generation on the training seed, then start and choice on the held-out one.
    const std::size_t generations = local.evaluations.size() / tuner.population();
    ASSERT_EQ(batches.sizes.size(), generations + 1);
    for (std::size_t g = 0; g < generations; ++g) {
      EXPECT_EQ(batches.sizes[g], tuner.population());
      EXPECT_EQ(batches.seeds[g], spec.seed);
    }
    EXPECT_EQ(batches.sizes.back(), local.best ? 2u : 1u);
    EXPECT_EQ(batches.seeds.back(), tuner.held_out_seed());
  }
}

void expect_identical_outcome(const CandidateOutcome& a, const CandidateOutcome& b,
                              const std::string& what) {
  expect_same_outcome(a, b, what);
  EXPECT_EQ(a.simulated, b.simulated) << what;
  EXPECT_EQ(a.samples, b.samples) << what;
  EXPECT_EQ(a.diverged, b.diverged) << what;
  EXPECT_EQ(a.limit_violation, b.limit_violation) << what;
}

// One candidate's samples split over several workers: the pieces, combined in order, are the
// whole evaluation, for a feasible candidate and for one that breaks a limit on some samples;
// a candidate rejected before simulating is rejected by rejection() alone.
TEST(Tuner, SplitSamplesCombineToTheWholeCandidate) {
  TuneSpec spec = small_ila_problem();
  const Tuner tuner(ScenarioBuilder{}, spec);
  const std::vector<double> start{20.0};
  const double mean_rms = tuner.evaluate(start, spec.seed).objective;
  ASSERT_TRUE(std::isfinite(mean_rms));
  spec.limits = {"whole_run.rms<=" + std::to_string(mean_rms)};  // broken on some samples
  const Tuner limited(ScenarioBuilder{}, spec);
  ASSERT_EQ(limited.samples_per_candidate(), 4u);
  for (const Tuner* t : {&tuner, &limited}) {
    const CandidateOutcome whole = t->evaluate(start, spec.seed);
    EXPECT_FALSE(t->rejection(start, spec.seed).has_value());
    std::vector<SampleOutcome> pieces;
    for (const auto& [first, count] : {std::pair<std::size_t, std::size_t>{0, 1}, {1, 2}, {3, 1}}) {
      const std::vector<SampleOutcome> part = t->simulate_samples(start, spec.seed, first, count);
      ASSERT_EQ(part.size(), count);
      pieces.insert(pieces.end(), part.begin(), part.end());
    }
    expect_identical_outcome(t->combine(start, pieces), whole, "split");
  }
  EXPECT_FALSE(limited.evaluate(start, spec.seed).feasible);
  EXPECT_GT(limited.evaluate(start, spec.seed).limit_violation, 0.0);

  // Eq. (25) rejects k_r = 0.3 at psi = 0.3 (the window ends near 0.106 s/Nm).
  TuneSpec ilar = small_ila_problem();
  ilar.controller = "ilar";
  ilar.overrides.push_back("controller.resonator.damping=0.3");
  ilar.overrides.push_back("controller.resonator.frequency=10");
  ilar.parameters = {"controller.resonator.gain=0:0.4"};
  const Tuner rejecting(ScenarioBuilder{}, ilar);
  const std::vector<double> high_gain{0.3};
  const std::optional<CandidateOutcome> rejected = rejecting.rejection(high_gain, ilar.seed);
  ASSERT_TRUE(rejected.has_value());
  expect_identical_outcome(*rejected, rejecting.evaluate(high_gain, ilar.seed), "rejected");

  EXPECT_THROW((void)tuner.simulate_samples(start, spec.seed, 3, 2), ConfigError);
  std::vector<SampleOutcome> three = tuner.simulate_samples(start, spec.seed, 0, 3);
  EXPECT_THROW((void)tuner.combine(start, three), ConfigError);
  three.push_back(three.back());
  three.back().limit_values.push_back(0.0);  // a limit the problem does not have
  EXPECT_THROW((void)tuner.combine(start, three), ConfigError);
}

TEST(Tuner, ABatchThatReturnsOtherCandidatesIsRefused) {
  const Tuner tuner(ScenarioBuilder{}, small_ila_problem());
  const auto shuffled = [&](const std::vector<std::vector<double>>& c, std::uint64_t seed) {
    std::vector<CandidateOutcome> out;
    for (std::size_t i = c.size(); i-- > 0;) out.push_back(tuner.evaluate(c[i], seed));
    return out;
  };
  EXPECT_THROW((void)tuner.run_batched(shuffled), std::runtime_error);
  const auto short_batch = [&](const std::vector<std::vector<double>>& c, std::uint64_t seed) {
    return std::vector<CandidateOutcome>{tuner.evaluate(c[0], seed)};
  };
  EXPECT_THROW((void)tuner.run_batched(short_batch), std::runtime_error);
}

TEST(Tuner, BadSpecsAreRejectedNamingTheOption) {
  const auto message = [](TuneSpec spec) {
    try {
      (void)Tuner(ScenarioBuilder{}, spec);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  TuneSpec spec = small_ila_problem();
  spec.parameters = {"controller.boundary_layr=5:40"};
  EXPECT_NE(message(spec).find("did you mean 'controller.boundary_layer'"), std::string::npos);
  spec.parameters = {"controller.boundary_layer=25:40"};
  EXPECT_NE(message(spec).find("the start value controller.boundary_layer = 20 is outside"),
            std::string::npos);
  spec.parameters = {"controller.boundary_layer=40:5"};
  EXPECT_NE(message(spec).find("must be below HI"), std::string::npos);
  spec.parameters = {"controller.boundary_layer=-5:40"};
  EXPECT_NE(message(spec).find("-5 is not allowed"), std::string::npos);
  spec = small_ila_problem();
  spec.budget = 11;
  EXPECT_NE(message(spec).find("--budget 11 is out of range: allowed 12"), std::string::npos);
  spec = small_ila_problem();
  spec.held_out_seed = spec.seed;
  EXPECT_NE(message(spec).find("--held-out-seed"), std::string::npos);
  spec = small_ila_problem();
  spec.metric = "whole_run.rmss";
  EXPECT_NE(message(spec).find("--metric 'whole_run.rmss': unknown metric"), std::string::npos);
  spec = small_ila_problem();
  spec.limits = {"effort.rms<0.1"};
  EXPECT_NE(message(spec).find("--limit 'effort.rms<0.1'"), std::string::npos);
  spec = small_ila_problem();
  spec.parameters = {"human.stiffness=1:100"};
  EXPECT_NE(message(spec).find("also perturbed"), std::string::npos);
}

TEST(TuneObjective, StatisticsFollowTheMetricsDirection) {
  const std::vector<double> v = {4.0, 1.0, 3.0, 2.0, 5.0};
  EXPECT_DOUBLE_EQ(sample_statistic(v, TuneStatistic::kMean, false), 3.0);
  EXPECT_DOUBLE_EQ(sample_statistic(v, TuneStatistic::kWorst, false), 5.0);
  EXPECT_DOUBLE_EQ(sample_statistic(v, TuneStatistic::kWorst, true), 1.0);
  EXPECT_DOUBLE_EQ(sample_statistic(v, TuneStatistic::kP95, false), 4.8);  // 1 + 0.95 * 4
  EXPECT_DOUBLE_EQ(sample_statistic(v, TuneStatistic::kP95, true), 1.2);
  EXPECT_TRUE(
      std::isnan(sample_statistic(std::vector<double>{1.0, kNaN}, TuneStatistic::kMean, false)));
  const MetricLimit l = parse_metric_limit("chattering.rms_above_cutoff <= 0.05");
  EXPECT_EQ(l.metric, "chattering.rms_above_cutoff");
  EXPECT_TRUE(l.holds(0.05));
  EXPECT_FALSE(l.holds(0.06));
  EXPECT_FALSE(l.holds(kNaN));
  EXPECT_TRUE(parse_metric_limit("sliding.inside_boundary>=0.99").holds(1.0));
  const TunedParameter p = parse_tuned_parameter("controller.resonator.gain=0.01:1:log");
  EXPECT_NEAR(p.from_unit(0.5), 0.1, 1e-12);
  EXPECT_NEAR(p.to_unit(0.1), 0.5, 1e-12);
}

}  // namespace
}  // namespace seaforce
