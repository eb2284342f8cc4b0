// Switching gain 0: only the equivalent control acts. SM's Eq. (14) loop has a pole in the right
// half plane under a loop-gain mismatch; ISM's k_p = 0 loop stays stable (ERRATA 12).

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "json_number.hpp"
#include "reproduce/experiments/experiments.hpp"
#include "seaforce/control/surface_gains.hpp"

namespace seaforce::reproduce {
namespace {

using nlohmann::json;

json number(double value) { return cli::json_number(value, cli::NanMeaning::kNoValue); }

struct Case {
  const char* kind;
  bool mismatch;  ///< the shipped file's plant torque constant, 5 % above the nominal one
  const char* label;
};
constexpr Case kCases[4] = {{"sm", true, "SM, g = 0, plant kt +5 %"},
                            {"ism", true, "ISM, g = 0, plant kt +5 %"},
                            {"sm", false, "SM, g = 0, no mismatch"},
                            {"ism", false, "ISM, g = 0, no mismatch"}};

std::string run_id(const Case& c) {
  return fmt::format("zero_gain_{}_{}", c.kind, c.mismatch ? "mismatch" : "nominal");
}

// The report's words for a reason (analysis' to_string() gives the JSON tokens).
const char* describe(DivergenceReason reason) {
  switch (reason) {
    case DivergenceReason::kNone:
      return "-";
    case DivergenceReason::kNonFinite:
      return "non-finite";
    case DivergenceReason::kErrorBound:
      return "error bound";
    case DivergenceReason::kEnvelopeGrowth:
      return "envelope growth";
    case DivergenceReason::kSaturatedOscillation:
      return "saturated oscillation";
  }
  return "saturated oscillation";
}

class ZeroGain final : public Experiment {
 public:
  ExperimentSpec plan(const PlanSettings&) const override;
  void evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings& findings,
                Report& report) const override;
};

ExperimentSpec ZeroGain::plan(const PlanSettings&) const {
  ExperimentSpec e{"zero_gain", "switching gain 0: SM vs ISM, with and without mismatch", {}};
  // The plan's order: per kind, with the mismatch and then without.
  for (const char* kind : {"sm", "ism"}) {
    for (const bool mismatch : {true, false}) {
      RunSpec run{run_id({kind, mismatch, ""}),
                  kind,
                  "zero_gain_mismatch.yaml",
                  {fmt::format("controller.kind={}", kind)}};
      if (!mismatch) run.overrides.push_back("plant.torque_constant=0.42");
      e.runs.push_back(run);
    }
  }
  return e;
}

void ZeroGain::evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings&,
                        Report& report) const {
  json traces = json::array(), labels = json::array(), annotations = json::array();
  json summary = json::object();
  bool diverged[4];
  std::string body =
      "Scenario `configs/zero_gain_mismatch.yaml`: switching gain 0, so only the equivalent "
      "control acts; the plant's torque constant is 5 % above the controller's nominal one "
      "(runs marked \"no mismatch\" override `plant.torque_constant=0.42`).\n\n"
      "| run | diverged | reason | detected at [s] | envelope growth | final max |e| [Nm] |\n"
      "|---|---|---|---|---|---|\n";
  for (int i = 0; i < 4; ++i) {
    const RunResult& r = e.run(run_id(kCases[i]));
    const DivergenceReport& d = r.metrics.divergence;
    diverged[i] = d.diverged;
    const char* reason = describe(d.reason);
    const double final_envelope = d.envelope.empty() ? kNaN : d.envelope.back();
    traces.push_back(context.trace_file(r.spec));
    labels.push_back(kCases[i].label);
    annotations.push_back(d.diverged
                              ? fmt::format("diverged ({}) at t = {:.2f} s", reason, d.time)
                              : fmt::format("bounded, envelope growth x{:.1f}", d.growth_ratio));
    summary[run_id(kCases[i])] = {{"diverged", d.diverged},
                                  {"reason", reason},
                                  {"time_s", number(d.time)},
                                  {"growth_ratio", number(d.growth_ratio)},
                                  {"final_envelope_nm", number(final_envelope)}};
    body += fmt::format(
        "| {} | {} | {} | {} | {:.1f} | {:.4f} |\n", kCases[i].label, d.diverged ? "yes" : "no",
        reason, d.diverged ? fmt::format("{:.2f}", d.time) : "-", d.growth_ratio, final_envelope);
  }

  // The linear prediction: with an exact acceleration feed-forward, SM's loop is
  // (Jm/k) s^2 + gamma k_d s + (1 - gamma) = 0, gamma = kt_true / kt_nominal, so one pole sits at
  // s ~ (gamma - 1) / (gamma k_d) > 0 for gamma > 1, and at 0 for gamma = 1 (ERRATA 12).
  const Scenario& s = e.run(run_id(kCases[0])).scenario;
  const double gamma = s.plant.torque_constant / s.controller.nominal().torque_constant;
  const SurfaceGains gains = resolve_surface_gains(s.controller);
  const double jm_over_k =
      s.controller.nominal().motor_inertia / s.controller.nominal().spring_stiffness;
  const double k_d = jm_over_k * gains.lambda1;
  const double disc = gamma * gamma * k_d * k_d + 4.0 * jm_over_k * (gamma - 1.0);
  const double pole = (-gamma * k_d + std::sqrt(std::max(0.0, disc))) / (2.0 * jm_over_k);
  summary["torque_constant_ratio"] = gamma;
  summary["sm_linear_unstable_pole_per_s"] = pole;
  report.summary["zero_gain"] = summary;
  body += fmt::format(
      "\nLinear prediction (exact acceleration feed-forward, kt ratio γ = {:.3f}): SM's "
      "closed loop (Jm/k) s² + γ k_d s + (1 − γ) = 0 has a pole at s = {:+.2f} 1/s (an e-fold "
      "every {:.2f} s); with γ = 1 the pole sits at s = 0. ISM's k_p = 0 loop keeps both poles "
      "in the left half plane.",
      gamma, pole, pole > 0 ? 1.0 / pole : kInf);

  report.figures.push_back(
      {{"file", "zero_gain.png"},
       {"kind", "comparison"},
       {"title", "Switching gain 0: SM vs ISM, with and without a 5 % torque-constant mismatch"},
       {"traces", traces},
       {"labels", labels},
       {"annotations", annotations}});
  const double sm_time = e.run(run_id(kCases[0])).metrics.divergence.time;
  report.claims.push_back(
      judge("zero_gain", "SM with switching gain 0 is unstable (5 % torque-constant mismatch)",
            diverged[0] ? Verdict::kYes : Verdict::kNo,
            fmt::format("SM diverged: {}{}", diverged[0] ? "yes" : "no",
                        diverged[0] ? fmt::format(" at {:.2f} s", sm_time) : ""),
            {}));
  report.claims.push_back(judge("zero_gain",
                                "ISM with switching gain 0 is still stable (same mismatch)",
                                !diverged[1] ? Verdict::kYes : Verdict::kNo,
                                fmt::format("ISM diverged: {}", diverged[1] ? "yes" : "no"), {}));
  report.claims.push_back(judge(
      "zero_gain",
      "ERRATA 12: without a loop-gain mismatch SM's zero-gain loop is only marginal (pole at 0)",
      !diverged[2] ? Verdict::kYes : Verdict::kNo,
      fmt::format("SM without mismatch diverged: {}; ISM without mismatch: {}",
                  diverged[2] ? "yes" : "no", diverged[3] ? "yes" : "no"),
      {}));
  report.sections.push_back({"zero_gain", "Switching gain 0: SM vs ISM", {"zero_gain.png"}, body});
}

}  // namespace

std::unique_ptr<Experiment> zero_gain_experiment() { return std::make_unique<ZeroGain>(); }

}  // namespace seaforce::reproduce
