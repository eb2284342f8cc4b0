#include "sweep_output.hpp"

#include <iostream>

#include "build_info_json.hpp"
#include "run_metrics.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/core/validation.hpp"
#include "tools/text_table.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxPrintedRows = 60;

// NaN is "nan", never an empty cell: empty (and null in JSON) means "does not apply".
std::string metric_cell(const RunSummary& r, std::size_t m) {
  return r.defined[m] ? format_number(r.values[m]) : std::string();
}
json metric_json(const RunSummary& r, std::size_t m) {
  return r.defined[m] ? json_number(r.values[m]) : json(nullptr);
}

json point_json(const SweepLayout& layout, std::size_t grid_point) {
  json j = json::object();
  const std::vector<double> values = layout.grid.point(grid_point);
  for (std::size_t k = 0; k < values.size(); ++k) j[layout.grid.ranges()[k].key] = values[k];
  return j;
}

std::string point_text(const SweepLayout& layout, std::size_t grid_point) {
  std::string text;
  const std::vector<std::size_t> index = layout.grid.indices(grid_point);
  for (std::size_t k = 0; k < layout.grid.ranges().size(); ++k) {
    text.append(",").append(layout.grid.ranges()[k].text[index[k]]);
  }
  return text;
}

std::vector<std::string> point_cells(const SweepLayout& layout, std::size_t grid_point) {
  std::vector<std::string> cells;
  for (const double v : layout.grid.point(grid_point)) cells.push_back(display(v));
  return cells;
}

void print_grid_table(const SweepReport& x, std::vector<std::string> header) {
  const SweepLayout& layout = x.layout;
  for (const std::size_t m : x.shown) {
    header.push_back(layout.metrics[m] + " [" + metric_unit(layout.metrics[m]) + "]");
  }
  header.emplace_back("diverged");
  TextTable table(header);
  for (const SweepRow& r : x.rows) {
    const SweepRunIndex at = layout.locate(r.run);
    std::vector<std::string> row = {layout.controllers[at.controller]};
    for (std::string& cell : point_cells(layout, at.grid_point)) row.push_back(std::move(cell));
    for (const std::size_t m : x.shown) row.push_back(display(r.summary.values[m]));
    row.push_back(r.summary.diverged ? "yes (" + r.summary.divergence_reason + ")" : "no");
    table.add_row(row);
  }
  if (table.rows() <= kMaxPrintedRows) std::cout << table.render();
  const std::string& metric = x.primary_name();
  std::cout << (higher_is_better(metric) ? "highest " : "lowest ") << metric
            << " per controller (runs that did not diverge):\n";
  const std::vector<std::optional<std::size_t>> best = best_rows(layout, x.rows, x.primary());
  for (std::size_t c = 0; c < layout.controllers.size(); ++c) {
    std::cout << "  " << layout.controllers[c] << ": ";
    if (!best[c]) {
      std::cout << "none\n";
      continue;
    }
    const SweepRow& r = x.rows[*best[c]];
    std::cout << display(r.summary.values[x.primary()]) << " " << metric_unit(metric);
    const std::vector<std::size_t> index = layout.grid.indices(layout.locate(r.run).grid_point);
    for (std::size_t k = 0; k < layout.grid.ranges().size(); ++k) {
      std::cout << (k == 0 ? " at " : ", ") << layout.grid.ranges()[k].key << "="
                << layout.grid.ranges()[k].text[index[k]];
    }
    std::cout << "\n";
  }
}

}  // namespace

std::string sweep_csv_header(const SweepLayout& layout) {
  std::string out = "controller";
  for (const ParameterRange& r : layout.grid.ranges()) out.append(",").append(r.key);
  if (layout.is_monte_carlo()) {
    out += ",sample";
    for (const Perturbation& p : layout.perturbations) out.append(",").append(p.key);
  }
  out += ",diverged,divergence_reason";
  for (const std::string& m : layout.metrics) out.append(",").append(m);
  return out + "\n";
}

std::string sweep_csv_rows(const SweepLayout& layout, std::span<const SweepRow> rows) {
  std::string out;
  for (const SweepRow& r : rows) {
    const SweepRunIndex at = layout.locate(r.run);
    out += layout.controllers[at.controller];
    out += point_text(layout, at.grid_point);
    if (layout.is_monte_carlo()) {
      out.append(",").append(std::to_string(at.sample));
      for (const double v : r.perturbed) out.append(",").append(format_number(v));
    }
    out.append(r.summary.diverged ? ",1," : ",0,").append(r.summary.divergence_reason);
    for (std::size_t m = 0; m < r.summary.values.size(); ++m) {
      out.append(",").append(metric_cell(r.summary, m));
    }
    out += "\n";
  }
  return out;
}

std::string statistics_csv(const SweepReport& x) {
  const SweepLayout& layout = x.layout;
  std::string out = "controller";
  for (const ParameterRange& r : layout.grid.ranges()) out.append(",").append(r.key);
  out += ",metric,runs,diverged,count,mean,std,worst\n";
  for (const GroupStatistics& g : x.groups) {
    const std::string prefix = layout.controllers[g.controller] + point_text(layout, g.grid_point);
    for (std::size_t m = 0; m < layout.metrics.size(); ++m) {
      const MetricStatistics& s = g.metrics[m];
      out += prefix + "," + layout.metrics[m] + "," + std::to_string(g.runs) + "," +
             std::to_string(g.diverged) + "," + std::to_string(s.count) + "," +
             format_number(s.mean) + "," + format_number(s.std) + "," + format_number(s.worst) +
             "\n";
    }
  }
  return out;
}

json sweep_json_header(const SweepReport& x, const json& config,
                       const std::vector<std::string>& overrides) {
  const SweepLayout& layout = x.layout;
  json j;
  j["command"] = "sweep";
  j["build"] = build_info_json();
  j["config"] = config;
  j["overrides"] = overrides;
  j["controllers"] = layout.controllers;
  j["parameters"] = json::array();
  for (const ParameterRange& r : layout.grid.ranges()) {
    j["parameters"].push_back({{"key", r.key},
                               {"start", r.start},
                               {"stop", r.stop},
                               {"points", r.points},
                               {"log", r.logarithmic},
                               {"values", r.values},
                               {"unit", find_field(r.key) ? find_field(r.key)->unit : ""}});
  }
  j["grid_points"] = layout.grid.size();
  j["metric"] = x.primary_name();
  json shown = json::array();
  for (const std::size_t m : x.shown) shown.push_back(layout.metrics[m]);
  j["shown_metrics"] = shown;
  j["metric_names"] = layout.metrics;
  json units = json::object();
  for (const std::string& m : layout.metrics) units[m] = metric_unit(m);
  j["metric_units"] = units;
  j["error_definition"] = "e = tau_s - tau_d, tau_s the true spring torque";
  j["row_order"] = "controller (as listed), grid point (first parameter slowest), sample";
  if (layout.is_monte_carlo()) {
    json p = json::array();
    for (const Perturbation& q : layout.perturbations) {
      p.push_back({{"key", q.key}, {"relative", q.relative}});
    }
    j["monte_carlo"] = {{"samples", layout.monte_carlo},
                        {"seed", layout.seed},
                        {"distribution", to_string(layout.distribution)},
                        {"normal_truncation_sigma", kNormalTruncation},
                        {"perturbations", p},
                        {"statistics_over", "the samples that did not diverge"}};
  } else {
    j["monte_carlo"] = nullptr;
  }
  return j;
}

json runs_json(const SweepLayout& layout, std::span<const SweepRow> rows) {
  json runs = json::array();
  for (const SweepRow& r : rows) {
    const SweepRunIndex at = layout.locate(r.run);
    json run;
    run["index"] = r.run;
    run["controller"] = layout.controllers[at.controller];
    run["parameters"] = point_json(layout, at.grid_point);
    if (layout.is_monte_carlo()) {
      run["sample"] = at.sample;
      json perturbed = json::object();
      for (std::size_t p = 0; p < layout.perturbations.size(); ++p) {
        perturbed[layout.perturbations[p].key] = json_number(r.perturbed[p]);
      }
      run["perturbed"] = perturbed;
    }
    run["divergence"] = {
        {"diverged", r.summary.diverged},
        {"reason", r.summary.divergence_reason},
        {"time", r.summary.diverged ? json_number(r.summary.divergence_time) : json(nullptr)}};
    json metrics = json::object();
    for (std::size_t m = 0; m < layout.metrics.size(); ++m) {
      metrics[layout.metrics[m]] = metric_json(r.summary, m);
    }
    run["metrics"] = metrics;
    runs.push_back(run);
  }
  return runs;
}

void add_summary_json(json& j, const SweepReport& x) {
  const SweepLayout& layout = x.layout;
  if (layout.is_monte_carlo()) {
    j["statistics"] = json::array();
    for (const GroupStatistics& g : x.groups) {
      json s;
      s["controller"] = layout.controllers[g.controller];
      s["parameters"] = point_json(layout, g.grid_point);
      s["runs"] = g.runs;
      s["diverged"] = g.diverged;
      s["diverged_samples"] = g.diverged_samples;
      json metrics = json::object();
      for (std::size_t m = 0; m < layout.metrics.size(); ++m) {
        const MetricStatistics& st = g.metrics[m];
        metrics[layout.metrics[m]] = {{"count", st.count},
                                      {"mean", json_number(st.mean)},
                                      {"std", json_number(st.std)},
                                      {"worst", json_number(st.worst)}};
      }
      s["metrics"] = metrics;
      j["statistics"].push_back(s);
    }
    return;
  }
  // The best grid point of every controller for --metric.
  j["best"] = json::array();
  const std::vector<std::optional<std::size_t>> best = best_rows(layout, x.rows, x.primary());
  for (std::size_t c = 0; c < layout.controllers.size(); ++c) {
    const SweepRow* r = best[c] ? &x.rows[*best[c]] : nullptr;
    j["best"].push_back(
        {{"controller", layout.controllers[c]},
         {"metric", x.primary_name()},
         {"value", r ? json(r->summary.values[x.primary()]) : json()},
         {"parameters", r ? point_json(layout, layout.locate(r->run).grid_point) : json()}});
  }
}

void print_summary(const SweepReport& x) {
  const SweepLayout& layout = x.layout;
  std::vector<std::string> header = {"controller"};
  for (const ParameterRange& r : layout.grid.ranges()) header.push_back(r.key);
  if (!layout.is_monte_carlo()) {
    print_grid_table(x, std::move(header));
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
    const std::string prefix = one ? "" : layout.metrics[m] + " ";
    for (const char* h : {"mean", "std", "worst"}) header.push_back(prefix + h);
  }
  TextTable table(header);
  for (const GroupStatistics& g : x.groups) {
    std::vector<std::string> row = {layout.controllers[g.controller]};
    for (std::string& cell : point_cells(layout, g.grid_point)) row.push_back(std::move(cell));
    row.push_back(std::to_string(g.runs));
    row.push_back(std::to_string(g.diverged));
    for (const std::size_t m : x.shown) {
      const MetricStatistics& st = g.metrics[m];
      row.push_back(display(st.mean));
      row.push_back(display(st.std, 2));
      row.push_back(display(st.worst));
    }
    table.add_row(row);
  }
  std::cout << table.render();
}

}  // namespace seaforce::cli
