// Figs. 4-9, 11 and 12: a 4 Hz sine tracked while the frame is held, then after it is released.

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "json_number.hpp"
#include "reproduce/experiments/experiments.hpp"
#include "reproduce/text.hpp"
#include "reproduce/trace_measures.hpp"
#include "seaforce/analysis/boundary_dynamics.hpp"
#include "seaforce/analysis/metrics.hpp"

namespace seaforce::reproduce {
namespace {

using nlohmann::json;

json number(double value) { return cli::json_number(value, cli::NanMeaning::kNoValue); }

json periodic_json(const PeriodicErrorStatistics& s) {
  return {{"periods", s.periods},
          {"rms_mean", number(s.rms_mean)},
          {"rms_std", number(s.rms_std)},
          {"max_mean", number(s.max_mean)},
          {"max_std", number(s.max_std)}};
}

class HoldRelease final : public Experiment {
 public:
  explicit HoldRelease(HoldReleaseFigure figure) : figure_(std::move(figure)) {}

  ExperimentSpec plan(const PlanSettings&) const override {
    return {figure_.id, figure_.title, {figure_.run}};
  }

  void evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings& findings,
                Report& report) const override;

 private:
  HoldReleaseFigure figure_;
};

void HoldRelease::evaluate(const ExperimentResult& e, const EvaluationContext& context,
                           Findings& findings, Report& report) const {
  const RunResult& r = e.runs.front();
  const Trace& tr = *r.trace;
  const Scenario& s = r.scenario;
  const std::string& id = figure_.id;
  const double f = s.reference.frequency;
  const double release = s.human.release_time;
  const double end = s.sim.duration;
  const auto t = tr.column("t");
  const auto tau_d = tr.column("tau_d");
  const auto tau_s = tr.column("tau_s");
  const auto tau_m = tr.column("tau_m");

  // Held: whole periods from 0.5 s (past the start-up) to the release. Released: whole periods
  // from one period after the first period boundary that follows the release.
  const TimeWindow held{0.5, release};
  const TimeWindow released{next_period_start(release, f) + 1.0 / f, end};
  const PeriodicErrorStatistics held_stats = periodic_error_statistics(t, tau_d, tau_s, f, held);
  const PeriodicErrorStatistics released_stats =
      periodic_error_statistics(t, tau_d, tau_s, f, released);
  ChatteringSettings chatter;
  chatter.window = {0.5, end};
  const ChatteringIndex chattering = chattering_index(t, tau_m, chatter);
  const SineFit cmd_held = fit_sine(t, tau_m, f, held);
  const SineFit cmd_released = fit_sine(t, tau_m, f, released);
  const TrackingResponse track_held = tracking_response(t, tau_d, tau_s, f, held);
  const TrackingResponse track_released = tracking_response(t, tau_d, tau_s, f, released);
  const DivergenceReport& divergence = r.metrics.divergence;

  HoldReleaseFindings& h = findings.hold_release[id];
  h.label = r.spec.label;
  h.held_rms = held_stats.rms_mean;
  h.released_rms = released_stats.rms_mean;
  h.chattering = chattering.rms_above_cutoff;
  h.tau_m_held = cmd_held.amplitude;
  h.tau_m_released = cmd_released.amplitude;
  h.ratio_held = track_held.amplitude_ratio;
  h.ratio_released = track_released.amplitude_ratio;
  h.error_peak = error_peak_after(tr, 0.1);
  h.diverged = divergence.diverged;
  h.passive = figure_.passive;

  const std::string file = fmt::format("{}_{}.png", id, to_string(s.controller.kind()));
  json fig = {
      {"file", file},
      {"kind", "four_panel"},
      {"title", fmt::format("{}: {}, {:g} Hz {:g} Nm sine, held then released at {:g} s",
                            figure_.paper_figure, r.spec.label, f, s.reference.amplitude, release)},
      {"trace", context.trace_file(r.spec)},
      {"release_time", release}};
  // Figs. 4-9 share one error scale (sine_comparison); the passive controllers' own scale is
  // zoomed out, as the paper notes for Fig. 11.
  fig["group"] = figure_.passive ? "passive" : "smc";
  report.figures.push_back(fig);

  // The overshoot of a held passive PD: the largest |tau_s| while held against the amplitude.
  double held_peak = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= held.begin && t[i] < held.end) held_peak = std::max(held_peak, std::abs(tau_s[i]));
  }
  const double overshoot = held_peak / s.reference.amplitude - 1.0;

  report.summary[id] = {{"controller", r.spec.label},
                        {"config", r.spec.config},
                        {"overrides", r.spec.overrides},
                        {"release_time_s", release},
                        {"held", periodic_json(held_stats)},
                        {"released", periodic_json(released_stats)},
                        {"tau_m_amplitude_held_nm", number(cmd_held.amplitude)},
                        {"tau_m_amplitude_released_nm", number(cmd_released.amplitude)},
                        {"amplitude_ratio_held", number(track_held.amplitude_ratio)},
                        {"amplitude_ratio_released", number(track_released.amplitude_ratio)},
                        {"phase_held_rad", number(track_held.phase)},
                        {"phase_released_rad", number(track_released.phase)},
                        {"held_peak_overshoot", number(overshoot)},
                        {"chattering_rms_above_50hz_nm", number(chattering.rms_above_cutoff)},
                        {"chattering_fraction_above_50hz", number(chattering.fraction_above)},
                        {"diverged", divergence.diverged}};

  std::string body = fmt::format(
      "Scenario `configs/{}` with `{}`. Error statistics over whole 4 Hz periods (10^-3 Nm):\n\n"
      "| window | periods | RMS | σ_RMS | Max | σ_Max | τ_m amplitude [Nm] | |τ_s|/|τ_d| | phase "
      "[deg] |\n|---|---|---|---|---|---|---|---|---|\n",
      r.spec.config, joined(r.spec.overrides));
  auto row = [&](const char* name, const TimeWindow& w, const PeriodicErrorStatistics& p,
                 const SineFit& c, const TrackingResponse& response) {
    body += fmt::format(
        "| {} [{:.2f}, {:.2f}) s | {} | {} | {} | {} | {} | {:.3f} | {:.3f} | {:.1f} |\n", name,
        w.begin, std::min(w.end, end), p.periods, milli(p.rms_mean), milli(p.rms_std),
        milli(p.max_mean), milli(p.max_std), c.amplitude, response.amplitude_ratio,
        response.phase * 180.0 / kPi);
  };
  row("held", held, held_stats, cmd_held, track_held);
  row("released", released, released_stats, cmd_released, track_released);
  body += fmt::format(
      "\nChattering of τ_m (RMS above 50 Hz, from 0.5 s): {:.4f} Nm ({:.1f} % of its power). "
      "Divergence detected: {}.",
      chattering.rms_above_cutoff, 100.0 * chattering.fraction_above,
      divergence.diverged ? "yes" : "no");

  const double held_rms = held_stats.rms_mean, released_rms = released_stats.rms_mean;
  switch (figure_.claim) {
    case HoldReleaseClaim::kNone:
      break;
    case HoldReleaseClaim::kResonatorBuildUp: {
      // The resonator acquires the oscillating energy over several periods: compare the first
      // and the last whole periods of the held phase.
      const auto& rms = held_stats.rms;
      if (rms.size() < 4) break;
      const double first = 0.5 * (rms[0] + rms[1]);
      const double last = 0.5 * (rms[rms.size() - 2] + rms[rms.size() - 1]);
      body += fmt::format(
          " Held phase: RMS of the first two periods {}, of the last two {} (10^-3 Nm).",
          milli(first), milli(last));
      report.summary[id]["held_first_two_periods_rms_nm"] = first;
      report.summary[id]["held_last_two_periods_rms_nm"] = last;
      const BoundaryDynamics resonator = boundary_dynamics_from(s.controller);
      const double psi = resonator.resonator_damping;
      const double time_constant = 1.0 / (psi * resonator.omega_r());
      report.claims.push_back(judge(
          id, "ILAR's resonator needs some time to acquire the oscillating energy (Fig. 8)",
          last < 0.8 * first ? Verdict::kYes : Verdict::kNo,
          fmt::format("held-phase RMS error {} in the first two periods, {} in the last two "
                      "(10^-3 Nm): with ψ = {:g} the resonator settles in 1/(ψω_r) = {:.3f} s, a "
                      "fraction of a period (ERRATA 6)",
                      milli(first), milli(last), psi, time_constant),
          {first, last}));
      break;
    }
    case HoldReleaseClaim::kPidReleaseWorse:
      report.claims.push_back(
          judge(id, "passive PID: errors low while held, they increase when the load is released",
                released_rms > held_rms ? Verdict::kYes : Verdict::kNo,
                fmt::format("RMS error held {}, released {} (10^-3 Nm)", milli(held_rms),
                            milli(released_rms)),
                {held_rms, released_rms}));
      break;
    case HoldReleaseClaim::kPdHeldOvershoot: {
      const bool accurate_free = released_rms < held_rms;
      const bool overshoots = overshoot > 0.05;
      report.claims.push_back(
          judge(id, "passive PD: accurate when free, significant overshoots when held",
                accurate_free && overshoots
                    ? Verdict::kYes
                    : (accurate_free || overshoots ? Verdict::kPartly : Verdict::kNo),
                fmt::format("RMS error free {} vs held {} (10^-3 Nm); overshoot when held {:.0f} % "
                            "(peak |τ_s| {:.3f} Nm for 0.2 Nm), |τ_s|/|τ_d| held {:.2f}",
                            milli(released_rms), milli(held_rms), 100.0 * overshoot, held_peak,
                            track_held.amplitude_ratio),
                {held_rms, released_rms, overshoot}));
      break;
    }
  }

  report.sections.push_back({id, figure_.paper_figure + ": " + r.spec.label, {file}, body});
}

// "Fig. 4" from "fig4".
std::string paper_figure_of(const std::string& id) { return "Fig. " + id.substr(3); }

std::string hold_release_title(const std::string& label, double release_time) {
  return fmt::format("{}, sine held then released at {} s", label, plain(release_time));
}

}  // namespace

HoldReleaseFigure sliding_mode_figure(const std::string& id, const std::string& kind,
                                      const std::string& label, double release_time,
                                      double duration, HoldReleaseClaim claim) {
  RunSpec run{id + "_" + kind,
              label,
              "sine_hold_release.yaml",
              {"controller.kind=" + kind, "human.release_time=" + plain(release_time),
               "sim.duration=" + plain(duration)}};
  return {id, paper_figure_of(id), hold_release_title(label, release_time), run, false, claim};
}

HoldReleaseFigure passive_figure(const std::string& id, const std::string& kind,
                                 const std::string& label, const std::string& config,
                                 double release_time, HoldReleaseClaim claim) {
  RunSpec run{id + "_" + kind, label, config, {}};
  return {
      id,   paper_figure_of(id), hold_release_title("passive " + label, release_time), run, true,
      claim};
}

std::unique_ptr<Experiment> hold_release_experiment(HoldReleaseFigure figure) {
  return std::make_unique<HoldRelease>(std::move(figure));
}

}  // namespace seaforce::reproduce
