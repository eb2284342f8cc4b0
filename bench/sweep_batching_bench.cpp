// Batching samples across one thread by interleaving: W Monte Carlo samples of the ISM tracking
// scenario of sweep_bench.cpp (configs/sine_hold_release.yaml, controller ism, 5 s at 3 kHz,
// a different spring stiffness per sample, every sweep metric streamed) advanced in lockstep,
// one control period of every sample in turn, each with its own simulator, controller and
// metric stream. ns_per_period is CPU time per period of one sample (a scenario-step); W = 1 is
// the same code path without batching.
//
// This measures whether independent samples overlap in the core when interleaved (their
// periods have no data dependence on each other); vectorising them (structure of arrays) would
// need every stage of the loop written for lanes, see docs/sweeps.md.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sim/streamed_run.hpp"

namespace {

using namespace seaforce;

const std::vector<TimeWindow> kWindows = {{0.0, 5.0}, {0.25, 1.4}, {1.75, 5.0}};

/// run_closed_loop() for one period: a sink that has room for one more row.
struct OnePeriod {
  StreamingTraceSink& sink;
  void record(const TraceRow& row) noexcept { sink.record(row); }
  [[nodiscard]] std::size_t size() const noexcept { return sink.size(); }
  [[nodiscard]] std::size_t capacity() const noexcept { return sink.size() + 1; }
};

struct Sample {
  std::unique_ptr<SimulatedSea> sea;
  AnyController controller;
  std::unique_ptr<RunMetricsStream> stream;
};

void BM_SweepRunInterleaved(benchmark::State& state) {
  const auto lanes = static_cast<std::size_t>(state.range(0));
  const Scenario base =
      load_scenario(SEAFORCE_SOURCE_DIR "/configs/sine_hold_release.yaml",
                    std::vector<std::string>{"controller.kind=ism", "sim.duration=5"});
  RunMetricsStreamSettings settings;
  settings.sample_period = base.sim.control_period();
  settings.samples = base.sim.control_steps();
  settings.windows = kWindows;
  settings.reference_frequency = base.reference.frequency;
  settings.command_window = kWindows.front();
  settings.divergence.torque_limit = base.controller.torque_limit();
  TabulatedReference reference;
  reference.tabulate(base.reference, base.sim.duration, settings.sample_period, settings.samples);
  std::vector<Sample> samples;
  for (std::size_t l = 0; l < lanes; ++l) {
    Scenario s = base;
    s.plant.spring_stiffness *= 0.95 + 0.1 * static_cast<double>(l) / 4.0;
    samples.push_back({std::make_unique<SimulatedSea>(s),
                       make_controller(s.controller, s.sim.control_period()),
                       std::make_unique<RunMetricsStream>(settings)});
  }
  const auto defined = defined_columns(base.controller.kind());
  for (auto _ : state) {
    std::vector<StreamingTraceSink> sinks;
    sinks.reserve(lanes);
    for (Sample& s : samples) {
      s.sea->reset();
      s.controller.reset();
      s.stream->reset();
      sinks.emplace_back(*s.stream, defined, kNaN);
    }
    for (std::size_t i = 0; i < settings.samples; ++i) {
      for (std::size_t l = 0; l < lanes; ++l) {
        OnePeriod period{sinks[l]};
        run_closed_loop(*samples[l].sea, samples[l].controller, reference, period);
      }
    }
    for (Sample& s : samples) benchmark::DoNotOptimize(s.stream->finish());
  }
  state.counters["ns_per_period"] =
      benchmark::Counter(static_cast<double>(state.iterations() * lanes * settings.samples),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_SweepRunInterleaved)
    ->ArgName("samples")
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
