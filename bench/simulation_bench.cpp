// Speed of the simulator: simulated seconds per wall second of the paper's closed loop (4 Hz
// tracking at 3 kHz, 4 RK4 sub-steps per period, pulse-timing encoders, actuation delay, human
// hold-release) with the ILA controller, and the cost of one SimulatedSea::step.
// Each benchmark runs 10 repetitions and reports mean, max and min. Rates use wall-clock time
// (UseRealTime), the cost per period CPU time as Google Benchmark measures it.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "bench_support.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/integral_sliding_mode_controller.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace {

using seaforce::Scenario;

using seaforce::bench::max_of;
using seaforce::bench::min_of;

Scenario paper_scenario(seaforce::PlantIntegrator integrator) {
  Scenario s;  // defaults: Table 1 plant, wood frame held until 1.4 s, 4 Hz 0.2 Nm, ILA
  s.controller.set_kind(seaforce::ControllerKind::kIla);
  s.sim.integrator = integrator;
  return s;
}

// The ILA law called directly (its concrete type, no variant dispatch).
void BM_ClosedLoopIla(benchmark::State& state) {
  const Scenario s = paper_scenario(seaforce::PlantIntegrator::kRk4);
  seaforce::IntegralSlidingModeController ila(
      s.controller.parameters<seaforce::IntegralSlidingModeController::Parameters>(),
      s.sim.control_period());
  seaforce::bench::measure_closed_loop(state, ila, s);
}

// The same loop with finite-difference velocity estimation instead of edge timing.
void BM_ClosedLoopIlaFiniteDifference(benchmark::State& state) {
  Scenario s = paper_scenario(seaforce::PlantIntegrator::kRk4);
  s.sensors.velocity_estimator = seaforce::VelocityEstimatorKind::kFiniteDifference;
  seaforce::IntegralSlidingModeController ila(
      s.controller.parameters<seaforce::IntegralSlidingModeController::Parameters>(),
      s.sim.control_period());
  seaforce::bench::measure_closed_loop(state, ila, s);
}

// The same law through AnyController (std::visit), as simulate() runs it.
void BM_ClosedLoopAnyControllerIla(benchmark::State& state) {
  const Scenario s = paper_scenario(seaforce::PlantIntegrator::kRk4);
  seaforce::bench::measure_closed_loop(
      state, seaforce::make_controller(s.controller, s.sim.control_period()), s);
}

void BM_ClosedLoopIlaExactIntegrator(benchmark::State& state) {
  const Scenario s = paper_scenario(seaforce::PlantIntegrator::kExact);
  seaforce::bench::measure_closed_loop(
      state, seaforce::make_controller(s.controller, s.sim.control_period()), s);
}

// Mean cost of one control period of the simulator alone (no controller, no trace).
void BM_SimulatedSeaStep(benchmark::State& state) {
  const Scenario s = paper_scenario(seaforce::PlantIntegrator::kRk4);
  seaforce::SimulatedSea sea(s);
  std::size_t k = 0;
  for (auto _ : state) {
    sea.step(0.3 * ((k++ & 1023) < 512 ? 1.0 : -1.0));
    if (sea.steps() >= s.sim.control_steps()) sea.reset();
    benchmark::DoNotOptimize(sea.measure());
  }
}

// Worst single step: each of 9000 steps (one 3 s run) timed on its own, the maximum reported.
void BM_SimulatedSeaStepWorstCase(benchmark::State& state) {
  const Scenario s = paper_scenario(seaforce::PlantIntegrator::kRk4);
  seaforce::SimulatedSea sea(s);
  double worst = 0.0;
  for (auto _ : state) {
    sea.reset();
    for (std::size_t k = 0; k < s.sim.control_steps(); ++k) {
      const auto start = std::chrono::steady_clock::now();
      sea.step(0.3 * std::sin(0.01 * static_cast<double>(k)));
      const auto stop = std::chrono::steady_clock::now();
      worst = std::max(worst, std::chrono::duration<double, std::nano>(stop - start).count());
    }
    benchmark::DoNotOptimize(sea.measure());
  }
  state.counters["worst_step_ns"] = worst;
}

BENCHMARK(BM_ClosedLoopIla)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(10)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_ClosedLoopIlaFiniteDifference)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(10)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_ClosedLoopAnyControllerIla)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(10)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_ClosedLoopIlaExactIntegrator)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(10)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_SimulatedSeaStep)
    ->Repetitions(10)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_SimulatedSeaStepWorstCase)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(10)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);

}  // namespace
