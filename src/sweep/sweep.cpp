#include "seaforce/sweep/sweep.hpp"

#include <stdexcept>
#include <string>

#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sim/streamed_run.hpp"
#include "seaforce/sweep/parallel_runner.hpp"
#include "seaforce/sweep/run_summary.hpp"

namespace seaforce {

SweepRow run_sweep_run(const SweepPlan& plan, std::size_t run) {
  SweepRow row;
  row.run = run;
  row.perturbed = plan.perturbed_values(run);
  const Scenario scenario = plan.scenario(run);
  if (scenario.sim.control_steps() < 2) {
    // Too short for the metrics: only the stored trace's summary says why each one failed.
    const SimulationResult result = simulate(scenario);
    row.summary = summarize_for_sweep(result.scenario, result.trace);
    return row;
  }
  // One runner per thread: its stream, buffers and reference table serve every run the thread
  // does, and the summary equals the stored trace's (sim/streamed_run.hpp).
  thread_local StreamedRunner runner;
  row.summary =
      summarize_for_sweep(scenario, runner.run(scenario, sweep_stream_settings(scenario)));
  return row;
}

std::vector<SweepRow> run_sweep(const SweepPlan& plan, RunRange range, unsigned threads,
                                const SweepProgress& progress) {
  if (range.begin > range.end || range.end > plan.runs()) {
    throw std::out_of_range("run_sweep: runs [" + std::to_string(range.begin) + ", " +
                            std::to_string(range.end) + ") are not within the plan's " +
                            std::to_string(plan.runs()) + " runs");
  }
  std::vector<SweepRow> rows(range.size());
  run_in_parallel(rows.size(), threads, [&](std::size_t i) {
    rows[i] = run_sweep_run(plan, range.begin + i);
    if (progress) progress(rows[i]);
  });
  return rows;
}

}  // namespace seaforce
