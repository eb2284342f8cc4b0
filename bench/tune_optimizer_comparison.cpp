// The optimiser comparison of docs/tuning.md (section 7): NLopt's BOBYQA, Sbplx, COBYLA and CRS2
// followed by BOBYQA against the tuner's pagmo CMA-ES, on one robust ILAR problem, each with the
// same objective and penalties (Tuner::evaluate on the training seed) and the same budget.
// Prints per seed: candidates used, best training objective, its held-out objective, and the
// candidates each method needed to reach 0.016, 0.015 and 0.014 Nm (-1: never).
//
//   build/bench/tune_optimizer_comparison [BUDGET]     (default 42)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlopt.hpp>
#include <string>
#include <utility>
#include <vector>

#include "seaforce/tune/tuner.hpp"

namespace {

using seaforce::CandidateOutcome;
using seaforce::Tuner;

// What the tuner ranks (src/tune/tuner.cpp): the objective, or a graded penalty.
double ranked(const CandidateOutcome& c) {
  if (c.feasible) return c.objective;
  if (!c.simulated) return 3.0e6;
  if (c.diverged > 0)
    return 2.0e6 + static_cast<double>(c.diverged) / static_cast<double>(c.samples);
  return 1.0e6 + std::min(c.limit_violation, 1.0e5);
}

struct Run {
  const Tuner* tuner = nullptr;
  std::vector<double> best_values;
  double best = NAN;
  std::vector<double> best_so_far;  // after each candidate
};

double objective(const std::vector<double>& unit, std::vector<double>& /*gradient*/, void* data) {
  Run& run = *static_cast<Run*>(data);
  std::vector<double> values(unit.size());
  for (std::size_t i = 0; i < unit.size(); ++i) {
    values[i] = run.tuner->parameters()[i].from_unit(unit[i]);
  }
  const CandidateOutcome c = run.tuner->evaluate(values, run.tuner->spec().seed);
  if (c.feasible && !(c.objective >= run.best)) {
    run.best = c.objective;
    run.best_values = values;
  }
  run.best_so_far.push_back(run.best);
  return ranked(c);
}

void report(const char* name, const Run& run) {
  const CandidateOutcome held = run.tuner->evaluate(run.best_values, run.tuner->held_out_seed());
  std::printf("  %-20s %3zu candidates, training %.5g, held-out %.5g%s", name,
              run.best_so_far.size(), run.best, held.objective,
              held.feasible ? "" : " (limit broken on a held-out sample)");
  for (const double target : {0.016, 0.015, 0.014}) {
    long hit = -1;
    for (std::size_t i = 0; i < run.best_so_far.size() && hit < 0; ++i) {
      if (run.best_so_far[i] <= target) hit = static_cast<long>(i + 1);
    }
    std::printf(", %.3g: %ld", target, hit);
  }
  std::printf("\n");
}

void nlopt_local(nlopt::algorithm algorithm, Run& run, std::vector<double> start, int budget) {
  nlopt::opt o(algorithm, static_cast<unsigned>(start.size()));
  o.set_lower_bounds(0.0);
  o.set_upper_bounds(1.0);
  o.set_min_objective(objective, &run);
  o.set_maxeval(budget);
  double value = 0.0;
  try {
    (void)o.optimize(start, value);
  } catch (const std::exception&) {
    // NLopt throws on roundoff-limited stops; the best candidate is recorded already.
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int budget = argc > 1 ? std::atoi(argv[1]) : 42;
  for (const unsigned seed : {1u, 2u, 3u}) {
    seaforce::TuneSpec spec;
    spec.controller = "ilar";
    spec.parameters = {"controller.resonator.gain=0:0.4", "controller.resonator.damping=0.2:1",
                       "controller.boundary_layer=5:40"};
    spec.monte_carlo = 16;
    spec.perturbations = {"human.stiffness=50%",       "human.damping=50%",
                          "human.inertia=50%",         "human.release_time=20%",
                          "plant.spring_stiffness=5%", "plant.torque_constant=5%",
                          "plant.motor_inertia=5%"};
    spec.limits = {"chattering.rms_above_cutoff<=0.012"};
    spec.seed = seed;
    spec.budget = static_cast<std::size_t>(budget);
    const Tuner tuner(seaforce::ScenarioBuilder{}, spec);
    std::vector<double> start(tuner.parameters().size());
    for (std::size_t i = 0; i < start.size(); ++i) {
      start[i] = tuner.parameters()[i].to_unit(tuner.start()[i]);
    }
    std::printf("seed %u\n", seed);
    const std::pair<nlopt::algorithm, const char*> locals[] = {{nlopt::LN_BOBYQA, "nlopt bobyqa"},
                                                               {nlopt::LN_SBPLX, "nlopt sbplx"},
                                                               {nlopt::LN_COBYLA, "nlopt cobyla"}};
    for (const auto& [algorithm, name] : locals) {
      Run run{&tuner, {}, NAN, {}};
      nlopt_local(algorithm, run, start, budget);
      report(name, run);
    }
    {
      Run run{&tuner, {}, NAN, {}};
      nlopt::srand(seed);
      nlopt::opt global(nlopt::GN_CRS2_LM, static_cast<unsigned>(start.size()));
      global.set_lower_bounds(0.0);
      global.set_upper_bounds(1.0);
      global.set_min_objective(objective, &run);
      global.set_maxeval(budget / 2);
      std::vector<double> x = start;
      double value = 0.0;
      try {
        (void)global.optimize(x, value);
      } catch (const std::exception&) {
      }
      if (!run.best_values.empty()) {
        for (std::size_t i = 0; i < x.size(); ++i) {
          x[i] = tuner.parameters()[i].to_unit(run.best_values[i]);
        }
      }
      nlopt_local(nlopt::LN_BOBYQA, run, x, budget - static_cast<int>(run.best_so_far.size()));
      report("nlopt crs2 + bobyqa", run);
    }
    const seaforce::TuneResult r = tuner.run();
    Run run{&tuner, {}, NAN, {}};
    for (const seaforce::TuneEvaluation& e : r.evaluations)
      run.best_so_far.push_back(e.best_so_far);
    run.best = r.evaluations[*r.best].outcome.objective;
    run.best_values = r.evaluations[*r.best].outcome.values;
    report("pagmo cma-es (tuner)", run);
  }
}
