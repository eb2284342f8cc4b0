#include "reproduce/runner.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "run_metrics.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sim/experiment_measures.hpp"

namespace seaforce::reproduce {
namespace {

struct Job {
  std::size_t experiment = 0;
  std::size_t run = 0;
  Scenario scenario;
};

RunResult execute(const RunSpec& spec, const Scenario& scenario) {
  const auto start = std::chrono::steady_clock::now();
  SimulationResult simulation = simulate(scenario);
  RunResult result;
  result.spec = spec;
  result.scenario = simulation.scenario;
  result.simulated_seconds = scenario.sim.duration;

  result.metrics = settled_run_metrics(scenario, simulation.trace, spec.settle_time);
  result.non_finite = describe_non_finite(simulation.trace);
  if (spec.keep_trace) result.trace = std::move(simulation.trace);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

const RunResult& ExperimentResult::run(const std::string& id) const {
  for (const RunResult& r : runs) {
    if (r.spec.id == id) return r;
  }
  throw std::out_of_range("reproduce: experiment '" + (spec ? spec->id : std::string("?")) +
                          "' has no run '" + id + "'");
}

Scenario load_run_scenario(const RunSpec& spec, const std::filesystem::path& configs_dir,
                           const std::filesystem::path& model) {
  ScenarioBuilder builder;
  builder.merge_file(configs_dir / spec.config);
  if (!model.empty()) builder.merge_file(model);
  for (const std::string& o : spec.overrides) builder.apply_override(o);
  return builder.build();
}

std::vector<ExperimentResult> run_plan(const std::vector<ExperimentSpec>& plan,
                                       const RunnerSettings& settings,
                                       const ExperimentDone& on_done) {
  // Every scenario is loaded first, so that a bad file fails before minutes of simulation.
  std::vector<Job> jobs;
  std::vector<ExperimentResult> results(plan.size());
  std::vector<std::size_t> remaining(plan.size(), 0);
  for (std::size_t e = 0; e < plan.size(); ++e) {
    results[e].spec = &plan[e];
    results[e].runs.resize(plan[e].runs.size());
    remaining[e] = plan[e].runs.size();
    for (std::size_t r = 0; r < plan[e].runs.size(); ++r) {
      jobs.push_back(
          {e, r, load_run_scenario(plan[e].runs[r], settings.configs_dir, settings.model)});
    }
  }

  std::mutex mutex;
  std::condition_variable changed;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;

  auto worker = [&] {
    for (;;) {
      const std::size_t j = next.fetch_add(1);
      if (j >= jobs.size()) return;
      const Job& job = jobs[j];
      try {
        RunResult r = execute(plan[job.experiment].runs[job.run], job.scenario);
        if (settings.on_run_done) settings.on_run_done(r);
        std::lock_guard lock(mutex);
        results[job.experiment].wall_seconds += r.wall_seconds;
        results[job.experiment].runs[job.run] = std::move(r);
        --remaining[job.experiment];
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next.store(jobs.size());
      }
      changed.notify_all();
    }
  };

  const unsigned threads = settings.threads == 0 ? 1u : settings.threads;
  std::vector<std::thread> pool;
  for (unsigned i = 0; i < threads; ++i) pool.emplace_back(worker);

  // Report in plan order: experiment e is announced once it and all before it are complete.
  try {
    for (std::size_t e = 0; e < plan.size(); ++e) {
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return remaining[e] == 0 || failure; });
        if (failure) break;
      }
      if (on_done) on_done(results[e]);
    }
  } catch (...) {
    // The callback failed (e.g. a file could not be written): stop the workers first.
    next.store(jobs.size());
    for (std::thread& t : pool) t.join();
    throw;
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace seaforce::reproduce
