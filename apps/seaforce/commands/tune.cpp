/// seaforce tune [--config FILE] [--controller NAME] [--set k=v]... --param
/// dotted.key=LO:HI[:log]...
///               [--monte-carlo N --perturb dotted.key=REL%... [--distribution uniform|normal]
///                [--seed S] [--held-out-seed S]] [--metric M] [--statistic mean|p95|worst]
///               [--limit METRIC<=BOUND]... [--budget B] [--threads N] --out DIR [--plot]
///
/// Searches the --param box for the gains that minimise the statistic of the metric over the
/// Monte Carlo samples (tune/tuner.hpp: the same samples for every candidate, CMA-ES from
/// pagmo, infeasible candidates never chosen), then runs the start and the tuned gains on
/// held-out samples. Writes
///   DIR/tuned.yaml   the complete effective scenario with the tuned values (simulate, sweep
///                    and run load it as it is); only when the choice ran without diverging
///                    on the held-out samples
///   DIR/tune.json    the options, every evaluation (parameters, objective, feasibility and
///                    why not), the best, and the held-out result
/// and with --plot DIR/tune_convergence.png. A progress line per candidate goes to stderr.
/// Exits 5 (exit_codes.hpp), after writing tune.json but no tuned.yaml, when no candidate was
/// feasible or the chosen one diverges (or gives a non-finite metric) on the held-out samples;
/// a limit the choice breaks there is reported, not fatal.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "build_info_json.hpp"
#include "command_registry.hpp"
#include "exit_codes.hpp"
#include "monte_carlo_options.hpp"
#include "output_directory.hpp"
#include "python_plot.hpp"
#include "run_metrics.hpp"
#include "scenario_options.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/sweep/run_summary.hpp"
#include "seaforce/tune/tuner.hpp"
#include "tools/text_table.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

struct TuneOptions {
  ScenarioOptions scenario;
  std::vector<std::string> params;
  MonteCarloOptions monte_carlo;
  std::uint64_t held_out_seed = 0;
  std::string metric = "whole_run.rms";
  std::string statistic = "mean";
  std::vector<std::string> limits;
  std::size_t budget = 60;
  unsigned threads = 2;
  std::string out;
  bool quiet = false;
  bool plot = false;
};

json values_json(const Tuner& t, const std::vector<double>& values) {
  json j = json::object();
  for (std::size_t i = 0; i < values.size(); ++i) j[t.parameters()[i].key] = json_number(values[i]);
  return j;
}

json outcome_json(const Tuner& t, const CandidateOutcome& c) {
  json samples = json::array();
  for (const double v : c.sample_values) samples.push_back(json_number(v));
  return {{"parameters", values_json(t, c.values)},
          {"feasible", c.feasible},
          {"simulated", c.simulated},
          {"reason", c.infeasible_reason.empty() ? json(nullptr) : json(c.infeasible_reason)},
          {"objective", std::isfinite(c.objective) ? json_number(c.objective) : json(nullptr)},
          {"limit_violation", json_number(c.limit_violation)},
          {"samples", c.samples},
          {"diverged", c.diverged},
          {"sample_values", samples}};
}

json tune_json(const TuneOptions& o, const Tuner& t, const TuneResult& r) {
  const TuneSpec& s = t.spec();
  json j;
  j["command"] = "tune";
  j["build"] = build_info_json();
  j["config"] = o.scenario.config.empty() ? json(nullptr) : json(o.scenario.config);
  j["controller"] = get_field(t.scenario_at(r.start), "controller.kind");
  j["overrides"] = s.overrides;
  j["metric"] = s.metric;
  j["metric_unit"] = metric_unit(s.metric);
  j["statistic"] = to_string(s.statistic);
  j["higher_is_better"] = t.higher_is_better();
  j["limits"] = s.limits;
  j["parameters"] = json::array();
  for (std::size_t i = 0; i < t.parameters().size(); ++i) {
    const TunedParameter& p = t.parameters()[i];
    j["parameters"].push_back(
        {{"key", p.key},
         {"lower", p.lower},
         {"upper", p.upper},
         {"log", p.log},
         {"start", json_number(r.start[i])},
         {"tuned",
          r.best ? json_number(r.evaluations[*r.best].outcome.values[i]) : json(nullptr)}});
  }
  j["monte_carlo"] = {{"samples", s.monte_carlo},
                      {"perturbations", s.perturbations},
                      {"distribution", to_string(s.distribution)},
                      {"seed", s.seed},
                      {"held_out_seed", r.held_out_seed}};
  j["optimizer"] = {{"library", "pagmo"},
                    {"algorithm", "cmaes"},
                    {"population", r.population},
                    {"generations", r.generations},
                    {"budget", s.budget},
                    {"seed", s.seed},
                    {"space", "unit box of the parameters (log-scaled where :log)"}};
  j["evaluations"] = json::array();
  for (const TuneEvaluation& e : r.evaluations) {
    json x = outcome_json(t, e.outcome);
    x["index"] = e.index;
    x["best_so_far"] = json_number(e.best_so_far);
    j["evaluations"].push_back(x);
  }
  j["best"] = r.best ? json(*r.best) : json(nullptr);
  j["held_out"] = {{"seed", r.held_out_seed},
                   {"start", outcome_json(t, r.held_out_start)},
                   {"tuned", r.best ? outcome_json(t, r.held_out_tuned) : json(nullptr)}};
  return j;
}

std::string assignment_list(const Tuner& t, const std::vector<double>& values) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i) {
    text += (i == 0 ? "" : ", ") + t.parameters()[i].key + "=" + display(values[i]);
  }
  return text;
}

std::string objective_text(const CandidateOutcome& c, const std::string& unit) {
  if (c.feasible) return display(c.objective) + " " + unit;
  if (std::isfinite(c.objective)) {
    return display(c.objective) + " " + unit + " (" + c.infeasible_reason + ")";
  }
  return "infeasible (" + c.infeasible_reason + ")";
}

void run(const TuneOptions& o) {
  TuneSpec spec;
  spec.controller = o.scenario.controller;
  spec.overrides = o.scenario.overrides;
  spec.parameters = o.params;
  SweepSpec samples;
  apply_monte_carlo_options(o.monte_carlo, samples);
  spec.monte_carlo = samples.monte_carlo;
  spec.perturbations = samples.perturbations;
  spec.distribution = samples.distribution;
  spec.seed = samples.seed;
  spec.held_out_seed = o.held_out_seed;
  spec.metric = o.metric;
  spec.statistic = parse_tune_statistic(o.statistic);
  spec.limits = o.limits;
  spec.budget = o.budget;
  spec.threads = o.threads;
  ScenarioBuilder base;
  if (!o.scenario.config.empty()) base.merge_file(o.scenario.config);
  const Tuner tuner(base, spec);
  if (o.plot) require_plotting("drop --plot");
  OutputDirectory output(o.out, "tune");

  const std::string label = spec.metric + " " + std::string(to_string(spec.statistic));
  const std::string unit = metric_unit(spec.metric);
  const TuneResult r = tuner.run([&](const TuneEvaluation& e) {
    if (o.quiet) return;
    std::cerr << "seaforce: tune: [" << e.index + 1 << "/" << spec.budget << "] "
              << (e.outcome.feasible ? label + " " + display(e.outcome.objective) : "infeasible")
              << ", best " << (std::isnan(e.best_so_far) ? "none" : display(e.best_so_far)) << " "
              << unit << "\n";
  });

  const std::vector<double>& tuned = r.best ? r.evaluations[*r.best].outcome.values : r.start;
  // Only a choice that held on the held-out samples is written as a scenario to use.
  const bool trustworthy = r.tuned_is_trustworthy();
  if (trustworthy) {
    write_text_file(output.path() / "tuned.yaml", to_yaml(tuner.scenario_at(tuned)));
  }
  write_text_file(output.path() / "tune.json", tune_json(o, tuner, r).dump(2) + "\n");
  if (o.plot) render_plots("tune", output.path());
  output.commit();

  std::size_t simulated = 0;
  for (const TuneEvaluation& e : r.evaluations) simulated += e.outcome.simulated ? 1 : 0;
  const std::filesystem::path out(o.out);
  std::cout << "seaforce: tune: " << r.evaluations.size() << " candidates (" << simulated
            << " simulated, CMA-ES population " << r.population << " x " << r.generations + 1
            << " generations), " << spec.monte_carlo << " samples each, seed " << spec.seed
            << "; wrote " << (out / "tune.json").string() << (trustworthy ? ", tuned.yaml" : "")
            << (o.plot ? ", tune_convergence.png" : "") << "\n";
  std::cout << "  start: " << assignment_list(tuner, r.start) << "\n";
  if (spec.monte_carlo == 0) {
    std::cout << "  without --monte-carlo the training and the held-out run are the same "
                 "unperturbed scenario\n";
  }
  if (!r.best) {
    throw ExitFailure("tune: no feasible candidate in " + std::to_string(r.evaluations.size()) +
                          " (the start: " + r.evaluations.front().outcome.infeasible_reason +
                          "); widen the --param ranges or relax the --limit",
                      kExitNoResult);
  }
  std::cout << "  tuned: " << assignment_list(tuner, tuned) << "\n";
  TextTable table({label + " [" + unit + "]", "training (seed " + std::to_string(spec.seed) + ")",
                   "held-out (seed " + std::to_string(r.held_out_seed) + ")"});
  table.add_row({"start", objective_text(r.evaluations.front().outcome, unit),
                 objective_text(r.held_out_start, unit)});
  table.add_row({"tuned", objective_text(r.evaluations[*r.best].outcome, unit),
                 objective_text(r.held_out_tuned, unit)});
  std::cout << table.render();
  if (std::isfinite(r.held_out_start.objective) && std::isfinite(r.held_out_tuned.objective)) {
    char change[64];
    std::snprintf(change, sizeof(change), "%+.1f %%",
                  100.0 * (r.held_out_tuned.objective / r.held_out_start.objective - 1.0));
    std::cout << "  held-out change: " << change << "\n";
  }
  if (!trustworthy) {
    throw ExitFailure("tune: the tuned gains fail on the held-out samples (" +
                          r.held_out_tuned.infeasible_reason +
                          "); no tuned.yaml written: add samples or tighten the --param ranges",
                      kExitNoResult);
  }
}

void add_tune(CLI::App& app) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tune",
      "Tune gains robustly over Monte Carlo plants and people (CMA-ES); write tuned.yaml and "
      "tune.json and check the result on held-out samples");
  add_scenario_options(*cmd, options->scenario);
  cmd->add_option("-p,--param", options->params,
                  "A field to tune and its box: dotted.key=LO:HI[:log] (repeatable); the start "
                  "is its configured value")
      ->take_all()
      ->allow_extra_args(false)
      ->required();
  add_monte_carlo_options(*cmd, options->monte_carlo,
                          "candidate, the same samples for every candidate");
  cmd->get_option("--seed")->description(
      "Seed of the training samples and of the optimiser (default 1)");
  cmd->add_option("--held-out-seed", options->held_out_seed,
                  "Seed of the held-out samples (default: --seed + 1)");
  cmd->add_option("-m,--metric", options->metric,
                  "The sweep metric to optimise (default whole_run.rms)");
  cmd->add_option("--statistic", options->statistic,
                  "Over the samples: mean (default), p95 or worst");
  cmd->add_option("--limit", options->limits,
                  "A budget every sample must keep, METRIC<=BOUND or METRIC>=BOUND, e.g. "
                  "chattering.rms_above_cutoff<=0.05 (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option("--budget", options->budget,
                  "Candidates at most, the start included (default 60)");
  cmd->add_option("-j,--threads", options->threads, "Simulation threads (default 2)")
      ->check(CLI::Range(1u, 256u));
  cmd->add_option("-o,--out", options->out,
                  "Output directory, replaced as a whole at the end of a successful run")
      ->required();
  cmd->add_flag("-q,--quiet", options->quiet, "No progress on stderr");
  cmd->add_flag("--plot", options->plot,
                "Also write tune_convergence.png (needs Python with matplotlib and numpy)");
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kTune("tune", &add_tune);

}  // namespace
}  // namespace seaforce::cli
