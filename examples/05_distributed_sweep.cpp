// Example 05: a Monte Carlo sweep with the library, split in shards as separate machines would run
// it. ILA and ILAR, each on 40 plants whose spring stiffness and motor inertia differ from the
// controller's nominal model (uniform, +-10 %), at two human stiffnesses. The plan numbers the
// runs; each shard runs its block on its own; the statistics of the joined rows are those of the
// whole sweep (and of `seaforce sweep` with the same options).
//
//   build/examples/05_distributed_sweep [configs/sine_hold_release.yaml]

#include <cstdio>
#include <string>
#include <vector>

#include "seaforce/sweep/sweep.hpp"

int main(int argc, char** argv) {
  using namespace seaforce;
  const std::string config =
      argc > 1 ? argv[1] : std::string(SEAFORCE_EXAMPLES_CONFIG_DIR) + "/sine_hold_release.yaml";
  ScenarioBuilder base;
  base.merge_file(config);
  SweepSpec spec;
  spec.controllers = {"ila", "ilar"};
  spec.overrides = {"sim.duration=1.5", "human.release_time=0.75"};
  spec.parameters = {"human.stiffness=50:500:2"};
  spec.monte_carlo = 40;
  spec.perturbations = {"plant.spring_stiffness=10%", "plant.motor_inertia=10%"};
  const SweepPlan plan(base, spec);

  std::vector<SweepRow> rows;
  constexpr std::size_t kShards = 4;
  for (std::size_t k = 1; k <= kShards; ++k) {
    for (SweepRow& row : run_sweep(plan, shard_runs(plan.runs(), {k, kShards}), 2)) {
      rows.push_back(std::move(row));
    }
  }
  const SweepLayout& layout = plan.layout();
  const std::size_t rms = layout.metric_index("whole_run.rms");
  std::printf(
      "%zu runs in %zu shards; whole_run.rms [1e-3 Nm] over the samples that did not "
      "diverge:\n",
      rows.size(), kShards);
  std::printf("%-5s%6s%8s%8s%8s%10s\n", "law", "K_h", "mean", "std", "worst", "diverged");
  for (const GroupStatistics& g : sweep_statistics(layout, rows)) {
    const MetricStatistics& s = g.metrics[rms];
    std::printf("%-5s%6g%8.3f%8.3f%8.3f%10zu\n", layout.controllers[g.controller].c_str(),
                layout.grid.point(g.grid_point)[0], 1e3 * s.mean, 1e3 * s.std, 1e3 * s.worst,
                g.diverged);
  }
  return 0;
}
