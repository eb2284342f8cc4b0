/// seaforce analyze [--config FILE] [--controller NAME] [--set k=v]... [--json FILE]
///                  [--inertia-min J] [--inertia-max J] [--inertia-points N]
///                  [--derivative backward|rate] [--with-feedforward]
/// seaforce analyze gains --bandwidth HZ [--damping Z] [--nominal-stiffness K]
///                  [--nominal-inertia JM] [--config FILE] [--set k=v]... [--json FILE]
///
/// `analyze` prints, without simulating, what the configured controller and plant imply: the
/// surface gains and the PD of the equivalent control, the Eq. (17) margins against human
/// inertia (continuous and sampled at the configured rate and delay) and, for ILA and ILAR, the
/// boundary-layer dynamics of Eq. (25) (tools/analysis_report.hpp). `analyze gains` turns a
/// target bandwidth and damping into lambda1 and lambda2. Text on stdout; --json FILE also writes
/// the same content as JSON (--json - writes only the JSON, to stdout).

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "build_info_json.hpp"
#include "command_registry.hpp"
#include "output_directory.hpp"
#include "scenario_options.hpp"
#include "seaforce/core/validation.hpp"
#include "tools/analysis_report.hpp"
#include "tools/text_table.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

struct AnalyzeOptions {
  ScenarioOptions scenario;
  std::string json_file;
  AnalyzeSettings settings;
  std::string derivative = "backward";
  bool with_feedforward = false;
};

struct GainsOptions {
  ScenarioOptions scenario;
  std::string json_file;
  double bandwidth = 0.0;
  double damping = 1.0;
  double nominal_stiffness = kNaN;
  double nominal_inertia = kNaN;
};

double d(const json& v) { return json_double(v); }
std::string show(const json& v, int digits = 4) { return display(d(v), digits); }

// Writes the JSON to the file, or to stdout for "-"; true when stdout took it (no text then).
bool emit_json(const std::string& file, json j) {
  if (file.empty()) return false;
  j["build"] = build_info_json();
  const std::string text = j.dump(2) + "\n";
  if (file == "-") {
    write_standard_output(text);
    return true;
  }
  replace_file(file, text);
  return false;
}

std::string model_line(const json& m) {
  return "k = " + show(m["spring_stiffness"]) + " Nm/rad, Jm = " + show(m["motor_inertia"]) +
         " kg m^2, Jl = " + show(m["link_inertia"]) +
         " kg m^2, kt = " + show(m["torque_constant"]) + " Nm/A";
}

std::string k_p_comment(double k_p) {
  if (k_p == 0.0) return "k_p = 0 (Appendix A): the effort stays bounded however large the error";
  if (k_p < 0.0) {
    return "k_p < 0: positive feedback on the error, and the gain margin against a heavy human "
           "shrinks (Eq. (17))";
  }
  return "k_p > 0: proportional action, the effort grows with the error (Appendix A)";
}

void print_surface(std::ostream& out, const json& s) {
  if (s.contains("lambda1")) {
    out << "Surface gains of the " << s["surface"].get<std::string>() << ":\n"
        << "  lambda1 = " << show(s["lambda1"], 5) << " rad/s ("
        << s["lambda1_source"].get<std::string>() << "), lambda2 = " << show(s["lambda2"], 5)
        << " rad^2/s^2 (" << s["lambda2_source"].get<std::string>() << ")\n"
        << "  equivalent control (19): k_p = Jm/k lambda2 - 1 = " << show(s["k_p"])
        << ", k_d = Jm/k lambda1 = " << show(s["k_d"]) << " s\n"
        << "  sliding dynamics e'' + lambda1 e' + lambda2 e = 0: natural frequency\n    "
        << show(s["natural_frequency_hz"]) << " Hz (" << show(s["natural_frequency_rad"])
        << " rad/s), damping ratio " << show(s["damping_ratio"]) << "\n"
        << "  " << k_p_comment(d(s["k_p"]))
        << "\n  (k_p = 0 needs lambda2 = k/Jm = " << show(s["k_p_zero_lambda2"], 5) << ")\n";
  } else if (s.contains("lambda")) {
    out << "Surface gains of the " << s["surface"].get<std::string>() << ":\n"
        << "  lambda = " << show(s["lambda"], 5) << " rad/s ("
        << s["lambda_source"].get<std::string>() << "): first-order sliding dynamics, corner "
        << show(s["corner_frequency_hz"]) << " Hz\n"
        << "  equivalent control (14): k_p = -1, k_d = Jm/k lambda = " << show(s["k_d"]) << " s\n  "
        << k_p_comment(-1.0) << "\n";
  } else if (s.contains("p_gain")) {
    out << "Gains (" << s["law"].get<std::string>() << "): P = " << show(s["p_gain"])
        << ", D = " << show(s["d_gain"]) << " s, I = " << show(s["i_gain"]) << " 1/s rolled off at "
        << show(s["integral_rolloff_hz"]) << " Hz, feed-forward gain "
        << show(s["feedforward_gain"]) << "\n";
  } else if (s.contains("reference_bandwidth_hz")) {
    out << "Gains (" << s["law"].get<std::string>() << "): reference model "
        << show(s["reference_bandwidth_hz"]) << " Hz, tracking bandwidth "
        << show(s["tracking_bandwidth_hz"]) << " Hz\n";
  } else {
    out << "Gains (" << s["law"].get<std::string>() << "):";
    const char* separator = " ";
    for (const json& g : s["gains"]) {
      const std::string unit = g["unit"].get<std::string>();
      out << separator << g["name"].get<std::string>() << " = " << show(g["value"])
          << (unit.empty() ? "" : " " + unit);
      separator = ", ";
    }
    out << "\n";
  }
}

void print_switching(std::ostream& out, const json& s) {
  if (!s["applies"].get<bool>()) return;
  if (d(s["switching_gain"]) > 0.0) {
    out << "Switching: g = " << show(s["switching_gain"])
        << " Nm dominates acceleration-estimate errors up to g/Jm = "
        << show(s["acceleration_error_covered"]) << " rad/s^2 (Eq. (11))\n";
  } else {
    out << "Switching: g = 0: only the equivalent control acts, nothing rejects the residual "
           "disturbance\n";
  }
  if (!s["boundary_layer"].is_null()) {
    out << "  boundary layer Phi = " << show(s["boundary_layer"]) << " Nm/s";
  }
  if (!s["reset_threshold"].is_null()) {
    out << (s["boundary_layer"].is_null() ? "  " : "; ") << "re-initialisation (20) at |w| > "
        << show(s["reset_threshold"]) << " Nm/s";
  }
  if (!s["boundary_layer"].is_null() || !s["reset_threshold"].is_null()) out << "\n";
}

std::vector<std::string> margin_cells(const json& p) {
  const bool cont = p["continuous_stable"].get<bool>();
  const bool samp = p["sampled_stable"].get<bool>();
  const double delay = d(p["delay_margin"]);
  return {show(p["load_coefficient"]),
          show(p["k_p"]),
          show(p["paper_gain_margin"]),
          show(p["classical_gain_margin"]),
          show(p["dominant_pole_real"]),
          std::isfinite(delay) ? display(delay * 1e3) : display(delay),
          display(d(p["sampled_spectral_radius"]), 7),
          show(p["sampled_gain_margin"]),
          std::string(cont ? "yes" : "no") + "/" + (samp ? "yes" : "no")};
}

const std::vector<std::string> kMarginHeader = {"c0",  "k_p",        "mu_g",
                                                "GM",  "pole [1/s]", "delay margin [ms]",
                                                "rho", "GM sampled", "stable (cont./sampled)"};

void print_margins(std::ostream& out, const json& m) {
  if (!m["applies"].get<bool>()) {
    out << "Eq. (17) margins: not applicable: " << m["reason"].get<std::string>() << "\n";
    return;
  }
  const json& sampling = m["sampling"];
  out << "Eq. (17) margins of the " << m["loop"].get<std::string>()
      << " against a pure-inertia human J_h:\n"
      << "  true plant k = " << show(m["plant"]["spring_stiffness"])
      << " Nm/rad, Jm = " << show(m["plant"]["motor_inertia"])
      << " kg m^2, Jl = " << show(m["plant"]["link_inertia"])
      << " kg m^2; loop gain factor (kt/kt_nom)(k_nom/k) = " << show(m["loop_gain_factor"])
      << "\n  "
      << (m["feedforward_folded"].get<bool>()
              ? "the ideal acceleration feed-forward Jm theta_h'' is folded into k_p"
              : "the acceleration feed-forward is left out, as in Eq. (17) (--with-feedforward)")
      << "\n  sampled at " << show(sampling["control_rate"]) << " Hz with "
      << sampling["delay_samples"].get<int>() << " sample(s) of actuation delay, "
      << (sampling["derivative"] == "sampled_rate" ? "sampled-rate" : "backward-difference")
      << " derivative\n";
  std::vector<std::string> header = {"J_h [kg m^2]"};
  header.insert(header.end(), kMarginHeader.begin(), kMarginHeader.end());
  TextTable grid(header);
  for (const json& p : m["grid"]) {
    std::vector<std::string> row = {show(p["human_inertia"])};
    for (std::string& cell : margin_cells(p)) row.push_back(std::move(cell));
    grid.add_row(row);
  }
  out << grid.render("  ");
  if (!m["configured_human"].empty()) {
    std::vector<std::string> h = {"the scenario's human", "J_h [kg m^2]"};
    h.insert(h.end(), kMarginHeader.begin(), kMarginHeader.end());
    TextTable configured(h);
    for (const json& p : m["configured_human"]) {
      std::vector<std::string> row = {
          p["label"].get<std::string>() + " (" + p["field"].get<std::string>() + ")",
          show(p["human_inertia"])};
      for (std::string& cell : margin_cells(p)) row.push_back(std::move(cell));
      configured.add_row(row);
    }
    out << configured.render("  ");
  }
  out << "  c0 = 1 + Jm/(Jl + J_h); mu_g = k_p + c0 (the paper's margin); GM = factor on the loop "
         "gain that destabilises;\n  pole = slowest closed-loop pole's real part; rho = spectral "
         "radius of the sampled loop (< 1: stable)\n";
}

void print_boundary(std::ostream& out, const json& b, const std::string& controller) {
  if (!b["applies"].get<bool>()) {
    if (controller == "ila" || controller == "ilar") {
      out << "Boundary layer: " << b["reason"].get<std::string>() << "\n";
    }
    return;
  }
  const json& r = b["resonator"];
  const bool active = b["resonator_active"].get<bool>();
  out << "Boundary-layer dynamics (Eq. (25) corrected), " << controller << ":\n"
      << "  alpha = g (k/Jm) / Phi = " << show(b["alpha"]) << " 1/s (" << show(b["alpha_hz"])
      << " Hz): ILA's w = eta / (s + alpha)\n"
      << "  resonator" << (active ? "" : " (not active in ILA; ILAR with controller.resonator.*)")
      << ": " << show(r["frequency"]) << " Hz, psi = " << show(r["damping"])
      << ", k_r = " << show(r["gain"]) << " s/Nm; beta = g (k/Jm) k_r = " << show(b["beta"])
      << " 1/s\n"
      << "  cubic s^3 + a s^2 + b s + c: a = " << show(b["cubic"]["a"])
      << ", b = " << show(b["cubic"]["b"]) << ", c = " << show(b["cubic"]["c"]) << ": "
      << (b["stable"].get<bool>() ? "stable" : "UNSTABLE") << "\n"
      << "  k_r stability bound for psi = " << show(r["damping"]) << ": "
      << show(b["k_r_bound"]["lower"]) << " < k_r < " << show(b["k_r_bound"]["upper"]) << " s/Nm\n"
      << "  break-even k_r (ILAR's error at " << show(r["frequency"])
      << " Hz below ILA's above it): " << show(b["break_even_k_r"]) << " s/Nm\n"
      << "  k_r = " << show(r["gain"]) << ": " << b["k_r_verdict"].get<std::string>() << "\n"
      << "  |eta -> e| at " << show(b["at_resonator_frequency"]["frequency"]) << " Hz: ILAR "
      << show(b["at_resonator_frequency"]["ilar"]) << ", ILA "
      << show(b["at_resonator_frequency"]["ila"])
      << " Nm/(Nm/s^2): ILAR/ILA = " << show(b["at_resonator_frequency"]["relative"]) << "\n";
  if (!b["at_reference_frequency"].is_null()) {
    out << "  at the reference frequency " << show(b["at_reference_frequency"]["frequency"])
        << " Hz: ILAR/ILA = " << show(b["at_reference_frequency"]["relative"])
        << " (the resonator is tuned elsewhere)\n";
  }
}

void print_report(std::ostream& out, const json& j) {
  const std::string controller = j["controller"].get<std::string>();
  out << "seaforce analyze: " << j["scenario"].get<std::string>() << ", controller " << controller
      << " (" << j["surface"]["law"].get<std::string>() << ")\n"
      << "Nominal model (controller): " << model_line(j["nominal"]) << "\n"
      << "Plant (truth):              " << model_line(j["plant"]) << "\n\n";
  print_surface(out, j["surface"]);
  print_switching(out, j["switching"]);
  out << "\n";
  print_margins(out, j["margins"]);
  if (j["boundary"]["applies"].get<bool>() || controller == "ila" || controller == "ilar") {
    out << "\n";
    print_boundary(out, j["boundary"], controller);
  }
}

void run_analyze(AnalyzeOptions& o) {
  const Scenario scenario = load_scenario_options(o.scenario);
  if (o.derivative == "backward") {
    o.settings.derivative = DerivativeKind::kBackwardDifference;
  } else if (o.derivative == "rate") {
    o.settings.derivative = DerivativeKind::kSampledRate;
  } else {
    throw UsageError("--derivative '" + o.derivative + "': expected backward or rate");
  }
  o.settings.fold_feedforward = o.with_feedforward;
  const json report = analyze_scenario(scenario, o.settings);
  if (emit_json(o.json_file, report)) return;
  print_report(std::cout, report);
}

void run_gains(const GainsOptions& o) {
  const Scenario scenario = load_scenario_options(o.scenario);
  NominalModel nominal = scenario.controller.nominal();
  if (!std::isnan(o.nominal_stiffness)) nominal.spring_stiffness = o.nominal_stiffness;
  if (!std::isnan(o.nominal_inertia)) nominal.motor_inertia = o.nominal_inertia;
  Validator v;
  v.positive("--nominal-stiffness", nominal.spring_stiffness, 1.0e6, "Nm/rad")
      .positive("--nominal-inertia", nominal.motor_inertia, 1.0e3, "kg m^2");
  v.throw_if_invalid();
  const json j = gains_for_bandwidth(o.bandwidth, o.damping, nominal);
  if (emit_json(o.json_file, j)) return;
  const json& safe = j["without_proportional_action"];
  std::cout << "Surface gains for " << show(j["bandwidth_hz"])
            << " Hz sliding dynamics with damping ratio " << show(j["damping_ratio"])
            << " (Eq. (18), omega = 2 pi bandwidth):\n"
            << "  lambda1 = 2 zeta omega = " << show(j["lambda1"], 5) << " rad/s\n"
            << "  lambda2 = omega^2      = " << show(j["lambda2"], 5) << " rad^2/s^2\n"
            << "Equivalent control (19) with the nominal k = "
            << show(j["nominal"]["spring_stiffness"])
            << " Nm/rad, Jm = " << show(j["nominal"]["motor_inertia"]) << " kg m^2:\n"
            << "  k_p = Jm/k lambda2 - 1 = " << show(j["k_p"]) << "\n"
            << "  k_d = Jm/k lambda1     = " << show(j["k_d"]) << " s\n"
            << "  " << k_p_comment(d(j["k_p"])) << "\n"
            << "Appendix A's choice (k_p = 0, critically damped):\n  lambda1 = "
            << show(safe["lambda1"], 5) << " rad/s, lambda2 = k/Jm = " << show(safe["lambda2"], 5)
            << " rad^2/s^2, i.e. " << show(safe["natural_frequency_hz"]) << " Hz\n"
            << "Use: --set " << j["set"][0].get<std::string>() << " --set "
            << j["set"][1].get<std::string>() << "\n";
}

void add_analyze(CLI::App& app) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "analyze",
      "Surface gains, Eq. (17) margins against human inertia and ILA/ILAR boundary-layer "
      "dynamics of a configuration (no simulation)");
  add_scenario_options(*cmd, options->scenario);
  cmd->add_option("--json", options->json_file,
                  "Also write the report as JSON to this file ('-': only JSON, on stdout)");
  cmd->add_option("--inertia-min", options->settings.min_human_inertia,
                  "Smallest human inertia of the margin table [kg m^2] (default 1e-5)");
  cmd->add_option("--inertia-max", options->settings.max_human_inertia,
                  "Largest human inertia [kg m^2] (default 1)");
  cmd->add_option("--inertia-points", options->settings.inertia_points,
                  "Points of the log grid of human inertia (default 11)");
  cmd->add_option("--derivative", options->derivative,
                  "Error derivative of the sampled loop: backward (difference, default) or rate "
                  "(sampled velocity)");
  cmd->add_flag("--with-feedforward", options->with_feedforward,
                "Fold the ideal acceleration feed-forward into k_p (Eq. (17) leaves it out)");

  auto gains = std::make_shared<GainsOptions>();
  CLI::App* sub = cmd->add_subcommand(
      "gains", "lambda1 and lambda2 of the integral surface for a target bandwidth and damping");
  add_scenario_options(*sub, gains->scenario);
  sub->add_option("--bandwidth", gains->bandwidth, "Natural frequency of the sliding dynamics [Hz]")
      ->required();
  sub->add_option("--damping", gains->damping, "Damping ratio (default 1: critical)");
  sub->add_option("--nominal-stiffness", gains->nominal_stiffness,
                  "Nominal spring stiffness k [Nm/rad] (default: controller.nominal)");
  sub->add_option("--nominal-inertia", gains->nominal_inertia,
                  "Nominal motor inertia Jm [kg m^2] (default: controller.nominal)");
  sub->add_option("--json", gains->json_file,
                  "Also write the result as JSON to this file ('-': only JSON, on stdout)");
  sub->callback([gains] { run_gains(*gains); });

  cmd->require_subcommand(0, 1);
  cmd->callback([options, sub] {
    if (sub->parsed()) return;
    run_analyze(*options);
  });
}

const CommandRegistration kAnalyze("analyze", &add_analyze);

}  // namespace
}  // namespace seaforce::cli
