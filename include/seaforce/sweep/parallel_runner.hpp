#pragma once
/// A small fixed pool of std::threads for independent jobs (the simulations of a sweep).
///
///   run_in_parallel(runs.size(), 2, [&](std::size_t i) { results[i] = simulate(runs[i]); });

#include <cstddef>
#include <functional>

namespace seaforce {

/// Calls job(i) once for every i in [0, count), on min(threads, count) worker threads taking the
/// indices in increasing order. Jobs must be independent of one another (each writes only its own
/// result). When a job throws, no new job starts and the first exception is rethrown here after
/// every thread has finished. threads = 0 counts as 1.
void run_in_parallel(std::size_t count, unsigned threads,
                     const std::function<void(std::size_t)>& job);

}  // namespace seaforce
