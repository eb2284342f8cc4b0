// Calibrator's constructor: every check of the spec against the scenarios, before any search.

#include <algorithm>
#include <cmath>
#include <set>

#include "seaforce/calibration/calibrator.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/control/controller_registry.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {
namespace {

std::string parameter_name(std::size_t j) { return "parameters[" + std::to_string(j) + "]"; }

std::string target_name(std::size_t i, const CalibrationTarget& t) {
  return "targets[" + std::to_string(i) + "] (" + t.id + ")";
}

[[noreturn]] void reject(const std::string& what) { throw ConfigError(what); }

void check_parameter(const CalibrationParameter& p, std::size_t j) {
  const std::string name = parameter_name(j);
  const FieldInfo* field = find_field(p.path);
  if (field == nullptr) reject(name + ".path: " + unknown_key_message(p.path));
  if (field->type != FieldType::kNumber) {
    reject(name + ".path = " + p.path + " is of type " + std::string(to_string(field->type)) +
           ": only number fields can be calibrated");
  }
  if (!(std::isfinite(p.lower) && std::isfinite(p.upper) && p.lower < p.upper)) {
    reject(name + ".lower = " + format_number(p.lower) + ", upper = " + format_number(p.upper) +
           ": expected finite bounds with lower < upper [" + field->unit + "]");
  }
  if (p.log && !(p.lower > 0.0)) {
    reject(name + ".lower = " + format_number(p.lower) +
           " with log: true: allowed (0, upper) (a geometric search needs positive bounds)");
  }
}

}  // namespace

Calibrator::Calibrator(CalibrationSpec spec) : spec_(std::move(spec)) {
  if (spec_.parameters.empty()) reject("parameters: none given: name at least one field to fit");
  if (spec_.targets.empty()) reject("targets: none given");
  std::set<std::string, std::less<>> paths, ids;
  for (std::size_t j = 0; j < spec_.parameters.size(); ++j) {
    check_parameter(spec_.parameters[j], j);
    if (!paths.insert(spec_.parameters[j].path).second) {
      reject(parameter_name(j) + ".path = " + spec_.parameters[j].path + ": given twice");
    }
  }

  // The scenario files, each read once, and the distinct runs.
  std::size_t fit = 0;
  for (std::size_t i = 0; i < spec_.targets.size(); ++i) {
    CalibrationTarget& t = spec_.targets[i];
    if (t.id.empty()) reject("targets[" + std::to_string(i) + "].id: empty");
    const std::string name = target_name(i, t);
    if (!ids.insert(t.id).second) reject(name + ".id: given twice");
    fit += t.role == TargetRole::kFit ? 1 : 0;
    if (!std::isfinite(t.paper))
      reject(name + ".paper = " + format_number(t.paper) + ": expected a finite number");
    if (!(std::isfinite(t.effective_scale()) && t.effective_scale() > 0.0)) {
      reject(name + ".scale = " + format_number(t.effective_scale()) +
             ": allowed (0, inf) (without scale, |paper| must be > 0)");
    }
    if (!(std::isfinite(t.weight) && t.weight > 0.0)) {
      reject(name + ".weight = " + format_number(t.weight) + ": allowed (0, inf)");
    }
    if (!(std::isfinite(t.settle_time) && t.settle_time >= 0.0)) {
      reject(name + ".settle_time = " + format_number(t.settle_time) + ": allowed [0, inf) s");
    }
    const auto file = std::find(base_files_.begin(), base_files_.end(), t.config);
    std::size_t config = static_cast<std::size_t>(file - base_files_.begin());
    if (file == base_files_.end()) {
      ScenarioBuilder b;
      try {
        b.merge_file(spec_.configs_dir / t.config);
      } catch (const ConfigError& e) {
        reject(name + ".config = " + t.config + ": " + e.what());
      }
      bases_.push_back(std::move(b));
      base_files_.push_back(t.config);
      config = bases_.size() - 1;
    }
    // The shipped scenario of this target: its metric must be defined for its run.
    Run run{config, t.overrides, t.settle_time};
    Scenario shipped;
    try {
      ScenarioBuilder b = bases_[config];
      for (const std::string& o : t.overrides) b.apply_override(o);
      shipped = b.build();
    } catch (const ConfigError& e) {
      reject(name + ".set: " + e.what());
    }
    const bool periodic = info(t.metric).periodic;
    if (periodic) {
      if (shipped.reference.kind != ReferenceKind::kSine || !(shipped.reference.frequency > 0.0)) {
        reject(name + ".metric = " + std::string(to_string(t.metric)) +
               ": needs a sine reference (the scenario's reference.kind is " +
               get_field(shipped, "reference.kind") + ")");
      }
      const std::size_t periods =
          spec_.quick && t.periods > kQuickPeriods ? kQuickPeriods : t.periods;
      const double period = 1.0 / shipped.reference.frequency;
      if (periods > 0) {
        run.overrides.push_back(
            "sim.duration=" + format_number(t.settle_time + static_cast<double>(periods) * period));
      } else if (shipped.sim.duration - t.settle_time < period) {
        reject(name + ".settle_time = " + format_number(t.settle_time) +
               " s leaves no whole period of the " + format_number(shipped.sim.duration) +
               " s run: allowed [0, " + format_number(shipped.sim.duration - period) +
               "] s, or give periods");
      }
    } else {
      if (t.periods != 0) {
        reject(name + ".periods = " + std::to_string(t.periods) + ": " +
               std::string(to_string(t.metric)) + " is not a periodic metric: allowed 0");
      }
      if (shipped.reference.kind != ReferenceKind::kStep) {
        reject(name + ".metric = " + std::string(to_string(t.metric)) +
               ": needs a step reference (the scenario's reference.kind is " +
               get_field(shipped, "reference.kind") + ")");
      }
      if (!outputs_sliding_variable(shipped.controller.kind())) {
        reject(name + ".metric = " + std::string(to_string(t.metric)) + ": controller.kind " +
               get_field(shipped, "controller.kind") + " has no sliding variable w");
      }
    }
    // Targets that read the same simulation share it (the settling time only changes metrics,
    // but it is part of what a run measures).
    std::size_t index = 0;
    while (index < runs_.size() &&
           !(runs_[index].config == run.config && runs_[index].overrides == run.overrides &&
             runs_[index].settle_time == run.settle_time)) {
      ++index;
    }
    if (index == runs_.size()) runs_.push_back(std::move(run));
    target_run_.push_back(index);
  }
  if (fit == 0) reject("targets: none has role fit: the search would have nothing to fit");

  // Starts and bounds, against every target's scenario (a cross-field rule may narrow a range).
  for (std::size_t j = 0; j < spec_.parameters.size(); ++j) {
    CalibrationParameter& p = spec_.parameters[j];
    shipped_.push_back(get_number_field(scenario(0, {}), p.path));
    const bool given = !std::isnan(p.start);
    if (!given) p.start = shipped_.back();
    if (!(p.start >= p.lower && p.start <= p.upper)) {
      reject(parameter_name(j) + ".start = " + format_number(p.start) + " is outside [" +
             format_number(p.lower) + ", " + format_number(p.upper) + "]" +
             (given ? "" : " (the value in the first target's scenario: give start)"));
    }
  }
  std::vector<double> probe;
  for (const CalibrationParameter& p : spec_.parameters) probe.push_back(p.start);
  for (std::size_t j = 0; j < spec_.parameters.size(); ++j) {
    for (const double bound : {spec_.parameters[j].lower, spec_.parameters[j].upper}) {
      std::vector<double> at = probe;
      at[j] = bound;
      for (std::size_t i = 0; i < spec_.targets.size(); ++i) {
        try {
          (void)scenario(i, at);
        } catch (const ConfigError& e) {
          reject(parameter_name(j) + " (" + spec_.parameters[j].path + ") bound " +
                 format_number(bound) + " in " + target_name(i, spec_.targets[i]) + ": " +
                 e.what());
        }
      }
    }
  }

  if (spec_.starts == 0) reject("starts = 0: allowed 1 or more");
  const std::size_t minimum =
      minimum_budget_per_start(spec_.optimizer, spec_.parameters.size()) * spec_.starts;
  if (spec_.budget < minimum) {
    reject("budget = " + std::to_string(spec_.budget) + ": allowed " + std::to_string(minimum) +
           " or more (" + std::string(to_string(spec_.optimizer)) + " needs " +
           std::to_string(minimum / spec_.starts) + " evaluations per start for " +
           std::to_string(spec_.parameters.size()) + " parameters, " +
           std::to_string(spec_.starts) + " start(s))");
  }
  if (spec_.seed && spec_.starts < 2) {
    reject("seed = " + std::to_string(*spec_.seed) +
           ": the seed only draws the starts after the first, and starts = 1: give starts >= 2 "
           "or no seed");
  }
  if (spec_.threads == 0) reject("threads = 0: allowed 1 or more");
}

}  // namespace seaforce
