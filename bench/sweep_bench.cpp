// Throughput of many runs, as a Monte Carlo sweep does them: simulated seconds per second per
// thread (CPU time of the one benchmark thread, which a loaded machine disturbs less than wall
// time) for the ISM tracking scenario (configs/sine_hold_release.yaml, controller ism, 5 s),
// each run a different plant (spring stiffness +-5 %), every sweep metric on.
//   StoredTrace: what a sweep run did before: simulate() into a whole trace, then the metrics of
//                every window from the stored columns (analysis/metrics.hpp summarize_run).
//   LoopOnly:    the closed loop alone into a trace allocated once, no metrics: the bound.
//   Streamed:    sim/streamed_run.hpp: the metrics computed while the run goes, one runner
//                (its stream and buffers) reused from run to run.
//   StreamedExactEvents[OneSubstep]: Streamed with sim.integrator = exact_events [and 1 plant
//                sub-step per period instead of 4].
// A period is one control period (1/3000 s): 15000 per run, each with 4 plant sub-steps.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench_support.hpp"
#include "seaforce/analysis/metrics.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sim/streamed_run.hpp"

namespace {

using seaforce::Scenario;

constexpr std::size_t kPlants = 16;

// The held, before-release and after-release windows of `seaforce simulate` for this scenario
// (run_metrics.hpp): 4 Hz reference from t = 0, release at 1.4 s.
const std::vector<seaforce::TimeWindow> kWindows = {{0.0, 5.0}, {0.25, 1.4}, {1.75, 5.0}};

std::vector<Scenario> perturbed_plants(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides = {"controller.kind=ism", "sim.duration=5"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const Scenario base =
      seaforce::load_scenario(SEAFORCE_SOURCE_DIR "/configs/sine_hold_release.yaml", overrides);
  std::vector<Scenario> plants;
  for (std::size_t i = 0; i < kPlants; ++i) {
    Scenario s = base;
    s.plant.spring_stiffness *= 0.95 + 0.1 * static_cast<double>(i) / (kPlants - 1);
    plants.push_back(s);
  }
  return plants;
}

void report(benchmark::State& state, const Scenario& s) {
  const double simulated = s.sim.duration * static_cast<double>(state.iterations());
  state.counters["sim_s_per_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["ns_per_period"] =
      benchmark::Counter(static_cast<double>(state.iterations() * s.sim.control_steps()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_SweepRunStoredTrace(benchmark::State& state) {
  const std::vector<Scenario> plants = perturbed_plants();
  std::size_t i = 0;
  for (auto _ : state) {
    const Scenario& s = plants[i++ % kPlants];
    const seaforce::SimulationResult r = seaforce::simulate(s);
    const seaforce::RunSignals signals{r.trace.column("t"), r.trace.column("tau_d"),
                                       r.trace.column("tau_s"), r.trace.column("tau_m"),
                                       r.trace.column("tau_contact")};
    seaforce::RunMetricsSettings settings;
    settings.reference_frequency = s.reference.frequency;
    settings.divergence.torque_limit = s.controller.torque_limit();
    for (const seaforce::TimeWindow& w : kWindows) {
      settings.window = w;
      benchmark::DoNotOptimize(seaforce::summarize_run(signals, settings));
    }
    benchmark::DoNotOptimize(r.trace.first_non_finite());
  }
  report(state, plants.front());
}

void streamed(benchmark::State& state, const std::vector<Scenario>& plants) {
  seaforce::RunMetricsStreamSettings settings;
  settings.sample_period = plants.front().sim.control_period();
  settings.samples = plants.front().sim.control_steps();
  settings.windows = kWindows;
  settings.reference_frequency = plants.front().reference.frequency;
  settings.command_window = kWindows.front();
  settings.divergence.torque_limit = plants.front().controller.torque_limit();
  seaforce::StreamedRunner runner;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(&runner.run(plants[i++ % kPlants], settings));
  }
  report(state, plants.front());
}

void BM_SweepRunStreamed(benchmark::State& state) { streamed(state, perturbed_plants()); }

// The same with sim.integrator = exact_events (friction stops and breakaways located exactly),
// at the scenario's 4 sub-steps and at 1 (the exact integrator's result does not depend on the
// sub-step; the pulse-timing encoders then interpolate their edges over a whole period).
void BM_SweepRunStreamedExactEvents(benchmark::State& state) {
  streamed(state, perturbed_plants({"sim.integrator=exact_events"}));
}
void BM_SweepRunStreamedExactEventsOneSubstep(benchmark::State& state) {
  streamed(state, perturbed_plants({"sim.integrator=exact_events", "sim.plant_substeps=1"}));
}

// The lower bound: the same runs' closed loop alone, into a trace allocated once, no metrics.
void BM_SweepRunLoopOnly(benchmark::State& state) {
  const std::vector<Scenario> plants = perturbed_plants();
  std::vector<seaforce::SimulatedSea> seas;
  for (const Scenario& s : plants) seas.emplace_back(s);
  const seaforce::ReferenceGenerator reference(plants.front().reference,
                                               plants.front().sim.duration);
  auto controller =
      seaforce::make_controller(plants.front().controller, plants.front().sim.control_period());
  seaforce::Trace trace(plants.front().sim);
  std::size_t i = 0;
  for (auto _ : state) {
    seaforce::SimulatedSea& sea = seas[i++ % kPlants];
    sea.reset();
    controller.reset();
    trace.clear();
    seaforce::run_closed_loop(sea, controller, reference, trace);
    benchmark::DoNotOptimize(trace.column(2).data());
  }
  report(state, plants.front());
}

BENCHMARK(BM_SweepRunLoopOnly)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("max", seaforce::bench::max_of)
    ->ComputeStatistics("min", seaforce::bench::min_of);
BENCHMARK(BM_SweepRunStoredTrace)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("max", seaforce::bench::max_of)
    ->ComputeStatistics("min", seaforce::bench::min_of);
BENCHMARK(BM_SweepRunStreamed)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("max", seaforce::bench::max_of)
    ->ComputeStatistics("min", seaforce::bench::min_of);
BENCHMARK(BM_SweepRunStreamedExactEvents)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("max", seaforce::bench::max_of)
    ->ComputeStatistics("min", seaforce::bench::min_of);
BENCHMARK(BM_SweepRunStreamedExactEventsOneSubstep)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("max", seaforce::bench::max_of)
    ->ComputeStatistics("min", seaforce::bench::min_of);

}  // namespace
