#include "seaforce/sweep/sweep_plan.hpp"

#include <cmath>
#include <exception>

#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/portable_random.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/sweep/run_summary.hpp"

namespace seaforce {
namespace {

std::string trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return std::string(s);
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ",") + item;
  return text;
}

void check_monte_carlo(const SweepSpec& spec, const SweepGrid& grid,
                       const std::vector<Perturbation>& perturb) {
  if (spec.monte_carlo > 0 && perturb.empty()) {
    throw ConfigError("--monte-carlo " + std::to_string(spec.monte_carlo) +
                      " needs at least one --perturb dotted.key=REL% (what to perturb)");
  }
  if (spec.monte_carlo == 0 && !perturb.empty()) {
    throw ConfigError("--perturb needs --monte-carlo N (how many perturbed samples)");
  }
  if (spec.monte_carlo > kMaxSweepSamples) {
    throw ConfigError("--monte-carlo " + std::to_string(spec.monte_carlo) +
                      " is too many: allowed 1 to " + std::to_string(kMaxSweepSamples));
  }
  for (std::size_t p = 0; p < perturb.size(); ++p) {
    for (const ParameterRange& r : grid.ranges()) {
      if (r.key == perturb[p].key) {
        throw ConfigError("--perturb '" + perturb[p].spec + "': " + r.key +
                          " is also swept by --param: perturb another field");
      }
    }
    for (std::size_t q = 0; q < p; ++q) {
      if (perturb[q].key == perturb[p].key) {
        throw ConfigError("--perturb '" + perturb[p].spec + "': " + perturb[p].key +
                          " is perturbed twice");
      }
    }
  }
}

// The controllers to run: the list, or one entry for the base scenario's own controller (named
// once its scenario is built).
std::vector<std::string> controller_list(const SweepSpec& spec) {
  if (spec.controllers.empty()) return {""};
  for (const std::string& assignment : spec.overrides) {
    if (trim(assignment.substr(0, assignment.find('='))) == "controller.kind") {
      throw ConfigError("--set '" + assignment +
                        "' would replace every controller of --controller: give the list alone");
    }
  }
  const std::string list = joined(spec.controllers);
  for (std::size_t i = 0; i < spec.controllers.size(); ++i) {
    if (spec.controllers[i].empty()) {
      throw ConfigError("--controller '" + list +
                        "': an empty name in the list: expected NAME[,NAME...]");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (spec.controllers[i] == spec.controllers[j]) {
        throw ConfigError("--controller '" + list + "': " + spec.controllers[i] +
                          " is listed twice");
      }
    }
  }
  return spec.controllers;
}

std::uint64_t plan_fingerprint(const SweepLayout& layout, const std::vector<Scenario>& points) {
  std::string text = "controllers " + joined(layout.controllers) + "\n";
  for (const ParameterRange& r : layout.grid.ranges())
    text += "param " + r.key + "=" + joined(r.text) + "\n";
  text += "monte_carlo " + std::to_string(layout.monte_carlo) + " seed " +
          std::to_string(layout.seed) + " " + std::string(to_string(layout.distribution)) + "\n";
  for (const Perturbation& p : layout.perturbations) {
    text += "perturb " + p.key + "=" + format_number(p.relative) + "\n";
  }
  text += "metrics " + joined(layout.metrics) + "\n";
  for (const Scenario& s : points) text += to_yaml(s);
  return fnv1a_64(text);
}

}  // namespace

SweepRunIndex SweepLayout::locate(std::size_t run) const noexcept {
  const std::size_t per_controller = grid.size() * samples();
  return {run / per_controller, (run % per_controller) / samples(), run % samples()};
}

std::size_t SweepLayout::metric_index(std::string_view name) const noexcept {
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    if (metrics[m] == name) return m;
  }
  return metrics.size();
}

std::string SweepLayout::run_label(std::size_t run) const {
  const SweepRunIndex at = locate(run);
  std::string label = controllers[at.controller];
  const std::vector<std::size_t> index = grid.indices(at.grid_point);
  for (std::size_t k = 0; k < grid.ranges().size(); ++k) {
    label += " " + grid.ranges()[k].key + "=" + grid.ranges()[k].text[index[k]];
  }
  if (is_monte_carlo()) label += " sample " + std::to_string(at.sample);
  return label;
}

SweepPlan::SweepPlan(const ScenarioBuilder& base, const SweepSpec& spec) {
  std::vector<ParameterRange> ranges;
  for (const std::string& text : spec.parameters) ranges.push_back(parse_parameter_range(text));
  layout_.grid = SweepGrid(std::move(ranges));
  for (const std::string& text : spec.perturbations) {
    layout_.perturbations.push_back(parse_perturbation(text));
  }
  check_monte_carlo(spec, layout_.grid, layout_.perturbations);
  layout_.monte_carlo = spec.monte_carlo;
  layout_.distribution = spec.distribution;
  layout_.seed = spec.seed;
  layout_.controllers = controller_list(spec);

  const SweepGrid& grid = layout_.grid;
  const std::vector<Perturbation>& perturb = layout_.perturbations;
  const std::size_t samples = layout_.samples();
  if (layout_.controllers.size() * grid.size() > kMaxSweepRuns / samples) {
    throw ConfigError("the sweep has more than " + std::to_string(kMaxSweepRuns) +
                      " runs: use fewer controllers, grid points or samples");
  }
  const std::string controller_option = "--controller '" + joined(spec.controllers) + "'";
  std::vector<bool> warned(perturb.size(), false);
  points_.reserve(layout_.controllers.size() * grid.size());
  for (const std::string& controller : layout_.controllers) {
    for (std::size_t g = 0; g < grid.size(); ++g) {
      ScenarioBuilder builder = base;
      if (!spec.controllers.empty()) builder.set("controller.kind", controller, controller_option);
      for (const std::string& assignment : spec.overrides) builder.apply_override(assignment);
      const std::vector<std::size_t> index = grid.indices(g);
      for (std::size_t k = 0; k < grid.ranges().size(); ++k) {
        const ParameterRange& r = grid.ranges()[k];
        builder.set(r.key, r.text[index[k]],
                    "--param '" + r.spec + "' at " + r.key + "=" + r.text[index[k]]);
      }
      const Scenario& point = points_.emplace_back(builder.build());
      for (std::size_t p = 0; p < perturb.size(); ++p) {
        const double nominal = get_number_field(point, perturb[p].key);
        if (!std::isfinite(nominal)) {
          throw ConfigError("--perturb '" + perturb[p].spec + "': " + perturb[p].key + " is " +
                            get_field(point, perturb[p].key) +
                            ", not a number: give it a value to perturb with --set");
        }
        if (nominal == 0.0 && !warned[p]) {
          warnings_.push_back("--perturb '" + perturb[p].spec + "': " + perturb[p].key +
                              " is 0, which a relative perturbation leaves at 0");
          warned[p] = true;
        }
      }
      if (perturb.empty()) continue;
      for (std::size_t m = 0; m < samples; ++m) {
        const std::size_t run = (points_.size() - 1) * samples + m;
        if (const auto problem = scenario(run).validate()) {
          throw ConfigError("--perturb, sample " + std::to_string(m) + ": " + *problem +
                            " (the perturbation is too large for this field)");
        }
      }
    }
  }
  if (spec.controllers.empty()) {
    layout_.controllers.front() = get_field(points_.front(), "controller.kind");
  }
  layout_.metrics = summary_metric_names(points_.front());
  for (const Scenario& point : points_) {
    if (summary_metric_names(point) != layout_.metrics) {
      throw ConfigError(
          "the runs of this sweep have different metric windows (human.schedule or "
          "reference.kind differ): sweep them separately");
    }
  }
  fingerprint_ = plan_fingerprint(layout_, points_);
}

const Scenario& SweepPlan::point_scenario(std::size_t controller, std::size_t grid_point) const {
  return points_.at(controller * layout_.grid.size() + grid_point);
}

std::vector<double> SweepPlan::perturbed_values(std::size_t run) const {
  const SweepRunIndex at = layout_.locate(run);
  const Scenario& point = point_scenario(at.controller, at.grid_point);
  std::vector<double> values;
  values.reserve(layout_.perturbations.size());
  for (const Perturbation& p : layout_.perturbations) {
    values.push_back(get_number_field(point, p.key) *
                     perturbation_factor(layout_.seed, at.sample, p, layout_.distribution));
  }
  return values;
}

Scenario SweepPlan::scenario(std::size_t run) const {
  const SweepRunIndex at = layout_.locate(run);
  Scenario s = point_scenario(at.controller, at.grid_point);
  const std::vector<double> values = perturbed_values(run);
  for (std::size_t p = 0; p < values.size(); ++p) {
    set_field(s, layout_.perturbations[p].key, format_number(values[p]));
  }
  return s;
}

}  // namespace seaforce
