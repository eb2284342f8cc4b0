#pragma once
/// Running a sweep: one run, or a range of runs on a pool of threads, each giving a row of
/// summary metrics. The plan (sweep_plan.hpp) says what the runs are, the statistics
/// (sweep_statistics.hpp) summarise the rows, and shards (shard.hpp) split the runs across
/// machines. The rows do not depend on the thread count or on which process ran them.
///
///   const SweepPlan plan(base, spec);
///   const std::vector<SweepRow> rows = run_sweep(plan, {0, plan.runs()}, 2,
///                                                [](const SweepRow& r) { /* progress */ });
///   const auto statistics = sweep_statistics(plan.layout(), rows);

#include <cstddef>
#include <functional>
#include <vector>

#include "seaforce/sweep/shard.hpp"
#include "seaforce/sweep/sweep_plan.hpp"
#include "seaforce/sweep/sweep_row.hpp"
#include "seaforce/sweep/sweep_statistics.hpp"

namespace seaforce {

/// Simulates run i < plan.runs() and summarises it (run_summary.hpp).
[[nodiscard]] SweepRow run_sweep_run(const SweepPlan& plan, std::size_t run);

/// Called once per finished run, from the thread that ran it (so it must be thread-safe), in no
/// particular order.
using SweepProgress = std::function<void(const SweepRow&)>;

/// The rows of runs [range.begin, range.end) in run order, simulated on min(threads, runs)
/// threads (parallel_runner.hpp). The first exception of a run is rethrown once every thread
/// has stopped. Throws std::out_of_range when the range is not within the plan.
[[nodiscard]] std::vector<SweepRow> run_sweep(const SweepPlan& plan, RunRange range,
                                              unsigned threads, const SweepProgress& progress = {});

}  // namespace seaforce
