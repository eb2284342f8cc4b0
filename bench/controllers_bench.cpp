// ns per update() for every controller of the paper, with the inputs a real loop produces: the
// measurements of a simulated 4 Hz / 0.2 Nm hold-then-release run (quantised encoders, pulse
// timing velocities, filtered acceleration), replayed in a loop.
//
// Each benchmark iteration times a batch of kBatch updates with steady_clock (a single update is
// far too short to time on its own). Reported counters, per update:
//   mean_ns            CPU time / updates (time spent descheduled is not counted)
//   p99_ns, p999_ns    99th and 99.9th percentile of the batch averages (wall clock)
//   worst_ns           the slowest batch average of the run (wall clock: on a shared machine it
//                      includes preemption and interrupts, which a real-time kernel would bound)
// Target: mean <= 25 ns for every controller (docs/controllers.md has the measured numbers).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/controller_registry.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace seaforce {
namespace {

constexpr std::size_t kInputs = 8192;  // a power of two: the replay index is masked
constexpr int kBatch = 64;

/// The controller inputs of kInputs periods of the default scenario (hold, release at 1.4 s)
/// under ILA.
const std::vector<ControllerInput>& recorded_inputs() {
  static const std::vector<ControllerInput> inputs = [] {
    Scenario s;
    s.sim.duration = static_cast<double>(kInputs) / s.sim.control_rate;
    SimulatedSea sea(s);
    const ReferenceGenerator reference(s.reference, s.sim.duration);
    ControllerConfig config;
    config.set_kind(ControllerKind::kIla);
    AnyController controller = make_controller(config, s.sim.control_period());
    std::vector<ControllerInput> recorded;
    recorded.reserve(kInputs);
    for (std::size_t i = 0; i < kInputs; ++i) {
      const ReferenceSample r = reference.sample(sea.time());
      ControllerInput in = sea.measure();
      in.tau_d = r.tau_d;
      in.tau_d_dot = r.tau_d_dot;
      in.tau_d_ddot = r.tau_d_ddot;
      recorded.push_back(in);
      sea.step(controller.update(in).tau_m);
    }
    return recorded;
  }();
  return inputs;
}

/// Batch durations per update, in 0.25 ns bins up to 1 us, for percentiles of the worst case.
class BatchHistogram {
 public:
  void add(double ns_per_update) noexcept {
    const double bin = ns_per_update / kBinNs;
    const std::size_t index =
        bin < static_cast<double>(kBins - 1) ? static_cast<std::size_t>(bin) : kBins - 1;
    ++counts_[index];
    ++total_;
    max_ = std::max(max_, ns_per_update);
  }
  /// The smallest bin edge below which a fraction q of the batches fall [ns].
  [[nodiscard]] double quantile(double q) const noexcept {
    const auto target = static_cast<std::uint64_t>(q * static_cast<double>(total_));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < kBins; ++i) {
      seen += counts_[i];
      if (seen > target) return static_cast<double>(i + 1) * kBinNs;
    }
    return max_;
  }
  [[nodiscard]] double max() const noexcept { return max_; }

 private:
  static constexpr double kBinNs = 0.25;
  static constexpr std::size_t kBins = 4000;
  std::array<std::uint64_t, kBins> counts_{};
  std::uint64_t total_ = 0;
  double max_ = 0.0;
};

template <class C>
void time_updates(benchmark::State& state, C& controller) {
  using Clock = std::chrono::steady_clock;
  const std::vector<ControllerInput>& inputs = recorded_inputs();
  static BatchHistogram histogram;  // large: kept off the stack
  histogram = BatchHistogram{};
  std::size_t next = 0;
  const std::clock_t cpu_start = std::clock();
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    for (int j = 0; j < kBatch; ++j) {
      const ControllerOutput out = controller.update(inputs[next]);
      benchmark::DoNotOptimize(out);
      next = (next + 1) & (kInputs - 1);
    }
    histogram.add(std::chrono::duration<double, std::nano>(Clock::now() - start).count() / kBatch);
  }
  const double updates = static_cast<double>(state.iterations()) * kBatch;
  state.SetItemsProcessed(static_cast<std::int64_t>(updates));
  // Process CPU time per update [ns]: time spent descheduled is not counted.
  const double cpu_ns =
      static_cast<double>(std::clock() - cpu_start) * 1e9 / static_cast<double>(CLOCKS_PER_SEC);
  state.counters["mean_ns"] = cpu_ns / updates;
  state.counters["p99_ns"] = histogram.quantile(0.99);
  state.counters["p999_ns"] = histogram.quantile(0.999);
  state.counters["worst_ns"] = histogram.max();
}

/// Through AnyController (std::visit), as the CLI and Python use it.
void BM_AnyController(benchmark::State& state, ControllerKind kind) {
  ControllerConfig config;
  config.set_kind(kind);
  AnyController controller = make_controller(config, 1.0 / 3000.0);
  time_updates(state, controller);
}

/// The concrete law, as a template-based real-time loop uses it (no dispatch).
template <class Law>
void time_law(benchmark::State& state, ControllerKind kind) {
  ControllerConfig config;
  config.set_kind(kind);
  const AnyController configured = make_controller(config, 1.0 / 3000.0);
  Law controller = std::get<Law>(configured.law());
  time_updates(state, controller);
}
/// The law class of a kind, found through the registry's law index.
template <std::size_t... I>
void time_law_of(benchmark::State& state, ControllerKind kind, std::index_sequence<I...>) {
  ((controller_row(kind).law == I
        ? time_law<std::variant_alternative_t<I, ControllerLaws::Variant>>(state, kind)
        : void()),
   ...);
}

/// Two benchmarks per registered kind: BM_AnyController/<kind> and BM_Law/<kind>.
const bool kRegistered = [] {
  for (const ControllerRow& row : kControllerRegistry) {
    const std::string name(row.name);
    benchmark::RegisterBenchmark(("BM_AnyController/" + name).c_str(), BM_AnyController, row.kind);
    benchmark::RegisterBenchmark(("BM_Law/" + name).c_str(),
                                 [](benchmark::State& state, ControllerKind kind) {
                                   time_law_of(state, kind,
                                               std::make_index_sequence<ControllerLaws::size>{});
                                 },
                                 row.kind);
  }
  return true;
}();

}  // namespace
}  // namespace seaforce
