#pragma once
// Pieces shared by the benchmark programs: the closed-loop measurement of simulated seconds per
// second, and the extremes of repeated samples.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "seaforce/sim/closed_loop.hpp"

namespace seaforce::bench {

inline double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
inline double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

/// Runs the scenario's whole closed loop once per iteration with `controller` and reports
/// sim_s_per_wall_s (simulated seconds per measured second: wall or CPU time, as the benchmark
/// is registered) and ns_per_period. The plant engine is the one sim.engine names.
template <class C>
void measure_closed_loop(benchmark::State& state, C controller, const Scenario& s) {
  SimulatedSea sea(s);
  const ReferenceGenerator reference(s.reference, s.sim.duration);
  Trace trace(s.sim);
  for (auto _ : state) {
    sea.reset();
    controller.reset();
    trace.clear();
    run_closed_loop(sea, controller, reference, trace);
    benchmark::DoNotOptimize(trace.column(2).data());
  }
  const double simulated = s.sim.duration * static_cast<double>(state.iterations());
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["ns_per_period"] =
      benchmark::Counter(static_cast<double>(state.iterations() * s.sim.control_steps()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace seaforce::bench
