// Fig. 10: steps of 0.5 and 1.0 Nm with the frame held. SM has a reaching phase whose length
// grows with the step; ISM and ILA start on their integral surfaces and have none.

#include <fmt/core.h>

#include <cmath>

#include "json_number.hpp"
#include "reproduce/experiments/experiments.hpp"
#include "reproduce/trace_measures.hpp"
#include "seaforce/analysis/metrics.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/sim/experiment_measures.hpp"

namespace seaforce::reproduce {
namespace {

using nlohmann::json;

json number(double value) { return cli::json_number(value, cli::NanMeaning::kNoValue); }

constexpr const char* kKinds[3] = {"sm", "ism", "ila"};
constexpr const char* kLabels[3] = {"SM", "ISM", "ILA"};
constexpr const char* kAmplitudes[2] = {"0.5", "1.0"};
constexpr double kAmplitudeValues[2] = {0.5, 1.0};  // [Nm]

/// The motor Coulomb friction of the extra SM step runs [Nm]: "a few tenths of a Nm" (ERRATA 12),
/// enough to lengthen the ideal reaching time about 2.5 times.
constexpr const char* kErrataFriction = "0.3";

// Paper, Fig. 10's caption: SM reaching times for the 0.5 and 1.0 Nm steps [s]. Quoted.
constexpr double kPaperSmReaching[2] = {0.1, 0.2};

std::string run_id(const char* kind, const char* amplitude) {
  return fmt::format("fig10_{}_{}", kind, amplitude);
}
std::string friction_run_id(const char* amplitude) {
  return fmt::format("fig10_sm_friction_{}", amplitude);
}

class Steps final : public Experiment {
 public:
  ExperimentSpec plan(const PlanSettings&) const override;
  void evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings& findings,
                Report& report) const override;
};

ExperimentSpec Steps::plan(const PlanSettings&) const {
  ExperimentSpec e{"fig10", "steps of 0.5 and 1.0 Nm, held, SM / ISM / ILA", {}};
  for (const char* kind : kKinds) {
    for (const char* amplitude : kAmplitudes) {
      e.runs.push_back({run_id(kind, amplitude),
                        fmt::format("{} {} Nm", kind, amplitude),
                        "step.yaml",
                        {fmt::format("controller.kind={}", kind),
                         fmt::format("reference.amplitude={}", amplitude)}});
    }
  }
  // ERRATA 12: SM again with a few tenths of a Nm of motor friction.
  for (const char* amplitude : kAmplitudes) {
    e.runs.push_back({friction_run_id(amplitude),
                      fmt::format("sm {} Nm, friction {}", amplitude, kErrataFriction),
                      "step.yaml",
                      {"controller.kind=sm", fmt::format("reference.amplitude={}", amplitude),
                       fmt::format("plant.motor_friction={}", kErrataFriction)}});
  }
  return e;
}

void Steps::evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings&,
                     Report& report) const {
  json traces = json::array(), reaching = json::array(), annotations = json::array();
  json summary = json::object();
  double surface[3][2], settling[3][2], difference[3];
  const Scenario& s0 = e.runs.front().scenario;
  const double step_time = s0.reference.start_time;
  // |w| within 5 % of ILA's boundary layer counts as on the surface (SM and ISM have none).
  const double w_band = surface_reaching_band(e.run(run_id("ila", "0.5")).scenario);

  std::string body = fmt::format(
      "Scenario `configs/step.yaml` (frame held for the whole run), step at {:.2f} s. Surface "
      "reaching time: first time |w| <= {:.1f} Nm/s after the step (the end of the reaching phase; "
      "the integral surfaces are re-initialised on the step, Eq. (20)). Settling time: the error "
      "stays within 5 % of the step from then on.\n\n"
      "| controller | step [Nm] | surface reaching [s] | 5 % settling [s] | rise 10-90 % [s] "
      "| overshoot [%] |\n|---|---|---|---|---|---|\n",
      step_time, w_band);
  for (int k = 0; k < 3; ++k) {
    json row = json::array(), row_reach = json::array(), row_text = json::array();
    for (int a = 0; a < 2; ++a) {
      const RunResult& r = e.run(run_id(kKinds[k], kAmplitudes[a]));
      const Trace& tr = *r.trace;
      StepMetricsSettings settings;
      settings.step_time = step_time;
      const StepMetrics m =
          step_metrics(tr.column("t"), tr.column("tau_d"), tr.column("tau_s"), settings);
      surface[k][a] = surface_reaching_time(tr, step_time, w_band);
      settling[k][a] = m.reaching_time;
      row.push_back(context.trace_file(r.spec));
      row_reach.push_back(number(surface[k][a]));
      row_text.push_back(fmt::format("reaching (w = 0) {:.3f} s\n5 % settling {:.3f} s",
                                     surface[k][a], settling[k][a]));
      summary[fmt::format("{}_{}", kKinds[k], kAmplitudes[a])] = {
          {"surface_reaching_time_s", number(surface[k][a])},
          {"settling_time_s", number(m.reaching_time)},
          {"rise_time_s", number(m.rise_time)},
          {"overshoot", number(m.overshoot)}};
      body += fmt::format("| {} | {} | {:.4f} | {:.4f} | {:.4f} | {:.1f} |\n", kLabels[k],
                          kAmplitudes[a], surface[k][a], m.reaching_time, m.rise_time,
                          100.0 * m.overshoot);
    }
    difference[k] = normalised_difference(*e.run(run_id(kKinds[k], "0.5")).trace, 0.5,
                                          *e.run(run_id(kKinds[k], "1.0")).trace, 1.0, step_time);
    summary[fmt::format("{}_max_normalised_difference", kKinds[k])] = difference[k];
    traces.push_back(row);
    reaching.push_back(row_reach);
    annotations.push_back(row_text);
  }

  // ERRATA 12: the ideal SM reaching time lambda A Jm / (g k), and with Coulomb friction f
  // opposing the motor, lambda A Jm / ((g - f) k).
  const Scenario& sm = e.run(run_id("sm", "0.5")).scenario;
  const SurfaceGains gains = resolve_surface_gains(sm.controller);
  const double* switching_gain = find_number(sm.controller, "switching_gain");
  const double g = switching_gain != nullptr ? *switching_gain : kNaN;
  const double jm_over_k =
      sm.controller.nominal().motor_inertia / sm.controller.nominal().spring_stiffness;
  const double friction = sm.plant.motor_friction;
  double ideal[2], with_friction[2];
  for (int a = 0; a < 2; ++a) {
    const double amplitude = kAmplitudeValues[a];
    ideal[a] = gains.lambda1 * amplitude * jm_over_k / g;
    with_friction[a] = g > friction ? gains.lambda1 * amplitude * jm_over_k / (g - friction) : kInf;
  }
  summary["sm_ideal_reaching_time_s"] = {ideal[0], ideal[1]};
  summary["sm_reaching_time_with_friction_s"] = {number(with_friction[0]),
                                                 number(with_friction[1])};
  summary["paper_sm_reaching_time_s"] = {kPaperSmReaching[0], kPaperSmReaching[1]};

  body += fmt::format(
      "\nMax normalised difference |τ_s,0.5/0.5 − τ_s,1.0/1.0| after the step: SM {:.3f}, ISM "
      "{:.3f}, ILA {:.3f}.\n\nIdeal SM reaching time λ A Jm/(g k) (λ = {:.1f} rad/s, g = {:.2f} "
      "Nm): {:.4f} s and {:.4f} s; with the plant's Coulomb friction f = {:.2f} Nm, λ A Jm/((g − "
      "f) k) = {:.4f} s and {:.4f} s. The paper's prototype: about {:.1f} s and {:.1f} s.",
      difference[0], difference[1], difference[2], gains.lambda1, g, ideal[0], ideal[1], friction,
      with_friction[0], with_friction[1], kPaperSmReaching[0], kPaperSmReaching[1]);

  report.figures.push_back(
      {{"file", "fig10_steps.png"},
       {"kind", "step_grid"},
       {"title", "Fig. 10: step responses, frame held (SM top, ISM middle, ILA bottom)"},
       {"traces", traces},
       {"row_labels", {"SM", "ISM", "ILA"}},
       {"column_labels", {"step 0.5 Nm", "step 1.0 Nm"}},
       {"reaching_times", reaching},
       {"annotations", annotations},
       {"step_time", step_time}});
  report.figures.push_back({{"file", "fig10_normalised.png"},
                            {"kind", "step_normalised"},
                            {"title", "Fig. 10 normalised: τ_s / A for both step amplitudes"},
                            {"traces", traces},
                            {"row_labels", {"SM", "ISM", "ILA"}},
                            {"amplitudes", {0.5, 1.0}}});

  // ERRATA 12's explanation: the same SM steps with a few tenths of a Nm of friction.
  double friction_reaching[2];
  json friction_traces = json::array(), friction_reach = json::array(),
       friction_text = json::array();
  for (int a = 0; a < 2; ++a) {
    const RunResult& r = e.run(friction_run_id(kAmplitudes[a]));
    friction_reaching[a] = surface_reaching_time(*r.trace, step_time, w_band);
    friction_traces.push_back(context.trace_file(r.spec));
    friction_reach.push_back(number(friction_reaching[a]));
    friction_text.push_back(fmt::format("reaching (w = 0) {:.3f} s\nideal λAJm/(gk) {:.3f} s",
                                        friction_reaching[a], ideal[a]));
  }
  const double errata_friction = e.run(friction_run_id("0.5")).scenario.plant.motor_friction;
  summary["sm_errata_friction_nm"] = errata_friction;
  summary["sm_reaching_time_errata_friction_s"] = {number(friction_reaching[0]),
                                                   number(friction_reaching[1])};
  report.summary["fig10"] = summary;
  report.figures.push_back(
      {{"file", "fig10_sm_friction.png"},
       {"kind", "step_grid"},
       {"title",
        fmt::format("SM steps with {:.2f} Nm of motor friction (ERRATA 12)", errata_friction)},
       {"traces", json::array({friction_traces})},
       {"row_labels", json::array({fmt::format("SM, f = {:.2f} Nm", errata_friction)})},
       {"column_labels", {"step 0.5 Nm", "step 1.0 Nm"}},
       {"reaching_times", json::array({friction_reach})},
       {"annotations", json::array({friction_text})},
       {"step_time", step_time}});
  body += fmt::format(
      "\n\nWith {0:.2f} Nm of motor friction (`--set plant.motor_friction={0:.2f}`, ERRATA 12) the "
      "SM reaching times become {1:.3f} s and {2:.3f} s ({3:.2f} times the ideal).",
      errata_friction, friction_reaching[0], friction_reaching[1], friction_reaching[0] / ideal[0]);

  const double ratio = surface[0][1] / surface[0][0];
  auto near = [](const double* x) {
    return std::abs(x[0] - kPaperSmReaching[0]) <= 0.3 * kPaperSmReaching[0] &&
           std::abs(x[1] - kPaperSmReaching[1]) <= 0.3 * kPaperSmReaching[1];
  };
  const bool near_paper = near(surface[0]);
  const bool near_with_friction = near(friction_reaching);
  report.claims.push_back(judge(
      "fig10", "SM reaching time about 0.1 s (0.5 Nm) and 0.2 s (1.0 Nm)",
      near_paper ? Verdict::kYes : (near_with_friction ? Verdict::kPartly : Verdict::kNo),
      fmt::format("{:.3f} s and {:.3f} s with the shipped plant ({:.2f} times the ideal "
                  "λAJm/(gk) = {:.3f} s, {:.3f} s; the prototype: about 2.5); with {:.2f} Nm of "
                  "friction (ERRATA 12) {:.3f} s and {:.3f} s",
                  surface[0][0], surface[0][1], surface[0][0] / ideal[0], ideal[0], ideal[1],
                  errata_friction, friction_reaching[0], friction_reaching[1]),
      {surface[0][0], surface[0][1], friction_reaching[0], friction_reaching[1]}));
  report.claims.push_back(
      judge("fig10", "SM: the reaching time nearly doubles from 0.5 to 1.0 Nm",
            ratio > 1.6 && ratio < 2.4 ? Verdict::kYes : Verdict::kNo,
            fmt::format("ratio {:.2f} ({:.3f} s / {:.3f} s)", ratio, surface[0][1], surface[0][0]),
            {ratio}));
  const bool same_shape = difference[1] < 0.05 && difference[2] < 0.05;
  report.claims.push_back(judge(
      "fig10", "ISM and ILA reaching-phase-free: the same response for both step amplitudes",
      same_shape ? Verdict::kYes : Verdict::kNo,
      fmt::format("max normalised difference ISM {:.3f}, ILA {:.3f} (SM {:.3f}); surface reached "
                  "after {:.4f} / {:.4f} s (ISM), {:.4f} / {:.4f} s (ILA)",
                  difference[1], difference[2], difference[0], surface[1][0], surface[1][1],
                  surface[2][0], surface[2][1]),
      {difference[1], difference[2]}));

  report.sections.push_back({"fig10",
                             "Fig. 10: steps, SM vs ISM vs ILA",
                             {"fig10_steps.png", "fig10_normalised.png", "fig10_sm_friction.png"},
                             body});
}

}  // namespace

std::unique_ptr<Experiment> step_experiment() { return std::make_unique<Steps>(); }

}  // namespace seaforce::reproduce
