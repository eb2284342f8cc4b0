/// seaforce calibrate --spec FILE.yaml --out DIR [--budget N] [--seed S] [--quick] [--threads N]
///
/// Fits the free model parameters of a calibration spec (calibration/calibration_spec.hpp;
/// configs/calibration/paper.yaml) to its `fit` targets, then evaluates every target with the
/// shipped scenarios and with the fitted model (calibration/calibrator.hpp). Writes
///   DIR/calibrated.yaml  the fitted values as a partial scenario, to merge after a shipped file
///                        (`seaforce reproduce --model DIR/calibrated.yaml`); only when the fit
///                        has a finite cost and every target a value with it
///   DIR/calibrate.json   the spec, every evaluation, each start, the fit and per target the
///                        paper's, the shipped and the fitted value with its role
///   DIR/calibrate.txt    the tables printed on stdout
/// Exits 5 (exit_codes.hpp), after writing calibrate.json and calibrate.txt but no
/// calibrated.yaml, when no evaluation is finite or a target has no value with the fitted model.

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "build_info_json.hpp"
#include "command_registry.hpp"
#include "exit_codes.hpp"
#include "json_number.hpp"
#include "output_directory.hpp"
#include "seaforce/calibration/calibrator.hpp"
#include "tools/text_table.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

struct CalibrateOptions {
  std::string spec;
  std::string out;
  std::optional<std::size_t> budget;
  std::optional<std::uint64_t> seed;
  bool quick = false;
  unsigned threads = 2;
  bool quiet = false;
};

json number(double value) { return json_number(value, NanMeaning::kNoValue); }

json values_json(const CalibrationSpec& spec, const std::vector<double>& values) {
  json j = json::object();
  for (std::size_t i = 0; i < values.size(); ++i) j[spec.parameters[i].path] = number(values[i]);
  return j;
}

json calibrate_json(const CalibrateOptions& o, const Calibrator& c, const CalibrationResult& r) {
  const CalibrationSpec& s = c.spec();
  json j;
  j["command"] = "calibrate";
  j["build"] = build_info_json();
  j["spec"] = o.spec;
  j["configs"] = s.configs_dir.lexically_normal().string();
  j["quick"] = s.quick;
  j["objective"] =
      "sum over fit targets of (weight (model - paper) / scale)^2, scale |paper| unless given";
  j["optimizer"] = {{"library", "nlopt"},
                    {"algorithm", to_string(s.optimizer)},
                    {"budget", s.budget},
                    {"starts", s.starts},
                    {"seed", s.seed ? json(*s.seed) : json(nullptr)},
                    {"space", "unit box of the parameters (log-scaled where log: true)"}};
  j["parameters"] = json::array();
  for (std::size_t i = 0; i < s.parameters.size(); ++i) {
    const CalibrationParameter& p = s.parameters[i];
    j["parameters"].push_back({{"path", p.path},
                               {"lower", p.lower},
                               {"upper", p.upper},
                               {"log", p.log},
                               {"shipped", number(r.shipped[i])},
                               {"start", number(r.start[i])},
                               {"fitted", r.fitted.empty() ? json(nullptr) : number(r.fitted[i])}});
  }
  j["targets"] = json::array();
  for (std::size_t t = 0; t < s.targets.size(); ++t) {
    const CalibrationTarget& x = s.targets[t];
    const TargetOutcome& y = r.targets[t];
    j["targets"].push_back({{"id", x.id},
                            {"source", x.source},
                            {"role", to_string(x.role)},
                            {"config", x.config},
                            {"set", x.overrides},
                            {"metric", to_string(x.metric)},
                            {"unit", info(x.metric).unit},
                            {"paper", x.paper},
                            {"scale", x.effective_scale()},
                            {"weight", x.weight},
                            {"before", number(y.before)},
                            {"after", number(y.after)},
                            {"relative_error_before", number(y.relative_error_before)},
                            {"relative_error_after", number(y.relative_error_after)},
                            {"failure_before", y.failure_before},
                            {"failure_after", y.failure_after}});
  }
  j["starts"] = json::array();
  for (const StartOutcome& st : r.starts) {
    j["starts"].push_back({{"from", values_json(s, st.from)},
                           {"evaluations", st.evaluations},
                           {"termination", st.termination},
                           {"best_cost", number(st.best_cost)}});
  }
  j["evaluations"] = json::array();
  for (const CalibrationEvaluation& e : r.evaluations) {
    json fit = json::object(), failures = json::object();
    for (std::size_t t = 0; t < s.targets.size(); ++t) {
      if (s.targets[t].role != TargetRole::kFit) continue;
      fit[s.targets[t].id] = number(e.targets.values[t]);
      if (!e.targets.failures[t].empty()) failures[s.targets[t].id] = e.targets.failures[t];
    }
    j["evaluations"].push_back({{"index", e.index},
                                {"start", e.start},
                                {"parameters", values_json(s, e.values)},
                                {"fit_targets", fit},
                                {"failures", failures},
                                {"cost", number(e.cost)},
                                {"best_cost_so_far", number(e.best_cost_so_far)}});
  }
  j["best"] = r.best ? json(*r.best) : json(nullptr);
  j["fitted"] = r.fitted.empty() ? json(nullptr) : values_json(s, r.fitted);
  j["cost_before"] = number(r.cost_before);
  j["cost_after"] = number(r.cost_after);
  j["ok"] = r.ok;
  j["failure"] = r.failure.empty() ? json(nullptr) : json(r.failure);
  return j;
}

std::string percent(double relative) {
  if (!std::isfinite(relative)) return "n/a";
  char text[32];
  // + 0.0 turns a rounded -0 into 0, so that a match prints as +0 %.
  std::snprintf(text, sizeof(text), "%+.0f %%", std::round(100.0 * relative) + 0.0);
  return text;
}

std::string tables(const Calibrator& c, const CalibrationResult& r) {
  const CalibrationSpec& s = c.spec();
  std::ostringstream out;
  TextTable parameters({"parameter", "shipped", "fitted", "box"});
  for (std::size_t i = 0; i < s.parameters.size(); ++i) {
    const CalibrationParameter& p = s.parameters[i];
    parameters.add_row(
        {p.path, display(r.shipped[i]), r.fitted.empty() ? "none" : display(r.fitted[i]),
         "[" + display(p.lower) + ", " + display(p.upper) + "]" + (p.log ? " log" : "")});
  }
  out << parameters.render("  ");
  out << "\n";
  TextTable targets(
      {"target", "role", "unit", "paper", "shipped", "fitted", "error shipped", "error fitted"});
  for (std::size_t t = 0; t < s.targets.size(); ++t) {
    const CalibrationTarget& x = s.targets[t];
    const TargetOutcome& y = r.targets[t];
    targets.add_row({x.id, std::string(to_string(x.role)), std::string(info(x.metric).unit),
                     display(x.paper, 3), display(y.before, 3), display(y.after, 3),
                     percent(y.relative_error_before), percent(y.relative_error_after)});
  }
  out << targets.render("  ");
  out << "\n  fit cost (sum of squared relative errors): shipped " << display(r.cost_before)
      << ", fitted " << display(r.cost_after) << "\n";
  return out.str();
}

void run(const CalibrateOptions& o) {
  CalibrationSpec spec = load_calibration_spec(o.spec);
  if (o.budget) spec.budget = *o.budget;
  if (o.seed) spec.seed = *o.seed;
  spec.quick = o.quick;
  spec.threads = o.threads;
  const Calibrator calibrator(std::move(spec));
  const CalibrationSpec& s = calibrator.spec();
  OutputDirectory output(o.out, "calibrate");

  const CalibrationResult r = calibrator.run([&](const CalibrationEvaluation& e) {
    if (o.quiet) return;
    std::cerr << "seaforce: calibrate: [" << e.index + 1 << "/" << s.budget << "] start "
              << e.start + 1 << ", cost "
              << (std::isfinite(e.cost) ? display(e.cost) : std::string("infeasible")) << ", best "
              << (std::isnan(e.best_cost_so_far) ? "none" : display(e.best_cost_so_far)) << "\n";
  });

  const std::string text = tables(calibrator, r);
  if (r.ok) {
    write_text_file(output.path() / "calibrated.yaml",
                    calibrated_yaml(s, r.fitted,
                                    "seaforce calibrate --spec " + o.spec +
                                        ": the fitted model parameters (calibrate.json).\n"
                                        "Merge after a scenario file, e.g. seaforce reproduce "
                                        "--model calibrated.yaml."));
  }
  write_text_file(output.path() / "calibrate.json",
                  calibrate_json(o, calibrator, r).dump(2) + "\n");
  write_text_file(output.path() / "calibrate.txt", text);
  output.commit();

  const std::filesystem::path out(o.out);
  std::cout << "seaforce: calibrate: " << r.evaluations.size() << " evaluations ("
            << to_string(s.optimizer) << ", " << s.starts << " start(s)"
            << (s.quick ? ", --quick" : "") << "); wrote " << (out / "calibrate.json").string()
            << ", calibrate.txt" << (r.ok ? ", calibrated.yaml" : "") << "\n"
            << text;
  if (!r.ok)
    throw ExitFailure("calibrate: " + r.failure + "; no calibrated.yaml written", kExitNoResult);
}

std::string metric_names() {
  std::string names;
  for (const TargetMetricInfo& m : target_metrics()) {
    names += (names.empty() ? "" : ", ") + std::string(m.name);
  }
  return names;
}

void add_calibrate(CLI::App& app) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Fit open model parameters to numbers the paper reports and predict the others; write "
      "calibrated.yaml, calibrate.json and calibrate.txt");
  cmd->add_option("--spec", options->spec,
                  "Calibration spec (YAML; configs/calibration/paper.yaml); target metrics: " +
                      metric_names())
      ->required();
  cmd->add_option("-o,--out", options->out,
                  "Output directory, replaced as a whole at the end of a run")
      ->required();
  cmd->add_option("--budget", options->budget, "Fit evaluations at most (default: the spec's)");
  cmd->add_option("--seed", options->seed,
                  "Seed of the starts after the first (default: the spec's; needs starts >= 2)");
  cmd->add_flag("--quick", options->quick,
                "Periodic targets over at most " + std::to_string(kQuickPeriods) +
                    " periods (reproduce --quick's count)");
  cmd->add_option("-j,--threads", options->threads, "Simulation threads (default 2)")
      ->check(CLI::Range(1u, 256u));
  cmd->add_flag("-q,--quiet", options->quiet, "No progress on stderr");
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kCalibrate("calibrate", &add_calibrate);

}  // namespace
}  // namespace seaforce::cli
