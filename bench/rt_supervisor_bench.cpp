// Per-period cost of the safety supervisor (check_input + check_output) and of a whole
// ControlCycle period on the sim backend, with the samples a real run produces: a simulated
// 4 Hz / 0.2 Nm hold-then-release run of the default scenario, replayed in a loop.
//
// Each benchmark iteration times a batch of kBatch periods with CLOCK_MONOTONIC (one period is
// too short to time alone). Reported counters, per period:
//   mean_ns     CPU time / periods
//   p99_ns      99th percentile of the batch averages (wall clock)
//   worst_ns    the slowest batch average (wall clock: on a shared machine it includes
//               preemption and interrupts)

#include <benchmark/benchmark.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "seaforce/control/any_controller.hpp"
#include "seaforce/rt/control_cycle.hpp"
#include "seaforce/rt/latency_histogram.hpp"
#include "seaforce/rt/periodic_timer.hpp"
#include "seaforce/rt/safety_supervisor.hpp"
#include "seaforce/rt/sim_actuator.hpp"
#include "seaforce/rt/simulated_drive.hpp"

namespace seaforce::rt {
namespace {

constexpr std::size_t kSamples = 8192;
constexpr int kBatch = 32;

struct Recorded {
  SensorSample sample;
  ControllerOutput output;
};

/// kSamples periods of the default scenario under ILA, as the drive reports them.
const std::vector<Recorded>& recorded() {
  static const std::vector<Recorded> data = [] {
    const Scenario s;
    SimulatedDrive drive(s, {});
    drive.set_enabled(true);
    AnyController controller = make_controller(s.controller, s.sim.control_period());
    const ReferenceGenerator reference(s.reference, s.sim.duration);
    const double rad = 2.0 * kPi / drive.encoders().counts_per_revolution;
    std::vector<Recorded> out;
    out.reserve(kSamples);
    for (std::size_t i = 0; i < kSamples; ++i) {
      Recorded r;
      (void)drive.sample(r.sample);
      const ReferenceSample ref = reference.sample(static_cast<double>(i) * s.sim.control_period());
      ControllerInput in;
      in.tau_d = ref.tau_d;
      in.tau_d_dot = ref.tau_d_dot;
      in.tau_d_ddot = ref.tau_d_ddot;
      in.theta_m = static_cast<double>(static_cast<std::int32_t>(r.sample.motor_counts)) * rad;
      in.theta_h = static_cast<double>(static_cast<std::int32_t>(r.sample.link_counts)) * rad;
      in.omega_m = r.sample.motor_velocity;
      in.omega_h = r.sample.link_velocity;
      r.output = controller.update(in);
      drive.step(CommandMode::kTorque, r.output.tau_m);
      out.push_back(r);
    }
    return out;
  }();
  return data;
}

void report(benchmark::State& state, const LatencyHistogram& batches) {
  const double periods = static_cast<double>(state.iterations()) * kBatch;
  state.counters["mean_ns"] =
      benchmark::Counter(periods, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["p99_ns"] = static_cast<double>(batches.percentile(0.99)) / kBatch;
  state.counters["worst_ns"] = static_cast<double>(batches.max()) / kBatch;
  state.SetItemsProcessed(static_cast<std::int64_t>(periods));
}

void BM_SupervisorPeriod(benchmark::State& state) {
  const std::vector<Recorded>& data = recorded();
  SupervisorConfig config;
  config.clean_samples = 1;
  SafetySupervisor supervisor(config, 1.0 / 3000.0);
  supervisor.request_enable();
  auto batches = std::make_unique<LatencyHistogram>();
  std::size_t i = 0;
  // The replay runs forwards then backwards (ping-pong), so that the encoder counts stay
  // continuous; sequence numbers and timestamps keep increasing, as from a live drive.
  std::uint32_t sequence = 0;
  std::uint64_t time = 0;
  for (auto _ : state) {
    const std::int64_t begin = monotonic_now_ns();
    for (int k = 0; k < kBatch; ++k, ++i) {
      const std::size_t j = i % (2 * kSamples);
      const Recorded& r = data[j < kSamples ? j : 2 * kSamples - 1 - j];
      SensorSample s = r.sample;
      s.sequence = ++sequence;
      s.timestamp_ns = (time += 333333);
      supervisor.check_input(ReadStatus::kSample, s, {});
      const SupervisedCommand c = supervisor.check_output(r.output);
      benchmark::DoNotOptimize(c);
    }
    batches->record(monotonic_now_ns() - begin);
  }
  if (supervisor.state() != SupervisorState::kActive) {
    static std::string why;
    why = "supervisor faulted: " + to_string(supervisor.latched());
    state.SkipWithError(why.c_str());
  }
  report(state, *batches);
}
BENCHMARK(BM_SupervisorPeriod);

void BM_ControlCyclePeriodOnSim(benchmark::State& state) {
  const Scenario s;
  SimActuator hardware(s, {});
  SupervisorConfig config = supervisor_config_for(s, hardware.encoders());
  config.clean_samples = 1;
  SafetySupervisor supervisor(config, s.sim.control_period());
  TripleBuffer<ControllerSlot<AnyController>> controllers(ControllerSlot<AnyController>{
      s.controller, make_controller(s.controller, s.sim.control_period()), 0});
  ControlCycle<AnyController> cycle(hardware, supervisor, controllers, s);
  supervisor.request_enable();
  auto batches = std::make_unique<LatencyHistogram>();
  for (auto _ : state) {
    const std::int64_t begin = monotonic_now_ns();
    for (int k = 0; k < kBatch; ++k) benchmark::DoNotOptimize(cycle.step({}));
    batches->record(monotonic_now_ns() - begin);
  }
  report(state, *batches);
}
BENCHMARK(BM_ControlCyclePeriodOnSim);

}  // namespace
}  // namespace seaforce::rt
