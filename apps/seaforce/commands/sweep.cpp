/// seaforce sweep [--config FILE] --param dotted.key=START:STOP:N[:log]... [--controller a,b,c]
///                [--set k=v]... [--metric NAME] --out DIR [--threads N]
///                [--monte-carlo N --perturb dotted.key=REL%... [--distribution uniform|normal]
///                 [--seed S]]
///
/// Runs the scenario at every point of the parameter grid (cartesian product of the --param
/// ranges, tools/sweep_grid.hpp) for each listed controller and, with --monte-carlo, for N
/// randomly perturbed plants at each point (tools/perturbation.hpp). Simulations run on
/// --threads std::threads; the results do not depend on the thread count. Writes
///   DIR/sweep.csv        one row per run, in the order controller (as listed), grid point
///                        (first --param slowest), sample; metrics of tools/run_summary.hpp
///   DIR/sweep.json       the same runs, the grid, the options, and with --monte-carlo
///   DIR/statistics.csv   per controller and grid point: mean, std and worst of every metric
///                        over the samples that did not diverge, and how many diverged
/// With --plot also DIR/sweep_distribution.png and DIR/sweep_grid.png (python_plot.hpp).
/// Progress goes to stderr (progress_reporter.hpp); stdout gets a table of the --metric columns
/// (comma-separated; the first one picks each controller's best grid point) or, with --monte-carlo,
/// their mean, std and worst per controller and grid point.
///
/// How a run's scenario is built: the file, then controller.kind, then every --set, then the
/// grid point's values (as if they were further --set), then the nominal-model rule and
/// validation (ScenarioBuilder). A swept plant.X therefore moves controller.nominal.X with it
/// unless the file or a --set pins the nominal value. A --perturb, in contrast, changes the
/// resolved scenario: the controller keeps the nominal model of the unperturbed point.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "build_info_json.hpp"
#include "command_registry.hpp"
#include "output_directory.hpp"
#include "progress_reporter.hpp"
#include "python_plot.hpp"
#include "run_metrics.hpp"
#include "scenario_options.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/config/run_memory.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "tools/metric_statistics.hpp"
#include "tools/parallel_runs.hpp"
#include "tools/perturbation.hpp"
#include "tools/run_summary.hpp"
#include "tools/sweep_grid.hpp"
#include "tools/text_table.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxSamples = 100000;
constexpr std::size_t kMaxRuns = 1000000;
constexpr std::size_t kMaxPrintedRows = 60;

struct SweepOptions {
  ScenarioOptions scenario;
  std::vector<std::string> params;
  std::string metric = "whole_run.rms";
  std::string out;
  unsigned threads = 2;
  std::size_t monte_carlo = 0;
  std::vector<std::string> perturb;
  std::string distribution = "uniform";
  std::uint64_t seed = 1;
  bool quiet = false;
  bool plot = false;
};

/// One simulation of the sweep.
struct PlannedRun {
  std::size_t controller = 0;  ///< index into the controller list
  std::size_t grid_point = 0;  ///< index into the grid
  std::size_t sample = 0;      ///< Monte Carlo sample (0 without)
  Scenario scenario;
  std::vector<double> perturbed;  ///< the perturbed fields' values, one per --perturb
  RunSummary summary;             ///< filled by the simulation
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    while (!item.empty() && item.front() == ' ') item.erase(item.begin());
    while (!item.empty() && item.back() == ' ') item.pop_back();
    items.push_back(item);
  }
  return items;
}

// The controllers to run: the --controller list, or one entry for the configuration's own
// controller (named once its scenario is built).
std::vector<std::string> controller_list(const SweepOptions& o) {
  if (o.scenario.controller.empty()) return {""};
  for (const std::string& assignment : o.scenario.overrides) {
    const std::vector<std::string> key = split_list(assignment.substr(0, assignment.find('=')));
    if (!key.empty() && key.front() == "controller.kind") {
      throw UsageError("--set '" + assignment +
                       "' would replace every controller of --controller: give the list alone");
    }
  }
  std::vector<std::string> list = split_list(o.scenario.controller);
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].empty()) {
      throw ConfigError("--controller '" + o.scenario.controller +
                        "': an empty name in the list: expected NAME[,NAME...]");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (list[i] == list[j]) {
        throw ConfigError("--controller '" + o.scenario.controller + "': " + list[i] +
                          " is listed twice");
      }
    }
  }
  return list;
}

double field_number(const Scenario& s, const std::string& key) {
  const std::string text = get_field(s, key);
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return kNaN;  // `auto`: a surface gain derived at configure time
}

// Every run's scenario, validated before any simulation starts.
std::vector<PlannedRun> plan_runs(const SweepOptions& o, const ScenarioBuilder& base,
                                  const std::vector<std::string>& controllers,
                                  const SweepGrid& grid, const std::vector<Perturbation>& perturb,
                                  PerturbationDistribution distribution) {
  const std::size_t samples = o.monte_carlo == 0 ? 1 : o.monte_carlo;
  if (controllers.size() * grid.size() > kMaxRuns / samples) {
    throw UsageError("the sweep has more than " + std::to_string(kMaxRuns) +
                     " runs: use fewer controllers, grid points or samples");
  }
  std::vector<PlannedRun> runs;
  runs.reserve(controllers.size() * grid.size() * samples);
  std::vector<bool> warned(perturb.size(), false);
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    for (std::size_t g = 0; g < grid.size(); ++g) {
      ScenarioBuilder builder = base;
      if (!o.scenario.controller.empty()) {
        builder.set("controller.kind", controllers[c],
                    "--controller '" + o.scenario.controller + "'");
      }
      for (const std::string& assignment : o.scenario.overrides) builder.apply_override(assignment);
      const std::vector<std::size_t> index = grid.indices(g);
      for (std::size_t k = 0; k < grid.ranges().size(); ++k) {
        const ParameterRange& r = grid.ranges()[k];
        builder.set(r.key, r.text[index[k]],
                    "--param '" + r.spec + "' at " + r.key + "=" + r.text[index[k]]);
      }
      const Scenario point = builder.build();
      for (std::size_t m = 0; m < samples; ++m) {
        PlannedRun run;
        run.controller = c;
        run.grid_point = g;
        run.sample = m;
        run.scenario = point;
        for (std::size_t p = 0; p < perturb.size(); ++p) {
          const double nominal = field_number(point, perturb[p].key);
          if (!std::isfinite(nominal)) {
            throw ConfigError("--perturb '" + perturb[p].spec + "': " + perturb[p].key + " is " +
                              get_field(point, perturb[p].key) +
                              ", not a number: give it a value to perturb with --set");
          }
          if (nominal == 0.0 && !warned[p]) {
            std::cerr << "seaforce: warning: --perturb '" << perturb[p].spec
                      << "': " << perturb[p].key
                      << " is 0, which a relative perturbation leaves at 0\n";
            warned[p] = true;
          }
          const double value = nominal * perturbation_factor(o.seed, m, perturb[p], distribution);
          set_field(run.scenario, perturb[p].key, format_number(value));
          run.perturbed.push_back(value);
        }
        if (!perturb.empty()) {
          if (const auto problem = run.scenario.validate()) {
            throw ConfigError("--perturb, sample " + std::to_string(m) + ": " + *problem +
                              " (the perturbation is too large for this field)");
          }
        }
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

// NaN is "nan", never an empty cell: empty (and null in JSON) means "does not apply".
std::string csv_number(double v) { return format_number(v); }
std::string metric_cell(const RunSummary& r, std::size_t m) {
  return r.defined[m] ? format_number(r.values[m]) : std::string();
}
json metric_json(const RunSummary& r, std::size_t m) {
  return r.defined[m] ? json_number(r.values[m]) : json(nullptr);
}

struct SweepContext {
  const SweepOptions& options;
  std::vector<std::string> controllers;
  const SweepGrid& grid;
  const std::vector<Perturbation>& perturb;
  PerturbationDistribution distribution;
  std::vector<std::string> metrics;  ///< every summary metric, the sweep.csv columns
  std::vector<std::size_t> shown;    ///< the --metric list, as indices into metrics
  [[nodiscard]] std::size_t primary() const { return shown.front(); }
  [[nodiscard]] const std::string& primary_name() const { return metrics[shown.front()]; }
  [[nodiscard]] bool monte_carlo() const { return options.monte_carlo > 0; }
};

// "ilar controller.psi=0.9 sample 3": which run a message is about.
std::string run_label(const SweepContext& x, const PlannedRun& r) {
  std::string label = x.controllers[r.controller];
  const std::vector<std::size_t> index = x.grid.indices(r.grid_point);
  for (std::size_t k = 0; k < x.grid.ranges().size(); ++k) {
    label += " " + x.grid.ranges()[k].key + "=" + x.grid.ranges()[k].text[index[k]];
  }
  if (x.monte_carlo()) label += " sample " + std::to_string(r.sample);
  return label;
}

std::string sweep_csv(const SweepContext& x, const std::vector<PlannedRun>& runs) {
  std::string out = "controller";
  for (const ParameterRange& r : x.grid.ranges()) out.append(",").append(r.key);
  if (x.monte_carlo()) {
    out += ",sample";
    for (const Perturbation& p : x.perturb) out.append(",").append(p.key);
  }
  out += ",diverged,divergence_reason";
  for (const std::string& m : x.metrics) out.append(",").append(m);
  out += "\n";
  for (const PlannedRun& r : runs) {
    out += x.controllers[r.controller];
    const std::vector<std::size_t> index = x.grid.indices(r.grid_point);
    for (std::size_t k = 0; k < x.grid.ranges().size(); ++k) {
      out.append(",").append(x.grid.ranges()[k].text[index[k]]);
    }
    if (x.monte_carlo()) {
      out.append(",").append(std::to_string(r.sample));
      for (const double v : r.perturbed) out.append(",").append(csv_number(v));
    }
    out.append(r.summary.diverged ? ",1," : ",0,").append(r.summary.divergence_reason);
    for (std::size_t m = 0; m < r.summary.values.size(); ++m) {
      out.append(",").append(metric_cell(r.summary, m));
    }
    out += "\n";
  }
  return out;
}

json point_json(const SweepContext& x, std::size_t grid_point) {
  json j = json::object();
  const std::vector<double> values = x.grid.point(grid_point);
  for (std::size_t k = 0; k < values.size(); ++k) j[x.grid.ranges()[k].key] = values[k];
  return j;
}

/// The runs of one (controller, grid point) pair: consecutive in plan order.
struct RunGroup {
  std::size_t controller = 0;
  std::size_t grid_point = 0;
  std::size_t first = 0;  ///< index of the first run
  std::size_t count = 0;
  std::size_t diverged = 0;
};

std::vector<RunGroup> run_groups(const std::vector<PlannedRun>& runs) {
  std::vector<RunGroup> groups;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (groups.empty() || groups.back().controller != runs[i].controller ||
        groups.back().grid_point != runs[i].grid_point) {
      groups.push_back({runs[i].controller, runs[i].grid_point, i, 0, 0});
    }
    ++groups.back().count;
    if (runs[i].summary.diverged) ++groups.back().diverged;
  }
  return groups;
}

// A metric over a group's runs that did not diverge.
MetricStatistics group_statistics(const std::vector<PlannedRun>& runs, const RunGroup& g,
                                  std::size_t metric, const std::string& name) {
  std::vector<double> values;
  for (std::size_t i = g.first; i < g.first + g.count; ++i) {
    if (!runs[i].summary.diverged) values.push_back(runs[i].summary.values[metric]);
  }
  return metric_statistics(values, higher_is_better(name));
}

std::string statistics_csv(const SweepContext& x, const std::vector<PlannedRun>& runs,
                           const std::vector<RunGroup>& groups) {
  std::string out = "controller";
  for (const ParameterRange& r : x.grid.ranges()) out.append(",").append(r.key);
  out += ",metric,runs,diverged,count,mean,std,worst\n";
  for (const RunGroup& g : groups) {
    std::string prefix = x.controllers[g.controller];
    const std::vector<std::size_t> index = x.grid.indices(g.grid_point);
    for (std::size_t k = 0; k < x.grid.ranges().size(); ++k) {
      prefix.append(",").append(x.grid.ranges()[k].text[index[k]]);
    }
    for (std::size_t m = 0; m < x.metrics.size(); ++m) {
      const MetricStatistics s = group_statistics(runs, g, m, x.metrics[m]);
      out += prefix + "," + x.metrics[m] + "," + std::to_string(g.count) + "," +
             std::to_string(g.diverged) + "," + std::to_string(s.count) + "," + csv_number(s.mean) +
             "," + csv_number(s.std) + "," + csv_number(s.worst) + "\n";
    }
  }
  return out;
}

// The run of a controller with the best first --metric among those that did not diverge.
const PlannedRun* best_run(const SweepContext& x, const std::vector<PlannedRun>& runs,
                           std::size_t controller) {
  const bool higher = higher_is_better(x.primary_name());
  const PlannedRun* best = nullptr;
  for (const PlannedRun& r : runs) {
    if (r.controller != controller || r.summary.diverged) continue;
    const double v = r.summary.values[x.primary()];
    if (!std::isfinite(v)) continue;
    const double b = best ? best->summary.values[x.primary()] : 0.0;
    if (!best || (higher ? v > b : v < b)) best = &r;
  }
  return best;
}

json sweep_json(const SweepContext& x, const std::vector<PlannedRun>& runs,
                const std::vector<RunGroup>& groups) {
  const SweepOptions& o = x.options;
  json j;
  j["command"] = "sweep";
  j["build"] = build_info_json();
  j["config"] = o.scenario.config.empty() ? json(nullptr) : json(o.scenario.config);
  j["overrides"] = o.scenario.overrides;
  j["controllers"] = x.controllers;
  j["parameters"] = json::array();
  for (const ParameterRange& r : x.grid.ranges()) {
    j["parameters"].push_back({{"key", r.key},
                               {"start", r.start},
                               {"stop", r.stop},
                               {"points", r.points},
                               {"log", r.logarithmic},
                               {"values", r.values},
                               {"unit", find_field(r.key) ? find_field(r.key)->unit : ""}});
  }
  j["grid_points"] = x.grid.size();
  j["metric"] = x.primary_name();
  json shown = json::array();
  for (const std::size_t m : x.shown) shown.push_back(x.metrics[m]);
  j["shown_metrics"] = shown;
  j["metric_names"] = x.metrics;
  json units = json::object();
  for (const std::string& m : x.metrics) units[m] = metric_unit(m);
  j["metric_units"] = units;
  j["error_definition"] = "e = tau_s - tau_d, tau_s the true spring torque";
  j["row_order"] = "controller (as listed), grid point (first parameter slowest), sample";
  if (x.monte_carlo()) {
    json p = json::array();
    for (const Perturbation& q : x.perturb) p.push_back({{"key", q.key}, {"relative", q.relative}});
    j["monte_carlo"] = {{"samples", o.monte_carlo},
                        {"seed", o.seed},
                        {"distribution", to_string(x.distribution)},
                        {"normal_truncation_sigma", kNormalTruncation},
                        {"perturbations", p},
                        {"statistics_over", "the samples that did not diverge"}};
  } else {
    j["monte_carlo"] = nullptr;
  }

  j["runs"] = json::array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const PlannedRun& r = runs[i];
    json run;
    run["index"] = i;
    run["controller"] = x.controllers[r.controller];
    run["parameters"] = point_json(x, r.grid_point);
    if (x.monte_carlo()) {
      run["sample"] = r.sample;
      json perturbed = json::object();
      for (std::size_t p = 0; p < x.perturb.size(); ++p) {
        perturbed[x.perturb[p].key] = json_number(r.perturbed[p]);
      }
      run["perturbed"] = perturbed;
    }
    run["divergence"] = {
        {"diverged", r.summary.diverged},
        {"reason", r.summary.divergence_reason},
        {"time", r.summary.diverged ? json_number(r.summary.divergence_time) : json(nullptr)}};
    json metrics = json::object();
    for (std::size_t m = 0; m < x.metrics.size(); ++m) {
      metrics[x.metrics[m]] = metric_json(r.summary, m);
    }
    run["metrics"] = metrics;
    j["runs"].push_back(run);
  }

  if (x.monte_carlo()) {
    j["statistics"] = json::array();
    for (const RunGroup& g : groups) {
      json s;
      s["controller"] = x.controllers[g.controller];
      s["parameters"] = point_json(x, g.grid_point);
      s["runs"] = g.count;
      s["diverged"] = g.diverged;
      json diverged_samples = json::array();
      for (std::size_t i = g.first; i < g.first + g.count; ++i) {
        if (runs[i].summary.diverged) diverged_samples.push_back(runs[i].sample);
      }
      s["diverged_samples"] = diverged_samples;
      json metrics = json::object();
      for (std::size_t m = 0; m < x.metrics.size(); ++m) {
        const MetricStatistics st = group_statistics(runs, g, m, x.metrics[m]);
        metrics[x.metrics[m]] = {{"count", st.count},
                                 {"mean", json_number(st.mean)},
                                 {"std", json_number(st.std)},
                                 {"worst", json_number(st.worst)}};
      }
      s["metrics"] = metrics;
      j["statistics"].push_back(s);
    }
  } else {
    // The best grid point of every controller for --metric.
    j["best"] = json::array();
    for (std::size_t c = 0; c < x.controllers.size(); ++c) {
      const PlannedRun* best = best_run(x, runs, c);
      j["best"].push_back({{"controller", x.controllers[c]},
                           {"metric", x.primary_name()},
                           {"value", best ? json(best->summary.values[x.primary()]) : json()},
                           {"parameters", best ? point_json(x, best->grid_point) : json()}});
    }
  }
  return j;
}

std::vector<std::string> point_cells(const SweepContext& x, std::size_t grid_point) {
  std::vector<std::string> cells;
  const std::vector<double> values = x.grid.point(grid_point);
  for (const double v : values) cells.push_back(display(v));
  return cells;
}

void print_summary(const SweepContext& x, const std::vector<PlannedRun>& runs,
                   const std::vector<RunGroup>& groups) {
  std::vector<std::string> header = {"controller"};
  for (const ParameterRange& r : x.grid.ranges()) header.push_back(r.key);
  if (!x.monte_carlo()) {
    for (const std::size_t m : x.shown) {
      header.push_back(x.metrics[m] + " [" + metric_unit(x.metrics[m]) + "]");
    }
    header.emplace_back("diverged");
    TextTable table(header);
    for (const PlannedRun& r : runs) {
      std::vector<std::string> row = {x.controllers[r.controller]};
      for (std::string& cell : point_cells(x, r.grid_point)) row.push_back(std::move(cell));
      for (const std::size_t m : x.shown) row.push_back(display(r.summary.values[m]));
      row.push_back(r.summary.diverged ? "yes (" + r.summary.divergence_reason + ")" : "no");
      table.add_row(row);
    }
    if (table.rows() <= kMaxPrintedRows) std::cout << table.render();
    const std::string& metric = x.primary_name();
    std::cout << (higher_is_better(metric) ? "highest " : "lowest ") << metric
              << " per controller (runs that did not diverge):\n";
    for (std::size_t c = 0; c < x.controllers.size(); ++c) {
      const PlannedRun* best = best_run(x, runs, c);
      std::cout << "  " << x.controllers[c] << ": ";
      if (!best) {
        std::cout << "none\n";
        continue;
      }
      std::cout << display(best->summary.values[x.primary()]) << " " << metric_unit(metric);
      const std::vector<std::size_t> index = x.grid.indices(best->grid_point);
      for (std::size_t k = 0; k < x.grid.ranges().size(); ++k) {
        std::cout << (k == 0 ? " at " : ", ") << x.grid.ranges()[k].key << "="
                  << x.grid.ranges()[k].text[index[k]];
      }
      std::cout << "\n";
    }
    return;
  }
  const bool one = x.shown.size() == 1;
  if (one) {
    std::cout << x.primary_name() << " [" << metric_unit(x.primary_name())
              << "] over the samples that did not diverge:\n";
  } else {
    std::cout << "Statistics over the samples that did not diverge:\n";
  }
  header.emplace_back("runs");
  header.emplace_back("diverged");
  for (const std::size_t m : x.shown) {
    const std::string prefix = one ? "" : x.metrics[m] + " ";
    for (const char* h : {"mean", "std", "worst"}) header.push_back(prefix + h);
  }
  TextTable table(header);
  for (const RunGroup& g : groups) {
    std::vector<std::string> row = {x.controllers[g.controller]};
    for (std::string& cell : point_cells(x, g.grid_point)) row.push_back(std::move(cell));
    row.push_back(std::to_string(g.count));
    row.push_back(std::to_string(g.diverged));
    for (const std::size_t m : x.shown) {
      const MetricStatistics st = group_statistics(runs, g, m, x.metrics[m]);
      row.push_back(display(st.mean));
      row.push_back(display(st.std, 2));
      row.push_back(display(st.worst));
    }
    table.add_row(row);
  }
  std::cout << table.render();
}

void run(const SweepOptions& o) {
  std::vector<ParameterRange> ranges;
  for (const std::string& spec : o.params) ranges.push_back(parse_parameter_range(spec));
  const SweepGrid grid(std::move(ranges));
  std::vector<Perturbation> perturb;
  for (const std::string& spec : o.perturb) perturb.push_back(parse_perturbation(spec));
  const PerturbationDistribution distribution = parse_distribution(o.distribution);
  if (o.monte_carlo > 0 && perturb.empty()) {
    throw UsageError("--monte-carlo " + std::to_string(o.monte_carlo) +
                     " needs at least one --perturb dotted.key=REL% (what to perturb)");
  }
  if (o.monte_carlo == 0 && !perturb.empty()) {
    throw UsageError("--perturb needs --monte-carlo N (how many perturbed samples)");
  }
  if (o.monte_carlo > kMaxSamples) {
    throw UsageError("--monte-carlo " + std::to_string(o.monte_carlo) +
                     " is too many: allowed 1 to " + std::to_string(kMaxSamples));
  }
  for (std::size_t p = 0; p < perturb.size(); ++p) {
    for (const ParameterRange& r : grid.ranges()) {
      if (r.key == perturb[p].key) {
        throw UsageError("--perturb '" + perturb[p].spec + "': " + r.key +
                         " is also swept by --param: perturb another field");
      }
    }
    for (std::size_t q = 0; q < p; ++q) {
      if (perturb[q].key == perturb[p].key) {
        throw UsageError("--perturb '" + perturb[p].spec + "': " + perturb[p].key +
                         " is perturbed twice");
      }
    }
  }

  ScenarioBuilder base;
  if (!o.scenario.config.empty()) base.merge_file(o.scenario.config);
  SweepContext x{o, controller_list(o), grid, perturb, distribution, {}, {}};
  std::vector<PlannedRun> runs = plan_runs(o, base, x.controllers, grid, perturb, distribution);
  if (o.scenario.controller.empty()) {
    x.controllers.front() = get_field(runs.front().scenario, "controller.kind");
  }

  x.metrics = summary_metric_names(runs.front().scenario);
  for (const PlannedRun& r : runs) {
    if (summary_metric_names(r.scenario) != x.metrics) {
      throw UsageError(
          "the runs of this sweep have different metric windows (human.schedule or "
          "reference.kind differ): sweep them separately");
    }
  }
  for (const std::string& name : split_list(o.metric)) {
    const auto found = std::find(x.metrics.begin(), x.metrics.end(), name);
    if (found == x.metrics.end()) {
      std::string names;
      for (const std::string& m : x.metrics) names += (names.empty() ? "" : ", ") + m;
      throw UsageError("--metric '" + name +
                       "': unknown metric for this scenario; one of: " + names);
    }
    x.shown.push_back(static_cast<std::size_t>(found - x.metrics.begin()));
  }
  if (x.shown.empty()) throw UsageError("--metric is empty: give a metric name");

  if (o.plot) require_plotting("drop --plot");
  // The largest trace decides: if it fits as many times as threads run at once, every run fits
  // (one read of the available memory, not one per run).
  const auto largest = std::max_element(runs.begin(), runs.end(), [](const auto& a, const auto& b) {
    return trace_bytes(a.scenario) < trace_bytes(b.scenario);
  });
  if (largest != runs.end()) {
    check_memory_for_runs(largest->scenario, std::min<std::size_t>(o.threads, runs.size()),
                          "the sweep");
  }
  OutputDirectory output(o.out, "sweep");
  const std::filesystem::path out(o.out);

  const auto started = std::chrono::steady_clock::now();
  ProgressReporter progress("sweep", runs.size(), "runs", progress_style(o.quiet));
  run_in_parallel(runs.size(), o.threads, [&](std::size_t i) {
    PlannedRun& r = runs[i];
    const SimulationResult result = simulate(r.scenario);
    r.summary = summarize_for_sweep(result.scenario, result.trace);
    progress.advance(r.summary.diverged);
  });
  progress.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  const std::vector<RunGroup> groups = run_groups(runs);
  write_text_file(output.path() / "sweep.csv", sweep_csv(x, runs));
  write_text_file(output.path() / "sweep.json", sweep_json(x, runs, groups).dump(2) + "\n");
  if (x.monte_carlo()) {
    write_text_file(output.path() / "statistics.csv", statistics_csv(x, runs, groups));
  }
  if (o.plot) render_plots("sweep", output.path(), {"--metric", x.primary_name()});
  output.commit();

  std::size_t diverged = 0;
  for (const PlannedRun& r : runs) diverged += r.summary.diverged ? 1 : 0;
  std::cout << "seaforce: sweep: " << runs.size() << " runs (" << x.controllers.size()
            << (x.controllers.size() == 1 ? " controller x " : " controllers x ") << grid.size()
            << (grid.size() == 1 ? " grid point" : " grid points");
  if (x.monte_carlo()) {
    std::cout << " x " << o.monte_carlo << " samples, " << to_string(distribution) << ", seed "
              << o.seed;
  }
  char timing[64];
  std::snprintf(timing, sizeof(timing), "%.2f", seconds);
  std::cout << ") on " << o.threads << (o.threads == 1 ? " thread" : " threads") << " in " << timing
            << " s, " << diverged << " diverged; wrote " << (out / "sweep.csv").string()
            << ", sweep.json" << (x.monte_carlo() ? ", statistics.csv" : "")
            << (o.plot ? ", sweep_*.png" : "") << "\n";
  print_summary(x, runs, groups);

  // Every file is written; a run with NaN or Inf makes the whole sweep untrustworthy.
  std::size_t non_finite = 0;
  const PlannedRun* first = nullptr;
  for (const PlannedRun& r : runs) {
    if (!r.summary.non_finite) continue;
    ++non_finite;
    if (!first) first = &r;
  }
  if (first) {
    throw NonFiniteResult("sweep: " + std::to_string(non_finite) + " of " +
                          std::to_string(runs.size()) +
                          " runs produced non-finite values (divergence_reason non_finite in "
                          "sweep.csv); the first, " +
                          run_label(x, *first) + ": " + *first->summary.non_finite);
  }
}

void add_sweep(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a scenario over a parameter grid and/or Monte Carlo plant perturbations for several "
      "controllers; write sweep.csv and sweep.json");
  add_scenario_options(*cmd, options->scenario);
  cmd->get_option("--controller")
      ->description(
          "Controllers to run, comma-separated (e.g. ila,ilar); default: the "
          "configuration's controller.kind");
  cmd->add_option("-p,--param", options->params,
                  "Sweep a numeric field: dotted.key=START:STOP:N[:log] (repeatable; the grid is "
                  "the cartesian product, first --param slowest)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option(
      "-m,--metric", options->metric,
      "Metrics summarised on stdout, comma-separated sweep.csv columns; the first picks "
      "the best point (default whole_run.rms)");
  cmd->add_option("-o,--out", options->out,
                  "Output directory, replaced as a whole at the end of a successful run")
      ->required();
  cmd->add_option("-j,--threads", options->threads, "Simulation threads (default 2)")
      ->check(CLI::Range(1u, 256u));
  cmd->add_option("--monte-carlo", options->monte_carlo,
                  "Perturbed samples per controller and grid point (needs --perturb)");
  cmd->add_option("--perturb", options->perturb,
                  "Perturb a real field by a relative amount around its value, e.g. "
                  "plant.spring_stiffness=5% (repeatable); the controller keeps its nominal model")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option("--distribution", options->distribution,
                  "Perturbation distribution: uniform in +-REL (default) or normal with std REL, "
                  "truncated at 3 std");
  cmd->add_option("--seed", options->seed, "Seed of the perturbations (default 1)");
  cmd->add_flag("-q,--quiet", options->quiet, "No progress on stderr");
  cmd->add_flag("--plot", options->plot,
                "Also write sweep_distribution.png and, for one or two --param, sweep_grid.png "
                "(needs Python with matplotlib and numpy)");
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kSweep("sweep", &add_sweep);

}  // namespace
}  // namespace seaforce::cli
