// Speed of the two plant engines behind the same closed loop: simulated seconds per second of
// the paper's 4 Hz, 0.2 Nm hold-and-release run (3 kHz, 4 sub-steps, pulse-timing encoders,
// ILA), once without contact and once with the impact test's obstacle, for the builtin plant
// and for MuJoCo (models/sea_wood.xml, RK4). The rates are per CPU second (Google Benchmark's
// default), so that a shared machine's load does not count. Also the cost of one control
// period of the MuJoCo engine alone, mean and worst case, in thread CPU time.
// Each benchmark runs 5 repetitions and reports mean, max and min; docs/mujoco.md has the
// measured numbers.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <vector>

#include "bench_support.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/mujoco/mujoco_plant_engine.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace {

using seaforce::PlantEngineKind;
using seaforce::Scenario;

using seaforce::bench::max_of;
using seaforce::bench::min_of;

// This thread's CPU time [ns]: on a shared machine it leaves out the time spent descheduled,
// which a wall clock would count as the engine's worst case.
double thread_cpu_ns() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e9 * static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec);
}

Scenario paper_scenario(PlantEngineKind engine, bool contact) {
  Scenario s;  // Table 1 plant, wood frame held until 1.4 s, 4 Hz 0.2 Nm
  s.controller.set_kind(seaforce::ControllerKind::kIla);
  s.sim.engine = engine;
  if (contact) {
    // The closed-loop impact test of tests/mujoco: a weak grip, a hit per period at 0.3 rad.
    s.human.schedule = seaforce::HumanSchedule::kHeld;
    s.human.stiffness = 0.5;
    s.human.damping = 0.002;
    s.human.inertia = 0.0;
    s.contact.enabled = true;
    s.contact.position = 0.3;
  }
  return s;
}

void closed_loop(benchmark::State& state, PlantEngineKind engine, bool contact) {
  seaforce::register_mujoco_plant_engine();
  const Scenario s = paper_scenario(engine, contact);  // the engine comes from sim.engine
  seaforce::bench::measure_closed_loop(
      state, seaforce::make_controller(s.controller, s.sim.control_period()), s);
}

void BM_ClosedLoopBuiltin(benchmark::State& state) {
  closed_loop(state, PlantEngineKind::kBuiltin, false);
}
void BM_ClosedLoopMujoco(benchmark::State& state) {
  closed_loop(state, PlantEngineKind::kMujoco, false);
}
void BM_ClosedLoopImpactBuiltin(benchmark::State& state) {
  closed_loop(state, PlantEngineKind::kBuiltin, true);
}
void BM_ClosedLoopImpactMujoco(benchmark::State& state) {
  closed_loop(state, PlantEngineKind::kMujoco, true);
}

// One control period (4 sub-steps) of the MuJoCo engine alone under the scenario's hand, each
// timed on its own over a 3 s run: mean and worst. Arg 1: with the obstacle.
void BM_MujocoAdvanceWorstCase(benchmark::State& state) {
  const Scenario s = paper_scenario(PlantEngineKind::kMujoco, state.range(0) != 0);
  seaforce::MujocoPlantEngine engine(s);
  seaforce::HumanModel human(s.human, s.sim.substep(), s.sim.seed);
  const double period = s.sim.control_period();
  double worst = 0.0;
  double total = 0.0;
  std::size_t periods = 0;
  for (auto _ : state) {
    human.reset({});
    engine.reset({}, human.current_load(0.0, {}));
    for (std::size_t k = 0; k < s.sim.control_steps(); ++k) {
      const double t = static_cast<double>(k) * period;
      const double start = thread_cpu_ns();
      engine.advance(0.3 * std::sin(2.0 * seaforce::kPi * 4.0 * t), t, period, s.sim.plant_substeps,
                     human);
      const double ns = thread_cpu_ns() - start;
      worst = std::max(worst, ns);
      total += ns;
      ++periods;
    }
    benchmark::DoNotOptimize(engine.state());
  }
  state.counters["mean_period_ns"] = total / static_cast<double>(periods);
  state.counters["worst_period_ns"] = worst;
}

BENCHMARK(BM_ClosedLoopBuiltin)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_ClosedLoopMujoco)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_ClosedLoopImpactBuiltin)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_ClosedLoopImpactMujoco)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_MujocoAdvanceWorstCase)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ComputeStatistics("max", max_of)
    ->ComputeStatistics("min", min_of);

}  // namespace
