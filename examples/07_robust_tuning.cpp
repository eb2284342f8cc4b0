// Example 07: robust tuning with the library. The boundary layer Phi and the switching gain g of
// ILA, tuned for the mean whole-run RMS error over 6 Monte Carlo hands and motors (hand stiffness
// and inertia +-50 %, torque constant +-5 %) under a chattering budget every sample must keep,
// then judged on 6 held-out samples. The same search is run a second time with each generation's
// candidates evaluated at once, one thread per candidate (as a cluster would, see
// 07_robust_tuning.py), and gives the same numbers.
//
//   build/examples/07_robust_tuning [configs/sine_hold_release.yaml]

#include <cstdio>
#include <future>
#include <string>
#include <vector>

#include "seaforce/tune/tuner.hpp"

int main(int argc, char** argv) {
  using namespace seaforce;
  const std::string config =
      argc > 1 ? argv[1] : std::string(SEAFORCE_EXAMPLES_CONFIG_DIR) + "/sine_hold_release.yaml";
  ScenarioBuilder base;
  base.merge_file(config);
  TuneSpec spec;
  spec.controller = "ila";
  spec.overrides = {"sim.duration=1.5", "human.release_time=0.75"};
  spec.parameters = {"controller.boundary_layer=5:40", "controller.switching_gain=0.2:1.0"};
  spec.monte_carlo = 6;
  spec.perturbations = {"human.stiffness=50%", "human.inertia=50%", "plant.torque_constant=5%"};
  spec.limits = {"chattering.rms_above_cutoff<=0.006"};
  spec.budget = 24;
  const Tuner tuner(base, spec);
  const TuneResult r = tuner.run();
  if (!r.tuned_is_trustworthy()) {
    std::printf("no usable choice\n");
    return 1;
  }

  std::size_t feasible = 0;
  for (const TuneEvaluation& e : r.evaluations) feasible += e.outcome.feasible ? 1 : 0;
  const CandidateOutcome& best = r.evaluations[*r.best].outcome;
  std::printf("%zu candidates (CMA-ES, %zu x %zu generations), %zu within the chattering budget\n",
              r.evaluations.size(), r.population, r.generations + 1, feasible);
  for (std::size_t i = 0; i < tuner.parameters().size(); ++i) {
    std::printf("  %s: start %.4g, tuned %.4g\n", tuner.parameters()[i].key.c_str(), r.start[i],
                best.values[i]);
  }
  std::printf("whole_run.rms mean [1e-3 Nm]   training (seed %llu)   held-out (seed %llu)\n",
              static_cast<unsigned long long>(spec.seed),
              static_cast<unsigned long long>(r.held_out_seed));
  std::printf("  start %26.3f %20.3f\n", 1e3 * r.evaluations.front().outcome.objective,
              1e3 * r.held_out_start.objective);
  std::printf("  tuned %26.3f %20.3f\n", 1e3 * best.objective, 1e3 * r.held_out_tuned.objective);
  std::printf("  held-out change: %+.1f %%\n",
              100.0 * (r.held_out_tuned.objective / r.held_out_start.objective - 1.0));

  // Each generation at once, one thread per candidate (each running its samples on one thread).
  TuneSpec single = spec;
  single.threads = 1;
  const Tuner worker(base, single);
  const TuneResult batched = tuner.run_batched(
      [&worker](const std::vector<std::vector<double>>& candidates, std::uint64_t seed) {
        std::vector<std::future<CandidateOutcome>> running;
        for (const std::vector<double>& c : candidates) {
          running.push_back(std::async(std::launch::async,
                                       [&worker, &c, seed] { return worker.evaluate(c, seed); }));
        }
        std::vector<CandidateOutcome> outcomes;
        for (std::future<CandidateOutcome>& f : running) outcomes.push_back(f.get());
        return outcomes;
      });
  bool same = batched.evaluations.size() == r.evaluations.size() && batched.best == r.best &&
              batched.held_out_tuned.objective == r.held_out_tuned.objective;
  for (std::size_t i = 0; same && i < r.evaluations.size(); ++i) {
    same = batched.evaluations[i].outcome.values == r.evaluations[i].outcome.values &&
           batched.evaluations[i].outcome.sample_values == r.evaluations[i].outcome.sample_values;
  }
  std::printf(
      "a generation at a time, one thread per candidate: the same %zu candidates and "
      "objectives: %s\n",
      batched.evaluations.size(), same ? "yes" : "NO");
  return same ? 0 : 1;
}
