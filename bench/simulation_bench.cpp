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

#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/integral_sliding_mode_controller.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace {

using seaforce::Scenario;

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

Scenario paper_scenario(seaforce::PlantIntegrator integrator) {
  Scenario s;  // defaults: Table 1 plant, wood frame held until 1.4 s, 4 Hz 0.2 Nm, ILA
  s.controller.kind = seaforce::ControllerKind::kIla;
  s.sim.integrator = integrator;
  return s;
}

template <class C>
void closed_loop(benchmark::State& state, C controller, const Scenario& s) {
  seaforce::SimulatedSea sea(s);
  const seaforce::ReferenceGenerator reference(s.reference, s.sim.duration);
  seaforce::Trace trace(s.sim);
  for (auto _ : state) {
    sea.reset();
    controller.reset();
    trace.clear();
    seaforce::run_closed_loop(sea, controller, reference, trace);
    benchmark::DoNotOptimize(trace.column(2).data());
  }
  const double simulated = s.sim.duration * static_cast<double>(state.iterations());
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["ns_per_period"] =
      benchmark::Counter(static_cast<double>(state.iterations() * s.sim.control_steps()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The ILA law called directly (its concrete type, no variant dispatch).
void BM_ClosedLoopIla(benchmark::State& state) {
  const Scenario s = paper_scenario(seaforce::PlantIntegrator::kRk4);
  seaforce::IntegralSlidingModeController ila(
      seaforce::integral_sliding_mode_parameters(s.controller), s.sim.control_period());
  closed_loop(state, ila, s);
}

// The same loop with finite-difference velocity estimation instead of edge timing.
void BM_ClosedLoopIlaFiniteDifference(benchmark::State& state) {
  Scenario s = paper_scenario(seaforce::PlantIntegrator::kRk4);
  s.sensors.velocity_estimator = seaforce::VelocityEstimatorKind::kFiniteDifference;
  seaforce::IntegralSlidingModeController ila(
      seaforce::integral_sliding_mode_parameters(s.controller), s.sim.control_period());
  closed_loop(state, ila, s);
}

// The same law through AnyController (std::visit), as simulate() runs it.
void BM_ClosedLoopAnyControllerIla(benchmark::State& state) {
  const Scenario s = paper_scenario(seaforce::PlantIntegrator::kRk4);
  closed_loop(state, seaforce::make_controller(s.controller, s.sim.control_period()), s);
}

void BM_ClosedLoopIlaExactIntegrator(benchmark::State& state) {
  const Scenario s = paper_scenario(seaforce::PlantIntegrator::kExact);
  closed_loop(state, seaforce::make_controller(s.controller, s.sim.control_period()), s);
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
