/// seaforce identify --config C --trace LOG.csv --param FIELD[=LO:HI]... --out DIR
///                   [--output angles|spring_torque] [--update-nominal] [--no-plot]
/// Fits plant.* and human.* fields to a logged run (seaforce/identification/identification.hpp)
/// and writes DIR/identified.yaml (the whole scenario with the identified estimates),
/// DIR/identify.json (estimates, 95 % intervals, identifiability, residuals, solver summary),
/// DIR/replay.csv (measured and re-simulated signals) and DIR/identify_fit.png. A fit that does
/// not converge writes identify.json and replay.csv, no identified.yaml, and exits
/// kExitNoResult; a non-finite one exits kExitNonFinite (exit_codes.hpp).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "build_info_json.hpp"
#include "command_registry.hpp"
#include "output_directory.hpp"
#include "python_plot.hpp"
#include "scenario_options.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/identification/identification.hpp"

namespace seaforce::cli {
namespace {

struct IdentifyOptions {
  ScenarioOptions scenario;
  std::string trace;
  std::vector<std::string> parameters;
  std::string output = "angles";
  std::string out;
  int max_iterations = IdentificationOptions{}.max_iterations;
  bool update_nominal = false;
  bool no_plot = false;
  bool quiet = false;
};

// JSON has no NaN: a value without a covariance is null.
nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json report_json(const IdentifyOptions& options, const IdentificationResult& r,
                           const std::vector<std::string>& nominal_set) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const ParameterEstimate& e : r.estimates) {
    parameters.push_back({
        {"path", e.parameter.path},
        {"unit", e.parameter.unit},
        {"initial", e.parameter.initial},
        {"bounds", {e.parameter.lower, e.parameter.upper}},
        {"estimate", number_or_null(e.estimate)},
        {"standard_error", number_or_null(e.standard_error)},
        {"interval_95", {number_or_null(e.interval_lower), number_or_null(e.interval_upper)}},
        {"relative_sensitivity", number_or_null(e.relative_sensitivity)},
        {"effect_counts", number_or_null(e.effect_counts)},
        {"at_bound", e.at_bound},
        {"identifiability", std::string(to_string(e.identifiability))},
        {"reason", e.reason},
        {"written_to_identified_yaml",
         r.solver.converged && e.identifiability == Identifiability::kIdentified},
    });
  }
  nlohmann::json residuals = nlohmann::json::array();
  for (const SignalFit& s : r.signals) {
    residuals.push_back({{"signal", s.name},
                         {"unit", s.unit},
                         {"rms_initial", number_or_null(s.rms_initial)},
                         {"rms_fitted", number_or_null(s.rms_fitted)}});
  }
  nlohmann::json outliers = nlohmann::json::array();
  for (const ResidualOutlier& o : r.outliers) {
    outliers.push_back({{"signal", o.signal},
                        {"row", o.row},
                        {"t", r.t[o.row]},
                        {"measured", number_or_null(o.measured)},
                        {"predicted", number_or_null(o.predicted)},
                        {"residual_spread", number_or_null(o.spread)}});
  }
  const SolverReport& solver = r.solver;
  return {
      {"trace", options.trace},
      {"rows", r.t.size()},
      {"output", options.output},
      {"parameters", parameters},
      {"residuals", residuals},
      {"outliers_left_out", outliers},
      {"solver",
       {{"library", "ceres"},
        {"method", "levenberg_marquardt, central numeric differences"},
        {"converged", solver.converged},
        {"termination", solver.termination},
        {"message", solver.message},
        {"iterations", solver.iterations},
        {"initial_cost", number_or_null(solver.initial_cost)},
        {"final_cost", number_or_null(solver.final_cost)},
        {"residuals", solver.residuals},
        {"simulations", solver.simulations},
        {"jacobian_condition", number_or_null(solver.jacobian_condition)}}},
      {"nominal_model_updated", nominal_set},
      {"build", build_info_json()},
  };
}

// "  3 outlying samples left out of the fit: theta_h row 1234, ... (identify.json lists them)".
std::string outliers_line(const IdentificationResult& r) {
  if (r.outliers.empty()) return {};
  std::string line = "  " + std::to_string(r.outliers.size()) + " outlying sample" +
                     (r.outliers.size() == 1 ? "" : "s") + " left out of the fit:";
  for (std::size_t k = 0; k < r.outliers.size() && k < 5; ++k) {
    line +=
        (k == 0 ? " " : ", ") + r.outliers[k].signal + " row " + std::to_string(r.outliers[k].row);
  }
  return line + (r.outliers.size() > 5 ? ", ..." : "") + " (identify.json lists them)";
}

std::string replay_csv(const IdentificationResult& r) {
  std::string text = "t";
  for (const SignalFit& s : r.signals) {
    text += "," + s.name + "_measured," + s.name + "_initial," + s.name + "_fitted";
  }
  text += "\n";
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    text += format_number(r.t[i]);
    for (const SignalFit& s : r.signals) {
      for (const std::vector<double>* column : {&s.measured, &s.initial, &s.fitted}) {
        text.push_back(',');
        text += i < column->size() ? format_number((*column)[i]) : std::string("nan");
      }
    }
    text += "\n";
  }
  return text;
}

std::string rounded(double value) {
  if (std::isnan(value)) return "n/a";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

// "  plant.spring_stiffness = 1.19982 Nm/rad (start 1.56)  95 % [1.19977, 1.19986]  identified"
std::string estimate_line(const ParameterEstimate& e) {
  std::string line = "  " + e.parameter.path + " = " + rounded(e.estimate) + " " +
                     e.parameter.unit + " (start " + rounded(e.parameter.initial) + ")";
  if (std::isfinite(e.standard_error)) {
    line += "  95 % [" + rounded(e.interval_lower) + ", " + rounded(e.interval_upper) + "]";
  }
  line += "  " + std::string(to_string(e.identifiability));
  if (!e.reason.empty()) line += ": " + e.reason;
  return line;
}

void run(const IdentifyOptions& options) {
  const Scenario scenario = load_scenario_options(options.scenario);  // ConfigError: exit 2
  if (options.parameters.empty()) throw UsageError("identify: give at least one --param FIELD");
  std::vector<FittedParameter> parameters;
  for (const std::string& spec : options.parameters) {
    parameters.push_back(fitted_parameter(scenario, spec));
  }
  IdentificationOptions fit;
  fit.output = identification_output(options.output);
  fit.max_iterations = options.max_iterations;
  if (!options.no_plot) require_plotting("pass --no-plot");
  const LoggedRun log = read_logged_run_csv(options.trace);
  OutputDirectory output(options.out, "identify");
  const IdentificationResult result = identify(scenario, log, parameters, fit);

  Scenario identified = result.identified;
  std::vector<std::string> nominal_set;
  if (options.update_nominal && result.solver.converged) {
    nominal_set = update_nominal_model(identified, result.estimates);
  }
  write_text_file(output.path() / "identify.json",
                  report_json(options, result, nominal_set).dump(2) + "\n");
  write_text_file(output.path() / "replay.csv", replay_csv(result));
  std::string files = "identify.json, replay.csv";
  if (result.solver.converged) {
    write_text_file(output.path() / "identified.yaml", to_yaml(identified));
    files = "identified.yaml, " + files;
  }
  if (!options.no_plot) {
    render_plots("identify", output.path());
    files += ", identify_fit.png";
  }
  output.commit();

  const SolverReport& solver = result.solver;
  if (!std::isfinite(solver.final_cost)) {
    throw NonFiniteResult("identify: the fit's cost is not finite (" + solver.message +
                          "); the files in " + output.target().string() +
                          " are kept for inspection");
  }
  if (!solver.converged) {
    throw ExitFailure("identify: the fit did not converge (" + solver.termination + ": " +
                          solver.message + "); no identified.yaml written, identify.json in " +
                          output.target().string() + " says more",
                      kExitNoResult);
  }
  if (options.quiet) return;
  std::cout << "seaforce: identify: " << result.t.size() << " rows, " << solver.iterations
            << " iterations, " << solver.simulations << " replays; " << solver.termination
            << ", Jacobian condition " << rounded(solver.jacobian_condition) << "\n";
  for (const ParameterEstimate& e : result.estimates) std::cout << estimate_line(e) << "\n";
  for (const SignalFit& s : result.signals) {
    std::cout << "  residual RMS " << s.name << ": " << rounded(s.rms_initial) << " -> "
              << rounded(s.rms_fitted) << " " << s.unit << "\n";
  }
  if (!outliers_line(result).empty()) std::cout << outliers_line(result) << "\n";
  for (const std::string& path : nominal_set) std::cout << "  updated " << path << "\n";
  std::cout << "  wrote " << (output.target() / "").string() << "{" << files << "}\n";
}

void add_identify(CLI::App& app) {
  auto options = std::make_shared<IdentifyOptions>();
  CLI::App* cmd =
      app.add_subcommand("identify",
                         "Fit plant and human fields to a logged run; write identified.yaml, "
                         "identify.json");
  add_scenario_options(*cmd, options->scenario);
  cmd->add_option("--trace", options->trace,
                  "CSV log with t (or time), tau_m (or tau_command), theta_m, theta_h")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--param", options->parameters,
                  "A plant.* or human.* field to fit, FIELD or FIELD=LO:HI (repeatable)")
      ->required();
  cmd->add_option("--output", options->output,
                  "What is compared: angles (theta_m, theta_h) or spring_torque")
      ->check(CLI::IsMember({"angles", "spring_torque"}));
  cmd->add_option("-o,--out", options->out, "Output directory, replaced at the end")->required();
  cmd->add_option("--max-iterations", options->max_iterations,
                  "Levenberg-Marquardt iterations per pass (2 passes)")
      ->check(CLI::Range(1, 10000));
  cmd->add_flag("--update-nominal", options->update_nominal,
                "Also set controller.nominal.* to the identified plant values");
  cmd->add_flag("--no-plot", options->no_plot, "Do not draw DIR/identify_fit.png");
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  cmd->callback([options] { run(*options); });
}

const CommandRegistration kIdentify("identify", &add_identify);

}  // namespace
}  // namespace seaforce::cli
