#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "run_metrics.hpp"
#include "seaforce/core/numeric.hpp"
#include "tools/run_summary.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

bool is_periodic(const ReferenceParameters& r) {
  return (r.kind == ReferenceKind::kSine || r.kind == ReferenceKind::kSquare) && r.frequency > 0;
}

// A number at a JSON path, NaN for null, a missing key or a window that failed.
double at(const json& j, std::initializer_list<const char*> path) {
  const json* node = &j;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return kNaN;
    node = &(*node)[key];
  }
  return node->is_number() ? node->get<double>() : kNaN;
}

bool has_boundary_layer(ControllerKind kind) {
  return kind == ControllerKind::kIla || kind == ControllerKind::kIlar;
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
  r.values.push_back(at(m, {"whole_run", "error", "rms"}));
  r.values.push_back(at(m, {"whole_run", "error", "max_abs"}));
  for (const MetricWindow& w : metric_windows(s)) {
    if (w.name == "whole_run") continue;
    const json& window = m["windows"].contains(w.name) ? m["windows"][w.name] : json();
    if (periodic) {
      for (const char* key : {"rms_mean", "rms_std", "max_mean", "max_std"}) {
        r.values.push_back(at(window, {"periodic", key}));
      }
    } else {
      r.values.push_back(at(window, {"error", "rms"}));
      r.values.push_back(at(window, {"error", "max_abs"}));
    }
  }
  r.values.push_back(at(m, {"whole_run", "chattering", "rms_above_cutoff"}));
  r.values.push_back(at(m, {"whole_run", "chattering", "total_variation_rate"}));
  r.values.push_back(at(m, {"whole_run", "effort", "rms"}));
  r.values.push_back(at(m, {"whole_run", "effort", "max_abs"}));
  r.values.push_back(at(m, {"saturated_fraction"}));

  // The sliding variable: NaN rows are the controllers that have none (PID, PD).
  const std::span<const double> w = trace.column("w");
  double max_abs_w = kNaN;
  std::size_t defined = 0;
  std::size_t inside = 0;
  for (const double x : w) {
    if (std::isnan(x)) continue;
    ++defined;
    max_abs_w = std::isnan(max_abs_w) ? std::abs(x) : std::max(max_abs_w, std::abs(x));
    if (std::abs(x) <= s.controller.boundary_layer) ++inside;
  }
  r.values.push_back(max_abs_w);
  r.values.push_back(has_boundary_layer(s.controller.kind) && defined > 0
                         ? static_cast<double>(inside) / static_cast<double>(defined)
                         : kNaN);

  const json& d = m["divergence"];
  if (d.is_object()) {
    r.diverged = d.value("diverged", false);
    r.divergence_reason = d.value("reason", std::string("none"));
    r.divergence_time = at(d, {"time"});
  } else {
    r.divergence_time = kNaN;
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
