// The ILAR psi x k_r sweep at low impedance against ILA (k_r = 0), and how well the corrected
// Eq. (25) with its Routh-Hurwitz bound on k_r predicts where the resonator helps (ERRATA 6).

#include <fmt/core.h>

#include <cmath>

#include "json_number.hpp"
#include "reproduce/experiments/experiments.hpp"
#include "reproduce/text.hpp"
#include "seaforce/analysis/boundary_dynamics.hpp"

namespace seaforce::reproduce {
namespace {

using nlohmann::json;

json number(double value) { return cli::json_number(value, cli::NanMeaning::kNoValue); }

struct Grid {
  std::vector<double> resonator_damping;  ///< psi [-]
  std::vector<double> resonator_gain;     ///< k_r [s/Nm]; 0 = ILA
};
Grid grid(const PlanSettings& settings) {
  if (settings.quick) return {{0.1, 0.9}, {0.0, 0.05, 0.2}};
  return {{0.05, 0.1, 0.2, 0.4, 0.7, 0.9}, {0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4, 0.8}};
}

/// Whole reference periods averaged per cell.
int periods(const PlanSettings& settings) { return settings.quick ? 4 : 12; }

/// Settling time of the runs [s]: a lightly damped resonator needs a few of its time constants
/// 1 / (psi wr) to acquire the disturbance's energy.
constexpr double kSettleTime = 3.0;

constexpr const char* kIlaRun = "sweep_ila";
std::string cell_id(double psi, double k_r) {
  return fmt::format("sweep_psi{}_kr{}", plain(psi), plain(k_r));
}

class Sweep final : public Experiment {
 public:
  ExperimentSpec plan(const PlanSettings& settings) const override;
  void evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings& findings,
                Report& report) const override;
};

ExperimentSpec Sweep::plan(const PlanSettings& settings) const {
  const Grid g = grid(settings);
  ExperimentSpec e{"sweep",
                   fmt::format("ILAR psi x k_r sweep ({} x {})", g.resonator_damping.size(),
                               g.resonator_gain.size()),
                   {}};
  const std::string duration =
      "sim.duration=" + plain(kSettleTime + periods(settings) * kSinePeriod);
  for (double psi : g.resonator_damping) {
    for (double k_r : g.resonator_gain) {
      // k_r = 0 is ILA whatever psi is: one run serves the whole column.
      if (k_r == 0.0) {
        if (psi != g.resonator_damping.front()) continue;
        e.runs.push_back({kIlaRun,
                          "ILA",
                          "sine_free.yaml",
                          {duration, "controller.kind=ila"},
                          false,
                          kSettleTime});
        continue;
      }
      e.runs.push_back(
          {cell_id(psi, k_r),
           "ILAR",
           "sine_free.yaml",
           {duration, "controller.kind=ilar", "controller.resonator.damping=" + plain(psi),
            "controller.resonator.gain=" + plain(k_r)},
           false,
           kSettleTime});
    }
  }
  return e;
}

void Sweep::evaluate(const ExperimentResult& e, const EvaluationContext& context,
                     Findings& findings, Report& report) const {
  const Grid g = grid(context.plan);
  const RunResult& ila = e.run(kIlaRun);
  const double ila_rms = ila.metrics.periodic.rms_mean;
  ControllerConfig ilar_config = ila.scenario.controller;
  ilar_config.set_kind(ControllerKind::kIlar);
  const BoundaryDynamics base = boundary_dynamics_from(ilar_config);

  json rms = json::array(), bound = json::array(), predicted = json::array();
  std::size_t agree = 0, cells = 0;
  double best = kInf, best_psi = kNaN, best_kr = kNaN;
  std::string body = fmt::format(
      "Scenario `configs/sine_free.yaml` (low impedance) with ILAR, `controller.resonator.damping` "
      "= ψ and `controller.resonator.gain` = k_r; k_r = 0 is ILA. Per-period RMS error over {} "
      "whole periods after {:.1f} s, in 10^-3 Nm, and in brackets the ratio to ILA: simulated / "
      "predicted by the corrected Eq. (25) (|η → e| at ω_r relative to ILA; \"unst.\" beyond "
      "the Routh-Hurwitz bound on k_r).\n\n| ψ | k_r bound [s/Nm] |",
      periods(context.plan), kSettleTime);
  for (double k_r : g.resonator_gain) {
    if (k_r > 0.0) body += fmt::format(" k_r = {:g} |", k_r);
  }
  body += "\n|---|---|";
  for (double k_r : g.resonator_gain) body += k_r > 0.0 ? "---|" : "";
  body += "\n";
  for (double psi : g.resonator_damping) {
    BoundaryDynamics d = base;
    d.resonator_damping = psi;
    const double upper = resonator_gain_bound(d).upper;
    bound.push_back(upper);
    json row = json::array(), row_predicted = json::array();
    body += fmt::format("| {:g} | {:.4f} |", psi, upper);
    for (double k_r : g.resonator_gain) {
      const RunResult& r = k_r == 0.0 ? ila : e.run(cell_id(psi, k_r));
      const bool diverged = r.metrics.divergence.diverged;
      const double value = diverged ? kNaN : r.metrics.periodic.rms_mean;
      row.push_back(number(value));
      d.resonator_gain = k_r;
      const bool stable = k_r < upper;
      const double ratio_predicted = stable ? error_gain_at_resonance(d).relative : kNaN;
      row_predicted.push_back(number(ratio_predicted));
      if (k_r == 0.0) continue;
      const double ratio = value / ila_rms;
      const std::string simulated = diverged ? std::string("div.") : fmt::format("{:.2f}", ratio);
      body += ' ';
      body += diverged ? std::string("diverged") : milli(value);
      body += stable ? fmt::format(" ({} / {:.2f}) |", simulated, ratio_predicted)
                     : fmt::format(" ({} / unst.) |", simulated);
      // Agreement: an unstable prediction should give a diverged or degraded run; a stable one
      // should be better than ILA exactly when the prediction says the resonator helps at w_r.
      const bool degraded = diverged || !(ratio < 1.0);
      agree += (stable ? ((ratio_predicted < 1.0) == !degraded) : degraded) ? 1 : 0;
      ++cells;
      if (!diverged && value < best) {
        best = value;
        best_psi = psi;
        best_kr = k_r;
      }
    }
    body += "\n";
    rms.push_back(row);
    predicted.push_back(row_predicted);
  }
  body += fmt::format(
      "\nCells where the analysis predicts the simulated outcome (better or worse than "
      "ILA; unstable = diverged or worse): {} of {}.",
      agree, cells);
  findings.sweep_best_psi = best_psi;
  findings.sweep_best_kr = best_kr;
  report.summary["sweep"] = {
      {"psi", g.resonator_damping},
      {"k_r", g.resonator_gain},
      {"rms_nm", rms},
      {"k_r_bound", bound},
      {"predicted_ratio_at_wr", predicted},
      {"ila_rms_nm", ila_rms},
      {"best", {{"psi", number(best_psi)}, {"k_r", number(best_kr)}, {"rms_nm", number(best)}}},
      {"bound_agreement", {agree, cells}}};
  report.figures.push_back({{"file", "sweep_psi_kr.png"},
                            {"kind", "sweep_heatmap"},
                            {"title", "ILAR per-period RMS error over ψ and k_r (low impedance)"},
                            {"psi", g.resonator_damping},
                            {"k_r", g.resonator_gain},
                            {"rms", rms},
                            {"bound", bound},
                            {"reference_rms", ila_rms}});
  // Every ILAR cell diverged: no best cell, and the claim is answered "no" on that ground.
  const std::string best_text =
      std::isfinite(best)
          ? fmt::format("best ILAR {} at ψ = {:g}, k_r = {:g}", milli(best), best_psi, best_kr)
          : std::string("every ILAR cell diverged");
  report.claims.push_back(judge(
      "sweep", "ILAR improves on ILA for a suitable ψ and k_r (ERRATA 6)",
      best < 0.8 * ila_rms ? Verdict::kYes : (best < ila_rms ? Verdict::kPartly : Verdict::kNo),
      fmt::format("{} vs ILA {} (10^-3 Nm, low impedance)", best_text, milli(ila_rms)), {ila_rms}));
  report.claims.push_back(
      judge("sweep",
            "the corrected Eq. (25) and its k_r bound predict where ILAR beats ILA in simulation",
            agree == cells ? Verdict::kYes : (2 * agree >= cells ? Verdict::kPartly : Verdict::kNo),
            fmt::format("{} of {} (ψ, k_r) cells agree", agree, cells), {ila_rms}));
  report.sections.push_back(
      {"sweep", "ILAR: ψ / k_r sweep and the stability bound", {"sweep_psi_kr.png"}, body});
}

}  // namespace

std::unique_ptr<Experiment> sweep_experiment() { return std::make_unique<Sweep>(); }

}  // namespace seaforce::reproduce
