// A user's program built against the installed package's optimiser components, one header of
// each installed folder and a run of each library, so that a header or a library the package
// misses fails here:
//   1. seaforce::identification  the spring stiffness fitted to a simulated log of the scenario
//                                 (argv[1]) from a start 30 % off: within 1 % of the truth
//   2. seaforce::tune            a two-generation CMA-ES search on the switching gain: the best
//                                 candidate is feasible and no worse than the start
//   3. seaforce::calibration     a BOBYQA fit of the motor friction and the acceleration filter
//                                 to an RMS error target: a finite fit, no costlier than the
//                                 shipped model
// Exits 0 when every check holds, else prints the failed one and exits 1.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <seaforce/calibration/calibrator.hpp>
#include <seaforce/config/scenario_builder.hpp>
#include <seaforce/config/scenario_yaml.hpp>
#include <seaforce/identification/identification.hpp>
#include <seaforce/identification/simulated_log.hpp>
#include <seaforce/tune/tuner.hpp>
#include <vector>

#include "consumer_check.hpp"

namespace {

using consumer::check;

void identification(const seaforce::Scenario& truth) {
  const seaforce::LoggedRun log = seaforce::simulate_logged_run(truth);
  seaforce::Scenario start = truth;
  start.plant.spring_stiffness = 1.3 * truth.plant.spring_stiffness;
  const std::vector<seaforce::FittedParameter> parameters = {
      seaforce::fitted_parameter(start, "plant.spring_stiffness=0.5:2")};
  const seaforce::IdentificationResult r = seaforce::identify(start, log, parameters);
  const double k = r.estimates.at(0).estimate;
  std::printf("identification: k = %.5f Nm/rad (truth %.5f), %s\n", k, truth.plant.spring_stiffness,
              r.solver.termination.c_str());
  check(r.solver.converged, "the identification converged");
  check(std::abs(k / truth.plant.spring_stiffness - 1.0) < 0.01,
        "the identified spring stiffness is within 1 % of the truth");
}

void tuning(const std::filesystem::path& scenario_file) {
  seaforce::ScenarioBuilder base;
  base.merge_file(scenario_file);
  seaforce::TuneSpec spec;
  spec.parameters = {"controller.switching_gain=0.1:1"};
  spec.budget = 12;  // the least the tuner takes: two CMA-ES generations
  spec.threads = 1;
  const seaforce::Tuner tuner(base, spec);
  const seaforce::TuneResult r = tuner.run();
  check(r.best.has_value(), "the tuner found a feasible candidate");
  if (!r.best) return;
  const double start = r.evaluations.at(0).outcome.objective;
  const double best = r.evaluations.at(*r.best).outcome.objective;
  std::printf("tune: %zu candidates, RMS error %.5f Nm at the start, %.5f Nm at the best\n",
              r.evaluations.size(), start, best);
  check(best <= start, "the best candidate is no worse than the start");
  check(r.tuned_is_trustworthy(), "the tuned gain ran on the held-out samples");
}

void calibration(const std::filesystem::path& scenario_file) {
  seaforce::CalibrationSpec spec;
  spec.configs_dir = scenario_file.parent_path();
  // Two parameters: BOBYQA's quadratic model needs at least two.
  spec.parameters = {{"plant.motor_friction", 0.01, 0.2},
                     {"sensors.acceleration_cutoff", 10.0, 120.0}};
  seaforce::CalibrationTarget target;
  target.id = "held_rms";
  target.config = scenario_file.filename().string();
  target.settle_time = 0.25;  // [s]
  target.periods = 1;         // of the 4 Hz sine
  target.paper = 0.02;        // [Nm]
  spec.targets = {target};
  spec.budget = seaforce::minimum_budget_per_start(spec.optimizer, spec.parameters.size());
  spec.threads = 1;
  const seaforce::Calibrator calibrator(spec);
  const seaforce::CalibrationResult r = calibrator.run();
  std::printf("calibration: %zu evaluations, cost %.4g -> %.4g\n", r.evaluations.size(),
              r.cost_before, r.cost_after);
  check(r.ok, "the calibration found a finite fit");
  check(r.cost_after <= r.cost_before, "the fitted model is no costlier than the shipped one");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: optimisers SCENARIO.yaml\n");
    return 2;
  }
  try {
    identification(seaforce::load_scenario(argv[1]));
    tuning(argv[1]);
    calibration(argv[1]);
  } catch (const std::exception& e) {
    std::printf("FAIL: %s\n", e.what());
    return 1;
  }
  return consumer::exit_code();
}
