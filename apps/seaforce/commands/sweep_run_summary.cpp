#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "run_metrics.hpp"
#include "seaforce/analysis/metrics.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "tools/run_summary.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

bool is_periodic(const ReferenceParameters& r) {
  return (r.kind == ReferenceKind::kSine || r.kind == ReferenceKind::kSquare) && r.frequency > 0;
}

// A number at a JSON path: nullopt (undefined) for null, a missing key or a window that
// failed; the strings of json_number() for NaN and the infinities.
std::optional<double> at(const json& j, std::initializer_list<const char*> path) {
  const json* node = &j;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return std::nullopt;
    node = &(*node)[key];
  }
  if (node->is_number()) return node->get<double>();
  if (*node == "nan") return kNaN;
  if (*node == "inf") return kInf;
  if (*node == "-inf") return -kInf;
  return std::nullopt;
}

void add(RunSummary& r, std::optional<double> value) {
  r.values.push_back(value.value_or(kNaN));
  r.defined.push_back(value.has_value());
}

}  // namespace

std::vector<std::string> summary_metric_names(const Scenario& s) {
  std::vector<std::string> names = {"whole_run.rms", "whole_run.max_abs"};
  const bool periodic = is_periodic(s.reference);
  for (const MetricWindow& w : metric_windows(s)) {
    if (w.name == "whole_run") continue;
    if (periodic) {
      for (const char* m : {".rms_mean", ".rms_std", ".max_mean", ".max_std"}) {
        names.push_back(w.name + m);
      }
    } else {
      names.push_back(w.name + ".rms");
      names.push_back(w.name + ".max_abs");
    }
  }
  for (const char* m :
       {"chattering.rms_above_cutoff", "chattering.total_variation_rate", "effort.rms",
        "effort.max_abs", "saturated_fraction", "sliding.max_abs_w", "sliding.inside_boundary"}) {
    names.emplace_back(m);
  }
  return names;
}

RunSummary summarize_for_sweep(const Scenario& s, const Trace& trace) {
  const json m = run_metrics_json(s, trace);
  RunSummary r;
  const bool periodic = is_periodic(s.reference);
  add(r, at(m, {"whole_run", "error", "rms"}));
  add(r, at(m, {"whole_run", "error", "max_abs"}));
  for (const MetricWindow& w : metric_windows(s)) {
    if (w.name == "whole_run") continue;
    const json& window = m["windows"].contains(w.name) ? m["windows"][w.name] : json();
    if (periodic) {
      for (const char* key : {"rms_mean", "rms_std", "max_mean", "max_std"}) {
        add(r, at(window, {"periodic", key}));
      }
    } else {
      add(r, at(window, {"error", "rms"}));
      add(r, at(window, {"error", "max_abs"}));
    }
  }
  add(r, at(m, {"whole_run", "chattering", "rms_above_cutoff"}));
  add(r, at(m, {"whole_run", "chattering", "total_variation_rate"}));
  add(r, at(m, {"whole_run", "effort", "rms"}));
  add(r, at(m, {"whole_run", "effort", "max_abs"}));
  add(r, at(m, {"saturated_fraction"}));

  // The sliding variable: undefined for the controllers that have none (PID, PD); a NaN of a
  // controller that has one propagates.
  const std::span<const double> w = trace.column("w");
  const bool has_w = outputs_sliding_variable(s.controller.kind()) && !w.empty();
  std::size_t inside = 0;
  const double* boundary_layer = find_number(s.controller, "boundary_layer");
  for (const double x : w) {
    inside += boundary_layer != nullptr && std::abs(x) <= *boundary_layer ? 1 : 0;
  }
  add(r, has_w ? std::optional<double>(max_abs(w)) : std::nullopt);
  add(r, has_w && boundary_layer != nullptr
             ? std::optional<double>(static_cast<double>(inside) / static_cast<double>(w.size()))
             : std::nullopt);

  r.non_finite = describe_non_finite(trace);
  const json& d = m["divergence"];
  if (d.is_object()) {
    r.diverged = d.value("diverged", false);
    r.divergence_reason = d.value("reason", std::string("none"));
    r.divergence_time = at(d, {"time"}).value_or(kNaN);
  } else {
    r.divergence_time = kNaN;
  }
  if (r.non_finite && r.divergence_reason != "non_finite") {
    // A NaN outside tau_d, tau_s and tau_m (e.g. the human torque) is a failed run all the same.
    r.diverged = true;
    r.divergence_reason = "non_finite";
  }
  return r;
}

std::string metric_unit(std::string_view name) {
  if (name == "saturated_fraction" || name == "sliding.inside_boundary") return "-";
  if (name == "chattering.total_variation_rate" || name == "sliding.max_abs_w") return "Nm/s";
  return "Nm";
}

bool higher_is_better(std::string_view name) noexcept { return name == "sliding.inside_boundary"; }

}  // namespace seaforce::cli
