// Eq. (25), corrected: the response of ILAR's sliding variable w to a disturbance eta against
// ILA's, for the shipped resonator and two others. No simulation.

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "reproduce/experiments/experiments.hpp"
#include "seaforce/analysis/boundary_dynamics.hpp"
#include "seaforce/analysis/transfer_function.hpp"
#include "seaforce/config/scenario_yaml.hpp"

namespace seaforce::reproduce {
namespace {

using nlohmann::json;

class Bode final : public Experiment {
 public:
  ExperimentSpec plan(const PlanSettings&) const override {
    return {"bode", "Eq. (25) disturbance-to-w response, ILA vs ILAR", {}};
  }
  void evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings& findings,
                Report& report) const override;
};

void Bode::evaluate(const ExperimentResult&, const EvaluationContext& context, Findings& findings,
                    Report& report) const {
  Scenario s = context.load("sine_hold_release.yaml");
  // The file's default controller is ILA; its resonator settings are ILAR's.
  s.controller.set_kind(ControllerKind::kIlar);
  const BoundaryDynamics configured = boundary_dynamics_from(s.controller);
  // The literal reading of "slightly < 1" (the shipped config), a lightly damped resonator at
  // half its stability bound on k_r, and the best cell of the simulated sweep.
  BoundaryDynamics light = configured;
  light.resonator_damping = 0.1;
  light.resonator_gain = 0.5 * resonator_gain_bound(light).upper;
  std::vector<std::pair<std::string, BoundaryDynamics>> variants{
      {fmt::format("ILAR ψ = {:g}, k_r = {:g} (shipped)", configured.resonator_damping,
                   configured.resonator_gain),
       configured},
      {fmt::format("ILAR ψ = {:g}, k_r = {:.3g} (half its bound)", light.resonator_damping,
                   light.resonator_gain),
       light}};
  const double best_psi = findings.sweep_best_psi, best_kr = findings.sweep_best_kr;
  if (std::isfinite(best_psi) &&
      !(best_psi == configured.resonator_damping && best_kr == configured.resonator_gain)) {
    BoundaryDynamics best = configured;
    best.resonator_damping = best_psi;
    best.resonator_gain = best_kr;
    variants.emplace_back(
        fmt::format("ILAR ψ = {:g}, k_r = {:g} (best of the sweep)", best_psi, best_kr), best);
  }

  const std::vector<double> hz = log_grid(0.1, 200.0, 400);
  std::vector<double> omega(hz.size());
  for (std::size_t i = 0; i < hz.size(); ++i) omega[i] = hz_to_rad_per_s(hz[i]);
  const std::vector<FrequencyPoint> ila_response = bode(ila_boundary_transfer(configured), omega);
  json curves = json::object();
  {
    json m = json::array();
    for (const FrequencyPoint& p : ila_response) m.push_back(p.magnitude_db);
    curves["ILA (k_r = 0)"] = m;
  }
  const double wr = configured.omega_r();
  json at_wr = json::object();
  std::string table =
      "| resonator | stable | |w/η| at 4 Hz vs ILA [dB] | largest amplification vs ILA [dB] at "
      "[Hz] |\n|---|---|---|---|\n";
  double shipped_db = kNaN, best_notch = kInf;
  for (const auto& [label, d] : variants) {
    const std::vector<FrequencyPoint> response = bode(boundary_transfer(d), omega);
    json m = json::array();
    double peak = -kInf, peak_hz = kNaN;
    for (std::size_t i = 0; i < response.size(); ++i) {
      m.push_back(response[i].magnitude_db);
      const double relative = response[i].magnitude_db - ila_response[i].magnitude_db;
      if (relative > peak) {
        peak = relative;
        peak_hz = hz[i];
      }
    }
    curves[label] = m;
    const double notch =
        20.0 * std::log10(frequency_response(boundary_transfer(d), wr).magnitude /
                          frequency_response(ila_boundary_transfer(d), wr).magnitude);
    if (&d == &variants.front().second) shipped_db = notch;
    best_notch = std::min(best_notch, notch);
    at_wr[label] = {{"relative_at_wr_db", notch},
                    {"peak_relative_db", peak},
                    {"peak_frequency_hz", peak_hz},
                    {"stable", boundary_stable(d)}};
    table += fmt::format("| {} | {} | {:.1f} | {:+.1f} at {:.1f} |\n", label,
                         boundary_stable(d) ? "yes" : "no", notch, peak, peak_hz);
  }
  report.figures.push_back({{"file", "bode_eq25.png"},
                            {"kind", "bode"},
                            {"title", "Eq. (25), corrected: disturbance η to sliding variable w"},
                            {"frequency_hz", hz},
                            {"magnitudes_db", curves},
                            {"marker_hz", configured.resonator_frequency}});

  const CubicCoefficients derived = boundary_denominator(configured);
  // The coefficients as printed under Eq. (25), for comparison (ERRATA 5).
  const double g_over_phi = configured.switching_gain / configured.boundary_layer;
  const double psi = configured.resonator_damping, kr = configured.resonator_gain;
  const double printed_a = g_over_phi * (1.0 + 2.0 * psi * wr);
  const double printed_b = g_over_phi * wr * (2.0 + wr);
  const double printed_c = g_over_phi * wr * wr * (1.0 + kr);
  report.summary["bode"] = {{"variants", at_wr},
                            {"derived_abc", {derived.a, derived.b, derived.c}},
                            {"printed_abc", {printed_a, printed_b, printed_c}},
                            {"k_r_bound_shipped", resonator_gain_bound(configured).upper},
                            {"k_r_bound_light", resonator_gain_bound(light).upper}};
  std::string body = fmt::format(
      "w/η = N(s)/(s³ + a s² + b s + c) with N = s² + 2ψω_r s + ω_r², a = α + 2ψω_r, b = ω_r² + "
      "2ψω_r α, c = ω_r²(α + β), α = g(k/Jm)/Φ = {:.2f} 1/s, β = g(k/Jm)k_r (ERRATA 5). At ω_r the "
      "ratio to ILA is 2ψ|jω_r + α| / |β − 2ψω_r + j2ψα|: the resonator attenuates only when β "
      "clearly exceeds 2ψω_r, and amplifies around β ≈ 2ψω_r.\n\n",
      configured.alpha());
  body += table;
  body += fmt::format(
      "\nDenominator for the shipped ψ = {:g}, k_r = {:g}: derived a = {:.1f}, b = {:.0f}, c = "
      "{:.0f}; as printed under Eq. (25): a = {:.2f}, b = {:.1f}, c = {:.0f}. Stability bound on "
      "k_r: {:.4f} s/Nm (ψ = {:g}), {:.4f} s/Nm (ψ = {:g}).",
      psi, kr, derived.a, derived.b, derived.c, printed_a, printed_b, printed_c,
      resonator_gain_bound(configured).upper, configured.resonator_damping,
      resonator_gain_bound(light).upper, light.resonator_damping);
  report.claims.push_back(judge(
      "bode", "the resonator reduces the disturbance response near ω_r (Eq. (25)'s notch)",
      shipped_db < -3.0 ? Verdict::kYes : (best_notch < -3.0 ? Verdict::kPartly : Verdict::kNo),
      fmt::format("|w/η| at 4 Hz vs ILA: {:.1f} dB for the shipped ψ = {:g}, k_r = {:g} (deepest "
                  "of the variants {:.1f} dB); a shallow dip with a peak above ω_r, not a deep "
                  "notch (ERRATA 6)",
                  shipped_db, psi, kr, best_notch),
      {shipped_db, best_notch}));
  report.sections.push_back(
      {"bode", "Eq. (25): disturbance-to-w response, ILA vs ILAR", {"bode_eq25.png"}, body});
}

}  // namespace

std::unique_ptr<Experiment> bode_experiment() { return std::make_unique<Bode>(); }

}  // namespace seaforce::reproduce
