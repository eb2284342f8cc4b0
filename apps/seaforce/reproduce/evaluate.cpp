#include "reproduce/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include "seaforce/analysis/boundary_dynamics.hpp"
#include "seaforce/analysis/metrics.hpp"
#include "seaforce/analysis/pd_loop.hpp"
#include "seaforce/analysis/transfer_function.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/core/field_values.hpp"

namespace seaforce::reproduce {
namespace {

// A field of a run's law, or, for a law without it (SM has no boundary layer), ILAR's preset
// value: the value the flat configuration of earlier versions held for every kind.
double law_number(const ControllerConfig& c, std::string_view field) {
  if (const double* value = find_number(c, field)) return *value;
  return *find_number(ControllerConfig(ControllerKind::kIlar), field);
}

using nlohmann::json;

std::string format(const char* pattern, ...) {
  char text[512];
  va_list args;
  va_start(args, pattern);
  std::vsnprintf(text, sizeof text, pattern, args);
  va_end(args);
  return text;
}

// 1e-3 Nm with one decimal, the paper's unit for errors.
std::string mnm(double nm, int digits = 1) {
  return std::isfinite(nm) ? format("%.*f", digits, 1e3 * nm) : "n/a";
}

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::span<const double> col(const Trace& trace, const char* name) { return trace.column(name); }

// The first whole reference period that starts at or after t [s].
double next_period_start(double t, double frequency) {
  return std::ceil(t * frequency - 1e-9) / frequency;
}

json periodic_json(const PeriodicErrorStatistics& s) {
  return {{"periods", s.periods},
          {"rms_mean", finite_or_null(s.rms_mean)},
          {"rms_std", finite_or_null(s.rms_std)},
          {"max_mean", finite_or_null(s.max_mean)},
          {"max_std", finite_or_null(s.max_std)}};
}

// Largest |e| after the start-up transient, for a shared error axis.
double error_peak_after(const Trace& trace, double begin) {
  const auto t = col(trace, "t");
  const auto d = col(trace, "tau_d");
  const auto s = col(trace, "tau_s");
  double peak = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= begin && std::isfinite(s[i] - d[i])) peak = std::max(peak, std::abs(s[i] - d[i]));
  }
  return peak;
}

// First time after step_time at which the sliding variable is within band of zero [s after the
// step]: the end of the reaching phase. NaN when w is undefined or never gets there.
double surface_reaching_time(const Trace& trace, double step_time, double band) {
  const auto t = col(trace, "t");
  const auto w = col(trace, "w");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < step_time) continue;
    if (!std::isfinite(w[i])) return kNaN;
    if (std::abs(w[i]) <= band) return t[i] - step_time;
  }
  return kNaN;
}

// max over t >= step_time of |tau_s,a / a - tau_s,b / b| [-]: zero when the responses to the two
// amplitudes have the same shape.
double normalised_difference(const Trace& a, double amplitude_a, const Trace& b, double amplitude_b,
                             double step_time) {
  const auto ta = col(a, "t");
  const auto sa = col(a, "tau_s");
  const auto sb = col(b, "tau_s");
  const std::size_t n = std::min(sa.size(), sb.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (ta[i] < step_time) continue;
    worst = std::max(worst, std::abs(sa[i] / amplitude_a - sb[i] / amplitude_b));
  }
  return worst;
}

// Paper, Table 4 [Nm]: High ILA, ILAR, AD; Low ILA, ILAR, AD. Quoted, not computed.
constexpr double kPaperRms[6] = {13.9e-3, 5.3e-3, 6.0e-3, 21.0e-3, 9.5e-3, 6.2e-3};
constexpr double kPaperRmsStd[6] = {0.3e-3, 0.4e-3, 0.19e-3, 0.3e-3, 0.8e-3, 0.27e-3};
constexpr double kPaperMax[6] = {22.4e-3, 10.8e-3, 13.6e-3, 32.0e-3, 18.6e-3, 13.5e-3};
constexpr double kPaperMaxStd[6] = {1.2e-3, 1.0e-3, 1.0e-3, 1.0e-3, 2.4e-3, 2.1e-3};
// Paper, Fig. 10's caption: SM reaching times for the 0.5 and 1.0 Nm steps [s]. Quoted.
constexpr double kPaperSmReaching[2] = {0.1, 0.2};

}  // namespace

Evaluator::Evaluator(EvaluationContext context, Report& report)
    : context_(std::move(context)), report_(report) {
  report_.quick = context_.plan.quick;
}

void Evaluator::claim(const std::string& experiment, const std::string& statement, Verdict verdict,
                      const std::string& evidence) {
  report_.claims.push_back({experiment, statement, verdict, evidence});
}

std::string Evaluator::trace_file(const RunSpec& run) const {
  return "traces/" + run.id + std::string(io::file_extension(context_.trace_format));
}

void Evaluator::write_traces(const ExperimentResult& e) {
  std::filesystem::create_directories(context_.out_dir / "traces");
  for (const RunResult& r : e.runs) {
    if (!r.trace) continue;
    io::write_trace(context_.out_dir / trace_file(r.spec), *r.trace, context_.trace_format,
                    {to_yaml(r.scenario)});
  }
}

void Evaluator::evaluate(ExperimentResult& e) {
  write_traces(e);
  const std::string& id = e.spec->id;
  if (id == "fig4")
    hold_release(e, "Fig. 4", false);
  else if (id == "fig5")
    hold_release(e, "Fig. 5", false);
  else if (id == "fig6")
    hold_release(e, "Fig. 6", false);
  else if (id == "fig7")
    hold_release(e, "Fig. 7", false);
  else if (id == "fig8")
    hold_release(e, "Fig. 8", false);
  else if (id == "fig9")
    hold_release(e, "Fig. 9", false);
  else if (id == "fig10")
    steps(e);
  else if (id == "zero_gain")
    zero_gain(e);
  else if (id == "fig11")
    hold_release(e, "Fig. 11", true);
  else if (id == "fig12")
    hold_release(e, "Fig. 12", true);
  else if (id == "table4")
    table4(e);
  else if (id == "fig14")
    impact(e);
  else if (id == "sweep")
    sweep(e);
  else if (id == "margins")
    margins();
  else if (id == "bode")
    bode();
  else
    throw std::logic_error("reproduce: no evaluation for experiment '" + id + "'");
  for (RunResult& r : e.runs) r.trace.reset();
}

// --- Figs. 4-9, 11, 12: hold and release -------------------------------------------------------

void Evaluator::hold_release(ExperimentResult& e, const std::string& paper_figure, bool passive) {
  const RunResult& r = e.runs.front();
  const Trace& tr = *r.trace;
  const Scenario& s = r.scenario;
  const double f = s.reference.frequency;
  const double release = s.human.release_time;
  const double end = s.sim.duration;
  const auto t = col(tr, "t");
  const auto tau_d = col(tr, "tau_d");
  const auto tau_s = col(tr, "tau_s");
  const auto tau_m = col(tr, "tau_m");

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

  HoldRelease h;
  h.label = r.spec.label;
  h.held_rms = held_stats.rms_mean;
  h.released_rms = released_stats.rms_mean;
  h.held_max = held_stats.max_mean;
  h.released_max = released_stats.max_mean;
  h.chattering = chattering.rms_above_cutoff;
  h.tau_m_held = cmd_held.amplitude;
  h.tau_m_released = cmd_released.amplitude;
  h.ratio_held = track_held.amplitude_ratio;
  h.ratio_released = track_released.amplitude_ratio;
  h.phase_held = track_held.phase;
  h.phase_released = track_released.phase;
  h.error_peak = error_peak_after(tr, 0.1);
  h.diverged = divergence.diverged;
  hold_release_[e.spec->id] = h;

  const std::string file = e.spec->id + "_" + std::string(to_string(s.controller.kind())) + ".png";
  json fig = {{"file", file},
              {"kind", "four_panel"},
              {"title", paper_figure + ": " + r.spec.label + ", " +
                            format("%g Hz %g Nm sine, held then released at %g s", f,
                                   s.reference.amplitude, release)},
              {"trace", trace_file(r.spec)},
              {"release_time", release}};
  // Figs. 4-9 share one error scale (finish()); the passive controllers' own scale is zoomed
  // out, as the paper notes for Fig. 11.
  fig["group"] = passive ? "passive" : "smc";
  report_.figures.push_back(fig);

  // The overshoot of a held passive PD: the largest |tau_s| while held against the amplitude.
  double held_peak = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= held.begin && t[i] < held.end) held_peak = std::max(held_peak, std::abs(tau_s[i]));
  }
  const double overshoot = held_peak / s.reference.amplitude - 1.0;

  report_.summary[e.spec->id] = {
      {"controller", r.spec.label},
      {"config", r.spec.config},
      {"overrides", r.spec.overrides},
      {"release_time_s", release},
      {"held", periodic_json(held_stats)},
      {"released", periodic_json(released_stats)},
      {"tau_m_amplitude_held_nm", finite_or_null(cmd_held.amplitude)},
      {"tau_m_amplitude_released_nm", finite_or_null(cmd_released.amplitude)},
      {"amplitude_ratio_held", finite_or_null(track_held.amplitude_ratio)},
      {"amplitude_ratio_released", finite_or_null(track_released.amplitude_ratio)},
      {"phase_held_rad", finite_or_null(track_held.phase)},
      {"phase_released_rad", finite_or_null(track_released.phase)},
      {"held_peak_overshoot", finite_or_null(overshoot)},
      {"chattering_rms_above_50hz_nm", finite_or_null(chattering.rms_above_cutoff)},
      {"chattering_fraction_above_50hz", finite_or_null(chattering.fraction_above)},
      {"diverged", divergence.diverged}};

  std::string body = format(
      "Scenario `configs/%s` with `%s`. Error statistics over whole 4 Hz periods (10^-3 Nm):\n\n"
      "| window | periods | RMS | σ_RMS | Max | σ_Max | τ_m amplitude [Nm] | |τ_s|/|τ_d| | phase "
      "[deg] |\n|---|---|---|---|---|---|---|---|---|\n",
      r.spec.config.c_str(),
      [&] {
        std::string o;
        for (const std::string& x : r.spec.overrides) o += (o.empty() ? "" : " ") + x;
        return o;
      }()
          .c_str());
  auto row = [&](const char* name, const TimeWindow& w, const PeriodicErrorStatistics& p,
                 const SineFit& c, const TrackingResponse& tr2) {
    body += format("| %s [%.2f, %.2f) s | %zu | %s | %s | %s | %s | %.3f | %.3f | %.1f |\n", name,
                   w.begin, std::min(w.end, end), p.periods, mnm(p.rms_mean).c_str(),
                   mnm(p.rms_std).c_str(), mnm(p.max_mean).c_str(), mnm(p.max_std).c_str(),
                   c.amplitude, tr2.amplitude_ratio, tr2.phase * 180.0 / kPi);
  };
  row("held", held, held_stats, cmd_held, track_held);
  row("released", released, released_stats, cmd_released, track_released);
  body += format(
      "\nChattering of τ_m (RMS above 50 Hz, from 0.5 s): %.4f Nm (%.1f %% of its power). "
      "Divergence detected: %s.",
      chattering.rms_above_cutoff, 100.0 * chattering.fraction_above,
      divergence.diverged ? "yes" : "no");

  if (e.spec->id == "fig8") {
    // The resonator acquires the oscillating energy over several periods: compare the first and
    // the last whole periods of the held phase.
    const auto& rms = held_stats.rms;
    if (rms.size() >= 4) {
      const double first = 0.5 * (rms[0] + rms[1]);
      const double last = 0.5 * (rms[rms.size() - 2] + rms[rms.size() - 1]);
      body += format(" Held phase: RMS of the first two periods %s, of the last two %s (10^-3 Nm).",
                     mnm(first).c_str(), mnm(last).c_str());
      report_.summary["fig8"]["held_first_two_periods_rms_nm"] = first;
      report_.summary["fig8"]["held_last_two_periods_rms_nm"] = last;
      const double psi = law_number(s.controller, "resonator.damping");
      const double time_constant =
          1.0 / (psi * hz_to_rad_per_s(law_number(s.controller, "resonator.frequency")));
      claim("fig8", "ILAR's resonator needs some time to acquire the oscillating energy (Fig. 8)",
            last < 0.8 * first ? Verdict::kYes : Verdict::kNo,
            format("held-phase RMS error %s in the first two periods, %s in the last two "
                   "(10^-3 Nm): with ψ = %g the resonator settles in 1/(ψω_r) = %.3f s, a "
                   "fraction of a period (ERRATA 6)",
                   mnm(first).c_str(), mnm(last).c_str(), psi, time_constant));
    }
  }

  if (passive && r.spec.label == "PID") {
    claim(e.spec->id, "passive PID: errors low while held, they increase when the load is released",
          released_stats.rms_mean > held_stats.rms_mean ? Verdict::kYes : Verdict::kNo,
          format("RMS error held %s, released %s (10^-3 Nm)", mnm(held_stats.rms_mean).c_str(),
                 mnm(released_stats.rms_mean).c_str()));
  }
  if (passive && r.spec.label == "PD") {
    const bool accurate_free = released_stats.rms_mean < held_stats.rms_mean;
    const bool overshoots = overshoot > 0.05;
    claim(e.spec->id, "passive PD: accurate when free, significant overshoots when held",
          accurate_free && overshoots
              ? Verdict::kYes
              : (accurate_free || overshoots ? Verdict::kPartly : Verdict::kNo),
          format("RMS error free %s vs held %s (10^-3 Nm); overshoot when held %.0f %% "
                 "(peak |τ_s| %.3f Nm for 0.2 Nm), |τ_s|/|τ_d| held %.2f",
                 mnm(released_stats.rms_mean).c_str(), mnm(held_stats.rms_mean).c_str(),
                 100.0 * overshoot, held_peak, track_held.amplitude_ratio));
  }

  report_.sections.push_back({e.spec->id, paper_figure + ": " + r.spec.label, {file}, body});
}

// --- Fig. 10: steps ----------------------------------------------------------------------------

void Evaluator::steps(ExperimentResult& e) {
  const char* kinds[3] = {"sm", "ism", "ila"};
  const char* labels[3] = {"SM", "ISM", "ILA"};
  const char* amplitudes[2] = {"0.5", "1.0"};
  json traces = json::array(), reaching = json::array(), annotations = json::array();
  json summary = json::object();
  double surface[3][2], settling[3][2], difference[3];
  const Scenario& s0 = e.runs.front().scenario;
  const double step_time = s0.reference.start_time;
  // |w| within 5 % of the boundary layer counts as on the surface.
  const double w_band = 0.05 * law_number(s0.controller, "boundary_layer");

  std::string body = format(
      "Scenario `configs/step.yaml` (frame held for the whole run), step at %.2f s. Surface "
      "reaching time: first time |w| <= %.1f Nm/s after the step (the end of the reaching phase; "
      "the integral surfaces are re-initialised on the step, Eq. (20)). Settling time: the error "
      "stays within 5 %% of the step from then on.\n\n"
      "| controller | step [Nm] | surface reaching [s] | 5 %% settling [s] | rise 10-90 %% [s] "
      "| overshoot [%%] |\n|---|---|---|---|---|---|\n",
      step_time, w_band);
  for (int k = 0; k < 3; ++k) {
    json row = json::array(), row_reach = json::array(), row_text = json::array();
    for (int a = 0; a < 2; ++a) {
      const RunResult& r = e.run(std::string("fig10_") + kinds[k] + "_" + amplitudes[a]);
      const Trace& tr = *r.trace;
      StepMetricsSettings settings;
      settings.step_time = step_time;
      const StepMetrics m =
          step_metrics(col(tr, "t"), col(tr, "tau_d"), col(tr, "tau_s"), settings);
      surface[k][a] = surface_reaching_time(tr, step_time, w_band);
      settling[k][a] = m.reaching_time;
      row.push_back(trace_file(r.spec));
      row_reach.push_back(finite_or_null(surface[k][a]));
      row_text.push_back(
          format("reaching (w = 0) %.3f s\n5 %% settling %.3f s", surface[k][a], settling[k][a]));
      summary[std::string(kinds[k]) + "_" + amplitudes[a]] = {
          {"surface_reaching_time_s", finite_or_null(surface[k][a])},
          {"settling_time_s", finite_or_null(m.reaching_time)},
          {"rise_time_s", finite_or_null(m.rise_time)},
          {"overshoot", finite_or_null(m.overshoot)}};
      body += format("| %s | %s | %.4f | %.4f | %.4f | %.1f |\n", labels[k], amplitudes[a],
                     surface[k][a], m.reaching_time, m.rise_time, 100.0 * m.overshoot);
    }
    difference[k] = normalised_difference(
        *e.run(std::string("fig10_") + kinds[k] + "_0.5").trace, 0.5,
        *e.run(std::string("fig10_") + kinds[k] + "_1.0").trace, 1.0, step_time);
    summary[std::string(kinds[k]) + "_max_normalised_difference"] = difference[k];
    traces.push_back(row);
    reaching.push_back(row_reach);
    annotations.push_back(row_text);
  }

  // ERRATA 12: the ideal SM reaching time lambda A Jm / (g k), and with Coulomb friction f
  // opposing the motor, lambda A Jm / ((g - f) k).
  const Scenario& sm = e.run("fig10_sm_0.5").scenario;
  const SurfaceGains gains = resolve_surface_gains(sm.controller);
  const double g = law_number(sm.controller, "switching_gain");
  const double jm_over_k =
      sm.controller.nominal().motor_inertia / sm.controller.nominal().spring_stiffness;
  const double friction = sm.plant.motor_friction;
  double ideal[2], with_friction[2];
  for (int a = 0; a < 2; ++a) {
    const double amplitude = a == 0 ? 0.5 : 1.0;
    ideal[a] = gains.lambda1 * amplitude * jm_over_k / g;
    with_friction[a] = g > friction ? gains.lambda1 * amplitude * jm_over_k / (g - friction) : kInf;
  }
  summary["sm_ideal_reaching_time_s"] = {ideal[0], ideal[1]};
  summary["sm_reaching_time_with_friction_s"] = {finite_or_null(with_friction[0]),
                                                 finite_or_null(with_friction[1])};
  summary["paper_sm_reaching_time_s"] = {kPaperSmReaching[0], kPaperSmReaching[1]};
  report_.summary["fig10"] = summary;

  body += format(
      "\nMax normalised difference |τ_s,0.5/0.5 − τ_s,1.0/1.0| after the step: SM %.3f, ISM "
      "%.3f, ILA %.3f.\n\nIdeal SM reaching time λ A Jm/(g k) (λ = %.1f rad/s, g = %.2f Nm): "
      "%.4f s and %.4f s; with the plant's Coulomb friction f = %.2f Nm, λ A Jm/((g − f) k) = "
      "%.4f s and %.4f s. The paper's prototype: about %.1f s and %.1f s.",
      difference[0], difference[1], difference[2], gains.lambda1, g, ideal[0], ideal[1], friction,
      with_friction[0], with_friction[1], kPaperSmReaching[0], kPaperSmReaching[1]);

  report_.figures.push_back({{"file", "fig10_steps.png"},
                             {"kind", "step_grid"},
                             {"title",
                              "Fig. 10: step responses, frame held (SM top, ISM "
                              "middle, ILA bottom)"},
                             {"traces", traces},
                             {"row_labels", {"SM", "ISM", "ILA"}},
                             {"column_labels", {"step 0.5 Nm", "step 1.0 Nm"}},
                             {"reaching_times", reaching},
                             {"annotations", annotations},
                             {"step_time", step_time}});
  report_.figures.push_back({{"file", "fig10_normalised.png"},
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
    const RunResult& r = e.run(std::string("fig10_sm_friction_") + amplitudes[a]);
    friction_reaching[a] = surface_reaching_time(*r.trace, step_time, w_band);
    friction_traces.push_back(trace_file(r.spec));
    friction_reach.push_back(finite_or_null(friction_reaching[a]));
    friction_text.push_back(
        format("reaching (w = 0) %.3f s\nideal λAJm/(gk) %.3f s", friction_reaching[a], ideal[a]));
  }
  const double errata_friction = e.run("fig10_sm_friction_0.5").scenario.plant.motor_friction;
  report_.summary["fig10"]["sm_errata_friction_nm"] = errata_friction;
  report_.summary["fig10"]["sm_reaching_time_errata_friction_s"] = {
      finite_or_null(friction_reaching[0]), finite_or_null(friction_reaching[1])};
  report_.figures.push_back(
      {{"file", "fig10_sm_friction.png"},
       {"kind", "step_grid"},
       {"title", format("SM steps with %.2f Nm of motor friction (ERRATA 12)", errata_friction)},
       {"traces", json::array({friction_traces})},
       {"row_labels", json::array({format("SM, f = %.2f Nm", errata_friction)})},
       {"column_labels", {"step 0.5 Nm", "step 1.0 Nm"}},
       {"reaching_times", json::array({friction_reach})},
       {"annotations", json::array({friction_text})},
       {"step_time", step_time}});
  body += format(
      "\n\nWith %.2f Nm of motor friction (`--set plant.motor_friction=%.2f`, ERRATA 12) the SM "
      "reaching times become %.3f s and %.3f s (%.2f times the ideal).",
      errata_friction, errata_friction, friction_reaching[0], friction_reaching[1],
      friction_reaching[0] / ideal[0]);

  const double ratio = surface[0][1] / surface[0][0];
  auto near = [](const double* x) {
    return std::abs(x[0] - kPaperSmReaching[0]) <= 0.3 * kPaperSmReaching[0] &&
           std::abs(x[1] - kPaperSmReaching[1]) <= 0.3 * kPaperSmReaching[1];
  };
  const bool near_paper = near(surface[0]);
  const bool near_with_friction = near(friction_reaching);
  claim("fig10", "SM reaching time about 0.1 s (0.5 Nm) and 0.2 s (1.0 Nm)",
        near_paper ? Verdict::kYes : (near_with_friction ? Verdict::kPartly : Verdict::kNo),
        format("%.3f s and %.3f s with the shipped plant (%.2f times the ideal λAJm/(gk) = %.3f "
               "s, %.3f s; the prototype: about 2.5); with %.2f Nm of friction (ERRATA 12) %.3f s "
               "and %.3f s",
               surface[0][0], surface[0][1], surface[0][0] / ideal[0], ideal[0], ideal[1],
               errata_friction, friction_reaching[0], friction_reaching[1]));
  claim("fig10", "SM: the reaching time nearly doubles from 0.5 to 1.0 Nm",
        ratio > 1.6 && ratio < 2.4 ? Verdict::kYes : Verdict::kNo,
        format("ratio %.2f (%.3f s / %.3f s)", ratio, surface[0][1], surface[0][0]));
  const bool same_shape = difference[1] < 0.05 && difference[2] < 0.05;
  claim("fig10", "ISM and ILA reaching-phase-free: the same response for both step amplitudes",
        same_shape ? Verdict::kYes : Verdict::kNo,
        format("max normalised difference ISM %.3f, ILA %.3f (SM %.3f); surface reached after "
               "%.4f / %.4f s (ISM), %.4f / %.4f s (ILA)",
               difference[1], difference[2], difference[0], surface[1][0], surface[1][1],
               surface[2][0], surface[2][1]));

  report_.sections.push_back({"fig10",
                              "Fig. 10: steps, SM vs ISM vs ILA",
                              {"fig10_steps.png", "fig10_normalised.png", "fig10_sm_friction.png"},
                              body});
}

// --- zero switching gain -----------------------------------------------------------------------

void Evaluator::zero_gain(ExperimentResult& e) {
  struct Case {
    const char* id;
    const char* label;
  };
  const Case cases[4] = {{"zero_gain_sm_mismatch", "SM, g = 0, plant kt +5 %"},
                         {"zero_gain_ism_mismatch", "ISM, g = 0, plant kt +5 %"},
                         {"zero_gain_sm_nominal", "SM, g = 0, no mismatch"},
                         {"zero_gain_ism_nominal", "ISM, g = 0, no mismatch"}};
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
    const RunResult& r = e.run(cases[i].id);
    const DivergenceReport& d = r.metrics.divergence;
    diverged[i] = d.diverged;
    const char* reason = d.reason == DivergenceReason::kNone             ? "-"
                         : d.reason == DivergenceReason::kNonFinite      ? "non-finite"
                         : d.reason == DivergenceReason::kErrorBound     ? "error bound"
                         : d.reason == DivergenceReason::kEnvelopeGrowth ? "envelope growth"
                                                                         : "saturated oscillation";
    const double final_envelope = d.envelope.empty() ? kNaN : d.envelope.back();
    traces.push_back(trace_file(r.spec));
    labels.push_back(cases[i].label);
    annotations.push_back(d.diverged ? format("diverged (%s) at t = %.2f s", reason, d.time)
                                     : format("bounded, envelope growth x%.1f", d.growth_ratio));
    summary[cases[i].id] = {{"diverged", d.diverged},
                            {"reason", reason},
                            {"time_s", finite_or_null(d.time)},
                            {"growth_ratio", finite_or_null(d.growth_ratio)},
                            {"final_envelope_nm", finite_or_null(final_envelope)}};
    body += format(
        "| %s | %s | %s | %s | %.1f | %.4f |\n", cases[i].label, d.diverged ? "yes" : "no", reason,
        d.diverged ? format("%.2f", d.time).c_str() : "-", d.growth_ratio, final_envelope);
  }

  // The linear prediction: with an exact acceleration feed-forward, SM's loop is
  // (Jm/k) s^2 + gamma k_d s + (1 - gamma) = 0, gamma = kt_true / kt_nominal, so one pole sits at
  // s ~ (gamma - 1) / (gamma k_d) > 0 for gamma > 1, and at 0 for gamma = 1 (ERRATA 12).
  const Scenario& s = e.run("zero_gain_sm_mismatch").scenario;
  const double gamma = s.plant.torque_constant / s.controller.nominal().torque_constant;
  const SurfaceGains gains = resolve_surface_gains(s.controller);
  const double jm_over_k =
      s.controller.nominal().motor_inertia / s.controller.nominal().spring_stiffness;
  const double k_d = jm_over_k * gains.lambda1;
  const double disc = gamma * gamma * k_d * k_d + 4.0 * jm_over_k * (gamma - 1.0);
  const double pole = (-gamma * k_d + std::sqrt(std::max(0.0, disc))) / (2.0 * jm_over_k);
  summary["torque_constant_ratio"] = gamma;
  summary["sm_linear_unstable_pole_per_s"] = pole;
  report_.summary["zero_gain"] = summary;
  body += format(
      "\nLinear prediction (exact acceleration feed-forward, kt ratio γ = %.3f): SM's "
      "closed loop (Jm/k) s² + γ k_d s + (1 − γ) = 0 has a pole at s = %+.2f 1/s (an e-fold "
      "every %.2f s); with γ = 1 the pole sits at s = 0. ISM's k_p = 0 loop keeps both poles "
      "in the left half plane.",
      gamma, pole, pole > 0 ? 1.0 / pole : kInf);

  report_.figures.push_back({{"file", "zero_gain.png"},
                             {"kind", "comparison"},
                             {"title",
                              "Switching gain 0: SM vs ISM, with and without a 5 % "
                              "torque-constant mismatch"},
                             {"traces", traces},
                             {"labels", labels},
                             {"annotations", annotations}});
  claim(
      "zero_gain", "SM with switching gain 0 is unstable (5 % torque-constant mismatch)",
      diverged[0] ? Verdict::kYes : Verdict::kNo,
      format("SM diverged: %s%s", diverged[0] ? "yes" : "no",
             diverged[0] ? format(" at %.2f s", e.run(cases[0].id).metrics.divergence.time).c_str()
                         : ""));
  claim("zero_gain", "ISM with switching gain 0 is still stable (same mismatch)",
        !diverged[1] ? Verdict::kYes : Verdict::kNo,
        format("ISM diverged: %s", diverged[1] ? "yes" : "no"));
  claim("zero_gain",
        "ERRATA 12: without a loop-gain mismatch SM's zero-gain loop is only marginal (pole at 0)",
        !diverged[2] ? Verdict::kYes : Verdict::kNo,
        format("SM without mismatch diverged: %s; ISM without mismatch: %s",
               diverged[2] ? "yes" : "no", diverged[3] ? "yes" : "no"));
  report_.sections.push_back({"zero_gain", "Switching gain 0: SM vs ISM", {"zero_gain.png"}, body});
}

// --- Table 4 and Fig. 13 -----------------------------------------------------------------------

void Evaluator::table4(ExperimentResult& e) {
  const char* kinds[5] = {"ila", "ilar", "adaptive", "pid", "pd"};
  const char* labels[5] = {"ILA", "ILAR", "AD", "PID", "PD"};
  json stats = json::object();
  auto cell = [&](const char* condition, const char* kind) {
    const PeriodicErrorStatistics& p =
        e.run(std::string("table4_") + condition + "_" + kind).metrics.periodic;
    return Table4Cell{p.rms_mean, p.rms_std, p.max_mean, p.max_std, p.periods};
  };
  Table4& table = report_.table4;
  for (int c = 0; c < 6; ++c) {
    table.simulated[c] = cell(c < 3 ? "held" : "free", kinds[c % 3]);
    table.paper[c] = {kPaperRms[c], kPaperRmsStd[c], kPaperMax[c], kPaperMaxStd[c], 120};
  }
  table.filled = true;

  std::string body =
      "Scenarios `configs/sine_held.yaml` (high impedance) and `configs/sine_free.yaml` (low "
      "impedance), separate runs as in the paper; statistics over whole 4 Hz periods after " +
      format(
          "%.1f s. [table4.csv](table4.csv), [table4.md](table4.md). The adaptive "
          "controller's error is measured against its reference model τ_r (8 Hz, critically "
          "damped, Eq. (26)), as Appendix B defines it; every other error against τ_d.\n\n",
          kTable4SettleTime);
  body +=
      "Per-period RMS and maximum error in 10^-3 Nm, simulation (paper):\n\n"
      "| | High ILA | High ILAR | High AD | Low ILA | Low ILAR | Low AD |\n"
      "|---|---|---|---|---|---|---|\n";
  auto row = [&](const char* name, double Table4Cell::*field, int digits) {
    body += std::string("| ") + name;
    for (int c = 0; c < 6; ++c) {
      body += " | " + mnm(table.simulated[c].*field, digits) + " (" +
              mnm(table.paper[c].*field, digits) + ")";
    }
    body += " |\n";
  };
  row("RMS", &Table4Cell::rms_mean, 1);
  row("σ_RMS", &Table4Cell::rms_std, 2);
  row("Max", &Table4Cell::max_mean, 1);
  row("σ_Max", &Table4Cell::max_std, 2);
  body += format("| periods | %zu | %zu | %zu | %zu | %zu | %zu |\n", table.simulated[0].periods,
                 table.simulated[1].periods, table.simulated[2].periods, table.simulated[3].periods,
                 table.simulated[4].periods, table.simulated[5].periods);
  body +=
      "\nThe simulated human is deterministic (no voluntary torque, tremor or sensor noise in "
      "these scenarios), so the run settles into a periodic steady state and the standard "
      "deviations over periods are far below the paper's, which reflect a real hand.\n";
  body +=
      "\nFig. 13 adds the passive controllers (RMS / Max, 10^-3 Nm):\n\n"
      "| | held RMS | held Max | free RMS | free Max |\n|---|---|---|---|---|\n";

  json summary = json::object();
  double rms[2][5];
  for (int k = 0; k < 5; ++k) {
    json per = json::object();
    for (int c = 0; c < 2; ++c) {
      const char* condition = c == 0 ? "held" : "free";
      const Table4Cell x = cell(condition, kinds[k]);
      rms[c][k] = x.rms_mean;
      per[c == 0 ? "high" : "low"] = {{"rms", {x.rms_mean, finite_or_null(x.rms_std)}},
                                      {"max", {x.max_mean, finite_or_null(x.max_std)}}};
      summary[std::string(condition) + "_" + kinds[k]] = {
          {"rms_mean_nm", finite_or_null(x.rms_mean)},
          {"rms_std_nm", finite_or_null(x.rms_std)},
          {"max_mean_nm", finite_or_null(x.max_mean)},
          {"max_std_nm", finite_or_null(x.max_std)},
          {"periods", x.periods},
          {"diverged",
           e.run(std::string("table4_") + condition + "_" + kinds[k]).metrics.divergence.diverged}};
    }
    const Table4Cell h = cell("held", kinds[k]), l = cell("free", kinds[k]);
    body += format("| %s | %s ± %s | %s ± %s | %s ± %s | %s ± %s |\n", labels[k],
                   mnm(h.rms_mean).c_str(), mnm(h.rms_std, 2).c_str(), mnm(h.max_mean).c_str(),
                   mnm(h.max_std, 2).c_str(), mnm(l.rms_mean).c_str(), mnm(l.rms_std, 2).c_str(),
                   mnm(l.max_mean).c_str(), mnm(l.max_std, 2).c_str());
    stats[labels[k]] = per;
  }
  report_.summary["table4"] = summary;

  // Fig. 13 in the paper's order: PID, PD, ILA, ILAR, AD.
  json ordered = json::object();
  for (const char* name : {"PID", "PD", "ILA", "ILAR", "AD"}) ordered[name] = stats[name];
  json paper = json::object();
  for (int k = 0; k < 3; ++k) {
    paper[labels[k]] = {
        {"high",
         {{"rms", {kPaperRms[k], kPaperRmsStd[k]}}, {"max", {kPaperMax[k], kPaperMaxStd[k]}}}},
        {"low",
         {{"rms", {kPaperRms[k + 3], kPaperRmsStd[k + 3]}},
          {"max", {kPaperMax[k + 3], kPaperMaxStd[k + 3]}}}}};
  }
  json fig = {{"file", "fig13_comparison.png"},
              {"kind", "table4_bars"},
              {"title", format("Fig. 13: per-period errors, mean ± 3σ over %zu periods "
                               "(x: the paper's Table 4)",
                               table.simulated[0].periods)},
              {"stats", ordered},
              {"paper", paper},
              {"sigma", 3.0}};
  // JSON keeps object keys sorted; plot.py draws the controllers in this order.
  fig["order"] = {"PID", "PD", "ILA", "ILAR", "AD"};
  report_.figures.push_back(fig);

  // ILA = 0, ILAR = 1, AD = 2, PID = 3, PD = 4.
  const bool ilar_high = rms[0][1] < 0.8 * rms[0][0], ilar_low = rms[1][1] < 0.8 * rms[1][0];
  claim("table4", "ILAR shows an evident improvement w.r.t. ILA (RMS at least 20 % lower)",
        ilar_high && ilar_low ? Verdict::kYes
                              : (ilar_high || ilar_low ? Verdict::kPartly : Verdict::kNo),
        format("RMS high %s vs %s, low %s vs %s (ILAR vs ILA, 10^-3 Nm; paper 5.3 vs 13.9, 9.5 "
               "vs 21.0)",
               mnm(rms[0][1]).c_str(), mnm(rms[0][0]).c_str(), mnm(rms[1][1]).c_str(),
               mnm(rms[1][0]).c_str()));
  const double ad = 0.5 * (rms[0][2] + rms[1][2]), ilar = 0.5 * (rms[0][1] + rms[1][1]);
  claim("table4",
        "the adaptive controller is only slightly better than ILAR (mean RMS of both conditions "
        "lower, by less than a factor 2)",
        ad <= ilar && ad > 0.5 * ilar ? Verdict::kYes
                                      : (ad <= ilar ? Verdict::kPartly : Verdict::kNo),
        format("AD %s vs ILAR %s (mean of high and low, 10^-3 Nm; paper 6.1 vs 7.4); high %s vs "
               "%s, low %s vs %s",
               mnm(ad).c_str(), mnm(ilar).c_str(), mnm(rms[0][2]).c_str(), mnm(rms[0][1]).c_str(),
               mnm(rms[1][2]).c_str(), mnm(rms[1][1]).c_str()));
  int passive_worse = 0;
  for (int c = 0; c < 2; ++c) {
    const double best_passive = std::min(rms[c][3], rms[c][4]);
    const double worst_other = std::max({rms[c][0], rms[c][1], rms[c][2]});
    passive_worse += best_passive > worst_other ? 1 : 0;
  }
  claim("table4",
        "the passive PID and PD are less accurate than ILA, ILAR and AD (Fig. 13), in both "
        "conditions",
        passive_worse == 2 ? Verdict::kYes : (passive_worse == 1 ? Verdict::kPartly : Verdict::kNo),
        format("RMS high: PID %s, PD %s vs ILA %s, ILAR %s, AD %s; low: PID %s, PD %s vs ILA "
               "%s, ILAR %s, AD %s (10^-3 Nm)",
               mnm(rms[0][3]).c_str(), mnm(rms[0][4]).c_str(), mnm(rms[0][0]).c_str(),
               mnm(rms[0][1]).c_str(), mnm(rms[0][2]).c_str(), mnm(rms[1][3]).c_str(),
               mnm(rms[1][4]).c_str(), mnm(rms[1][0]).c_str(), mnm(rms[1][1]).c_str(),
               mnm(rms[1][2]).c_str()));
  claim("table4", "ILA and ILAR errors are larger at low impedance than at high (Table 4)",
        rms[1][0] > rms[0][0] && rms[1][1] > rms[0][1] ? Verdict::kYes : Verdict::kNo,
        format("ILA low %s vs high %s, ILAR low %s vs high %s (10^-3 Nm)", mnm(rms[1][0]).c_str(),
               mnm(rms[0][0]).c_str(), mnm(rms[1][1]).c_str(), mnm(rms[0][1]).c_str()));

  report_.sections.push_back(
      {"table4", "Table 4 and Fig. 13: quantitative comparison", {"fig13_comparison.png"}, body});
}

// --- Fig. 14: intermittent impact --------------------------------------------------------------

void Evaluator::impact(ExperimentResult& e) {
  json traces = json::array(), labels = json::array(), peaks = json::array();
  json summary = json::object();
  double peak[2], mean_peak[2], rms[2], rms_desired[2];
  std::size_t impacts[2];
  const char* ids[2] = {"fig14_adaptive", "fig14_ilar"};
  for (int i = 0; i < 2; ++i) {
    const RunResult& r = e.run(ids[i]);
    const ContactPeaks& c = r.metrics.contact;
    peak[i] = c.peak;
    impacts[i] = c.impacts.size();
    double sum = 0.0;
    for (const ContactImpact& x : c.impacts) sum += x.peak;
    mean_peak[i] = c.impacts.empty() ? 0.0 : sum / static_cast<double>(c.impacts.size());
    rms[i] = r.metrics.error.rms;
    const Trace& tr = *r.trace;
    rms_desired[i] =
        error_summary(col(tr, "t"), col(tr, "tau_d"), col(tr, "tau_s"), {r.spec.settle_time, kInf})
            .rms;
    traces.push_back(trace_file(r.spec));
    labels.push_back(r.spec.label);
    peaks.push_back(peak[i]);
    summary[r.spec.label] = {{"peak_contact_torque_nm", peak[i]},
                             {"mean_impact_peak_nm", mean_peak[i]},
                             {"impacts", impacts[i]},
                             {"tracking_rms_nm", finite_or_null(rms[i])},
                             {"rms_against_tau_d_nm", finite_or_null(rms_desired[i])},
                             {"diverged", r.metrics.divergence.diverged}};
  }
  report_.summary["fig14"] = summary;
  const Scenario& s = e.runs.front().scenario;
  report_.figures.push_back({{"file", "fig14_impact.png"},
                             {"kind", "impact"},
                             {"title", format("Fig. 14: intermittent contact (body at %.2f rad, "
                                              "%g Nm/rad): adaptive (top) vs ILAR (bottom)",
                                              s.contact.position, s.contact.stiffness)},
                             {"traces", traces},
                             {"labels", labels},
                             {"peak_contact", peaks}});
  std::string body = format(
      "Scenario `configs/impact.yaml`: free frame, contact body at %.2f rad (stiffness %g "
      "Nm/rad, damping %g Nm s/rad); statistics from %.1f s on.\n\n"
      "| controller | impacts | peak contact torque [Nm] | mean impact peak [Nm] | tracking RMS "
      "[10^-3 Nm] | RMS against τ_d [10^-3 Nm] |\n|---|---|---|---|---|---|\n"
      "| adaptive (against τ_r) | %zu | %.3f | %.3f | %s | %s |\n| ILAR | %zu | %.3f | %.3f | %s | "
      "%s |\n",
      s.contact.position, s.contact.stiffness, s.contact.damping, e.runs.front().spec.settle_time,
      impacts[0], peak[0], mean_peak[0], mnm(rms[0]).c_str(), mnm(rms_desired[0]).c_str(),
      impacts[1], peak[1], mean_peak[1], mnm(rms[1]).c_str(), mnm(rms_desired[1]).c_str());
  claim("fig14", "the adaptive controller lowers the impact force",
        mean_peak[0] < mean_peak[1] ? Verdict::kYes : Verdict::kNo,
        format("mean impact peak %.3f vs %.3f Nm, largest %.3f vs %.3f Nm (adaptive vs ILAR)",
               mean_peak[0], mean_peak[1], peak[0], peak[1]));
  claim("fig14", "ILAR keeps higher tracking performance during the impacts",
        rms[1] < rms[0] ? Verdict::kYes : Verdict::kNo,
        format("tracking RMS %s (ILAR, against τ_d) vs %s (adaptive, against its reference "
               "model τ_r; %s against τ_d), 10^-3 Nm",
               mnm(rms[1]).c_str(), mnm(rms[0]).c_str(), mnm(rms_desired[0]).c_str()));
  report_.sections.push_back(
      {"fig14", "Fig. 14: intermittent impact, adaptive vs ILAR", {"fig14_impact.png"}, body});
}

// --- the psi / k_r sweep -----------------------------------------------------------------------

void Evaluator::sweep(ExperimentResult& e) {
  const SweepGrid grid = sweep_grid(context_.plan);
  const RunResult& ila = e.run("sweep_ila");
  sweep_ila_rms_ = ila.metrics.periodic.rms_mean;
  ControllerConfig ilar_config = ila.scenario.controller;
  ilar_config.set_kind(ControllerKind::kIlar);
  const BoundaryDynamics base = boundary_dynamics_from(ilar_config);

  json rms = json::array(), bound = json::array(), predicted = json::array();
  std::size_t agree = 0, cells = 0;
  double best = kInf, best_psi = kNaN, best_kr = kNaN;
  std::string body = format(
      "Scenario `configs/sine_free.yaml` (low impedance) with ILAR, `controller.resonator.damping` "
      "= ψ and `controller.resonator.gain` = k_r; k_r = 0 is ILA. Per-period RMS error over %d "
      "whole periods after %.1f s, in 10^-3 Nm, and in brackets the ratio to ILA: simulated / "
      "predicted by the corrected Eq. (25) (|η → e| at ω_r relative to ILA; \"unst.\" beyond "
      "the Routh-Hurwitz bound on k_r).\n\n| ψ | k_r bound [s/Nm] |",
      period_counts(context_.plan).sweep, kSweepSettleTime);
  for (double k_r : grid.resonator_gain) {
    if (k_r > 0.0) body += format(" k_r = %g |", k_r);
  }
  body += "\n|---|---|";
  for (double k_r : grid.resonator_gain) body += k_r > 0.0 ? "---|" : "";
  body += "\n";
  for (double psi : grid.resonator_damping) {
    BoundaryDynamics d = base;
    d.resonator_damping = psi;
    const double upper = resonator_gain_bound(d).upper;
    bound.push_back(upper);
    json row = json::array(), row_predicted = json::array();
    body += format("| %g | %.4f |", psi, upper);
    for (double k_r : grid.resonator_gain) {
      char id[64];
      std::snprintf(id, sizeof id, "sweep_psi%g_kr%g", psi, k_r);
      const RunResult& r = k_r == 0.0 ? ila : e.run(id);
      const bool diverged = r.metrics.divergence.diverged;
      const double value = diverged ? kNaN : r.metrics.periodic.rms_mean;
      row.push_back(finite_or_null(value));
      d.resonator_gain = k_r;
      const bool stable = k_r < upper;
      const double ratio_predicted = stable ? error_gain_at_resonance(d).relative : kNaN;
      row_predicted.push_back(finite_or_null(ratio_predicted));
      if (k_r == 0.0) continue;
      const double ratio = value / sweep_ila_rms_;
      const std::string simulated = diverged ? std::string("div.") : format("%.2f", ratio);
      body += ' ';
      body += diverged ? std::string("diverged") : mnm(value);
      body += stable ? format(" (%s / %.2f) |", simulated.c_str(), ratio_predicted)
                     : format(" (%s / unst.) |", simulated.c_str());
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
  body += format(
      "\nCells where the analysis predicts the simulated outcome (better or worse than "
      "ILA; unstable = diverged or worse): %zu of %zu.",
      agree, cells);
  sweep_best_psi_ = best_psi;
  sweep_best_kr_ = best_kr;
  report_.summary["sweep"] = {{"psi", grid.resonator_damping},
                              {"k_r", grid.resonator_gain},
                              {"rms_nm", rms},
                              {"k_r_bound", bound},
                              {"predicted_ratio_at_wr", predicted},
                              {"ila_rms_nm", sweep_ila_rms_},
                              {"best",
                               {{"psi", finite_or_null(best_psi)},
                                {"k_r", finite_or_null(best_kr)},
                                {"rms_nm", finite_or_null(best)}}},
                              {"bound_agreement", {agree, cells}}};
  report_.figures.push_back({{"file", "sweep_psi_kr.png"},
                             {"kind", "sweep_heatmap"},
                             {"title", "ILAR per-period RMS error over ψ and k_r (low impedance)"},
                             {"psi", grid.resonator_damping},
                             {"k_r", grid.resonator_gain},
                             {"rms", rms},
                             {"bound", bound},
                             {"reference_rms", sweep_ila_rms_}});
  claim("sweep", "ILAR improves on ILA for a suitable ψ and k_r (ERRATA 6)",
        best < 0.8 * sweep_ila_rms_ ? Verdict::kYes
                                    : (best < sweep_ila_rms_ ? Verdict::kPartly : Verdict::kNo),
        format("best ILAR %s at ψ = %g, k_r = %g vs ILA %s (10^-3 Nm, low impedance)",
               mnm(best).c_str(), best_psi, best_kr, mnm(sweep_ila_rms_).c_str()));
  claim("sweep",
        "the corrected Eq. (25) and its k_r bound predict where ILAR beats ILA in simulation",
        agree == cells ? Verdict::kYes : (2 * agree >= cells ? Verdict::kPartly : Verdict::kNo),
        format("%zu of %zu (ψ, k_r) cells agree", agree, cells));
  report_.sections.push_back(
      {"sweep", "ILAR: ψ / k_r sweep and the stability bound", {"sweep_psi_kr.png"}, body});
}

// --- Eq. (17) margins --------------------------------------------------------------------------

void Evaluator::margins() {
  const Scenario s = load_scenario(context_.configs_dir / "sine_hold_release.yaml");
  PdMarginSweepSettings settings;
  settings.model = s.controller.nominal();
  settings.lambda1 = resolve_surface_gains(s.controller).lambda1;
  settings.min_human_inertia = 1e-5;
  settings.max_human_inertia = 1.0;
  settings.points = 41;
  settings.sampling.control_rate = s.sim.control_rate;
  settings.sampling.delay_samples = s.sensors.actuation_delay_samples;
  const std::vector<PdMarginPoint> points = pd_margin_sweep(settings);

  auto db = [](double k) { return std::isfinite(k) && k > 0.0 ? 20.0 * std::log10(k) : kNaN; };
  json inertia = json::array(), sm_cont = json::array(), sm_samp = json::array(),
       ism_samp = json::array(), sm_mu = json::array();
  for (const PdMarginPoint& p : points) {
    inertia.push_back(p.human_inertia);
    sm_cont.push_back(finite_or_null(db(p.sm.classical_gain_margin)));
    sm_samp.push_back(finite_or_null(db(p.sm.sampled_gain_margin)));
    ism_samp.push_back(finite_or_null(db(p.ism.sampled_gain_margin)));
    sm_mu.push_back(p.sm.paper_gain_margin);
  }
  // The held hand of the scenarios and two reference inertias.
  const double held = s.human.inertia;
  std::string body = format(
      "Eq. (17): the force loop closed by the PD equivalent controls against a pure-inertia "
      "human J_h, with Table 1 and the wood frame (J_l = %g kg m²). SM's Eq. (14) has k_p = −1, "
      "ISM's Eq. (19) with λ2 = k/Jm has k_p = 0; both have k_d = Jm λ1/k = %.4f s. Sampled: "
      "%g Hz zero-order hold with %d sample(s) of actuation delay.\n\n"
      "| J_h [kg m²] | SM μ_g = k_p + c0 | SM gain margin, continuous [dB] | SM sampled [dB] | ISM "
      "μ_g | ISM continuous | ISM sampled [dB] |\n|---|---|---|---|---|---|---|\n",
      s.plant.link_inertia,
      s.controller.nominal().motor_inertia * settings.lambda1 /
          s.controller.nominal().spring_stiffness,
      settings.sampling.control_rate, settings.sampling.delay_samples);
  json table = json::array();
  for (double j : {0.0, held, 0.01, 0.1}) {
    const PdLoop sm_loop = sm_equivalent_loop(s.controller.nominal(), j, settings.lambda1);
    const PdLoop ism_loop = ism_equivalent_loop(s.controller.nominal(), j, settings.lambda1,
                                                resolve_surface_gains(s.controller).lambda2);
    const PdLoopMargins sm = pd_loop_margins(sm_loop, settings.sampling);
    const PdLoopMargins ism = pd_loop_margins(ism_loop, settings.sampling);
    body += format("| %g | %.4f | %.2f | %.2f | %.4f | %s | %.2f |\n", j, sm.paper_gain_margin,
                   db(sm.classical_gain_margin), db(sm.sampled_gain_margin), ism.paper_gain_margin,
                   std::isinf(ism.classical_gain_margin) ? "infinite" : "finite",
                   db(ism.sampled_gain_margin));
    table.push_back({{"human_inertia", j},
                     {"sm_paper_gain_margin", sm.paper_gain_margin},
                     {"sm_gain_margin_db", finite_or_null(db(sm.classical_gain_margin))},
                     {"sm_sampled_gain_margin_db", finite_or_null(db(sm.sampled_gain_margin))},
                     {"ism_paper_gain_margin", ism.paper_gain_margin},
                     {"ism_gain_margin_infinite", std::isinf(ism.classical_gain_margin)},
                     {"ism_sampled_gain_margin_db", finite_or_null(db(ism.sampled_gain_margin))}});
  }
  report_.summary["margins"] = {{"points", table}};
  const PdLoopMargins sm_held = pd_loop_margins(
      sm_equivalent_loop(s.controller.nominal(), held, settings.lambda1), settings.sampling);
  const PdLoopMargins ism_held =
      pd_loop_margins(ism_equivalent_loop(s.controller.nominal(), held, settings.lambda1,
                                          resolve_surface_gains(s.controller).lambda2),
                      settings.sampling);
  body +=
      "\nμ_g is the paper's margin (the constant term of F's denominator); the gain margins "
      "are the factor on the PD gains at which the loop turns unstable.";
  report_.figures.push_back(
      {{"file", "margins_eq17.png"},
       {"kind", "margins"},
       {"title", "Eq. (17): gain margin of the equivalent controls against human inertia"},
       {"inertia", inertia},
       {"curves",
        {{"SM (k_p = -1), continuous", sm_cont},
         {format("SM (k_p = -1), sampled %g kHz, %d-sample delay",
                 settings.sampling.control_rate / 1000.0, settings.sampling.delay_samples),
          sm_samp},
         {format("ISM (k_p = 0), sampled %g kHz, %d-sample delay (continuous: infinite)",
                 settings.sampling.control_rate / 1000.0, settings.sampling.delay_samples),
          ism_samp}}},
       {"marker_inertia", {{"held hand", held}}},
       {"ylabel", "gain margin [dB]"}});
  claim("margins",
        "SM's Eq. (14) (k_p = −1) has a small gain margin μ_g = Jm/(Jl + Jh) that vanishes with "
        "the human inertia; ISM's k_p = 0 avoids it",
        sm_held.paper_gain_margin < ism_held.paper_gain_margin &&
                db(sm_held.sampled_gain_margin) < db(ism_held.sampled_gain_margin)
            ? Verdict::kYes
            : Verdict::kNo,
        format("held hand J_h = %g: SM μ_g = %.3f, gain margin %.2f dB (sampled %.2f dB); ISM "
               "μ_g = %.3f, continuous margin infinite, sampled %.2f dB",
               held, sm_held.paper_gain_margin, db(sm_held.classical_gain_margin),
               db(sm_held.sampled_gain_margin), ism_held.paper_gain_margin,
               db(ism_held.sampled_gain_margin)));
  report_.sections.push_back(
      {"margins", "Eq. (17): stability margins against human inertia", {"margins_eq17.png"}, body});
}

// --- Eq. (25) frequency response ---------------------------------------------------------------

void Evaluator::bode() {
  Scenario s = load_scenario(context_.configs_dir / "sine_hold_release.yaml");
  // The file's default controller is ILA; its resonator settings are ILAR's.
  s.controller.set_kind(ControllerKind::kIlar);
  const BoundaryDynamics configured = boundary_dynamics_from(s.controller);
  // The literal reading of "slightly < 1" (the shipped config), a lightly damped resonator at
  // half its stability bound on k_r, and the best cell of the simulated sweep.
  BoundaryDynamics light = configured;
  light.resonator_damping = 0.1;
  light.resonator_gain = 0.5 * resonator_gain_bound(light).upper;
  std::vector<std::pair<std::string, BoundaryDynamics>> variants{
      {format("ILAR ψ = %g, k_r = %g (shipped)", configured.resonator_damping,
              configured.resonator_gain),
       configured},
      {format("ILAR ψ = %g, k_r = %.3g (half its bound)", light.resonator_damping,
              light.resonator_gain),
       light}};
  if (std::isfinite(sweep_best_psi_) && !(sweep_best_psi_ == configured.resonator_damping &&
                                          sweep_best_kr_ == configured.resonator_gain)) {
    BoundaryDynamics best = configured;
    best.resonator_damping = sweep_best_psi_;
    best.resonator_gain = sweep_best_kr_;
    variants.push_back(
        {format("ILAR ψ = %g, k_r = %g (best of the sweep)", sweep_best_psi_, sweep_best_kr_),
         best});
  }

  const std::vector<double> hz = log_grid(0.1, 200.0, 400);
  std::vector<double> omega(hz.size());
  for (std::size_t i = 0; i < hz.size(); ++i) omega[i] = hz_to_rad_per_s(hz[i]);
  const std::vector<FrequencyPoint> ila_response =
      seaforce::bode(ila_boundary_transfer(configured), omega);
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
    const std::vector<FrequencyPoint> response = seaforce::bode(boundary_transfer(d), omega);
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
    table += format("| %s | %s | %.1f | %+.1f at %.1f |\n", label.c_str(),
                    boundary_stable(d) ? "yes" : "no", notch, peak, peak_hz);
  }
  report_.figures.push_back({{"file", "bode_eq25.png"},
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
  report_.summary["bode"] = {{"variants", at_wr},
                             {"derived_abc", {derived.a, derived.b, derived.c}},
                             {"printed_abc", {printed_a, printed_b, printed_c}},
                             {"k_r_bound_shipped", resonator_gain_bound(configured).upper},
                             {"k_r_bound_light", resonator_gain_bound(light).upper}};
  std::string body = format(
      "w/η = N(s)/(s³ + a s² + b s + c) with N = s² + 2ψω_r s + ω_r², a = α + 2ψω_r, b = ω_r² + "
      "2ψω_r α, c = ω_r²(α + β), α = g(k/Jm)/Φ = %.2f 1/s, β = g(k/Jm)k_r (ERRATA 5). At ω_r the "
      "ratio to ILA is 2ψ|jω_r + α| / |β − 2ψω_r + j2ψα|: the resonator attenuates only when β "
      "clearly exceeds 2ψω_r, and amplifies around β ≈ 2ψω_r.\n\n",
      configured.alpha());
  body += table;
  body += format(
      "\nDenominator for the shipped ψ = %g, k_r = %g: derived a = %.1f, b = %.0f, c = %.0f; as "
      "printed under Eq. (25): a = %.2f, b = %.1f, c = %.0f. Stability bound on k_r: %.4f s/Nm "
      "(ψ = %g), %.4f s/Nm (ψ = %g).",
      psi, kr, derived.a, derived.b, derived.c, printed_a, printed_b, printed_c,
      resonator_gain_bound(configured).upper, configured.resonator_damping,
      resonator_gain_bound(light).upper, light.resonator_damping);
  claim("bode", "the resonator reduces the disturbance response near ω_r (Eq. (25)'s notch)",
        shipped_db < -3.0 ? Verdict::kYes : (best_notch < -3.0 ? Verdict::kPartly : Verdict::kNo),
        format("|w/η| at 4 Hz vs ILA: %.1f dB for the shipped ψ = %g, k_r = %g (deepest of the "
               "variants %.1f dB); a shallow dip with a peak above ω_r, not a deep notch "
               "(ERRATA 6)",
               shipped_db, psi, kr, best_notch));
  report_.sections.push_back(
      {"bode", "Eq. (25): disturbance-to-w response, ILA vs ILAR", {"bode_eq25.png"}, body});
}

// --- cross-figure claims -----------------------------------------------------------------------

void Evaluator::finish() {
  // One error scale for Figs. 4-9, so that they compare at a glance; the passive controllers
  // keep their own (zoomed-out) scale.
  double peak = 0.0;
  for (const auto& [id, h] : hold_release_) {
    if (id != "fig11" && id != "fig12" && std::isfinite(h.error_peak))
      peak = std::max(peak, h.error_peak);
  }
  for (json& fig : report_.figures) {
    if (fig.contains("group")) {
      if (fig["group"] == "smc" && peak > 0.0) fig["error_ylim"] = {-1.1 * peak, 1.1 * peak};
      fig.erase("group");
    }
  }

  const char* smc[5] = {"fig4", "fig5", "fig6", "fig7", "fig9"};
  bool all_present = true;
  for (const char* id : smc) all_present = all_present && hold_release_.count(id) > 0;
  if (!all_present) return;
  const HoldRelease& sm = hold_release_.at("fig4");
  const HoldRelease& ism = hold_release_.at("fig5");
  const HoldRelease& ila = hold_release_.at("fig6");
  const HoldRelease& ilar = hold_release_.at("fig7");
  const HoldRelease& stw = hold_release_.at("fig9");

  // "Reasonable accuracy": no divergence and RMS error below 15 % of the 0.2 Nm amplitude in
  // both conditions (the paper's own worst case, ILA at low impedance, is 21.0e-3 Nm = 10.5 %).
  bool retained = true;
  std::string evidence = "RMS held / released (10^-3 Nm):";
  for (const char* id : smc) {
    const HoldRelease& h = hold_release_.at(id);
    retained = retained && !h.diverged && h.held_rms < 0.03 && h.released_rms < 0.03;
    evidence += " " + h.label + " " + mnm(h.held_rms) + " / " + mnm(h.released_rms) + ";";
  }
  evidence.pop_back();
  report_.claims.insert(
      report_.claims.begin(),
      Claim{"fig4",
            "torque tracking is retained in high and low impedance by every SMC (RMS < "
            "15 % of the amplitude)",
            retained ? Verdict::kYes : Verdict::kNo, evidence});

  const bool chatter_free = ila.chattering < stw.chattering && ilar.chattering < stw.chattering;
  const bool stw_below_ism = stw.chattering < ism.chattering;
  report_.claims.insert(
      report_.claims.begin() + 1,
      Claim{
          "fig9", "ILA and ILAR are chattering-free; STW shows some chattering (less than ISM/SM)",
          chatter_free && stw_below_ism ? Verdict::kYes
                                        : (chatter_free ? Verdict::kPartly : Verdict::kNo),
          format("RMS of τ_m above 50 Hz: ILA %.4f, ILAR %.4f, STW %.4f, ISM %.4f, SM %.4f Nm",
                 ila.chattering, ilar.chattering, stw.chattering, ism.chattering, sm.chattering)});

  // After the release the command changes amplitude while the tracking stays similar.
  const double change = ila.tau_m_released / ila.tau_m_held;
  const bool adapts = std::abs(change - 1.0) > 0.2 && ila.released_rms < 2.0 * ila.held_rms;
  report_.claims.insert(
      report_.claims.begin() + 2,
      Claim{"fig6", "after the release τ_m changes its amplitude to retain the same tracking (ILA)",
            adapts ? Verdict::kYes : Verdict::kNo,
            format("τ_m amplitude %.3f → %.3f Nm (x%.2f); RMS error %s → %s (10^-3 Nm)",
                   ila.tau_m_held, ila.tau_m_released, change, mnm(ila.held_rms).c_str(),
                   mnm(ila.released_rms).c_str())});

  const bool similar = sm.held_rms < 1.5 * ism.held_rms && ism.held_rms < 1.5 * sm.held_rms &&
                       sm.released_rms < 1.5 * ism.released_rms &&
                       ism.released_rms < 1.5 * sm.released_rms;
  report_.claims.insert(
      report_.claims.begin() + 3,
      Claim{"fig4", "SM behaves similarly to ISM on the sine (RMS within a factor 1.5)",
            similar ? Verdict::kYes : Verdict::kNo,
            format("RMS held %s vs %s, released %s vs %s (SM vs ISM, 10^-3 Nm)",
                   mnm(sm.held_rms).c_str(), mnm(ism.held_rms).c_str(),
                   mnm(sm.released_rms).c_str(), mnm(ism.released_rms).c_str())});

  if (hold_release_.count("fig11") && hold_release_.count("fig12")) {
    const HoldRelease& pid = hold_release_.at("fig11");
    const HoldRelease& pd = hold_release_.at("fig12");
    const double d_ila = std::abs(ila.ratio_released - ila.ratio_held);
    const double d_pid = std::abs(pid.ratio_released - pid.ratio_held);
    const double d_pd = std::abs(pd.ratio_released - pd.ratio_held);
    report_.claims.push_back(
        {"fig12",
         "passive controllers cannot give the same force dynamics in different environments",
         d_pid > d_ila && d_pd > d_ila ? Verdict::kYes : Verdict::kNo,
         format("change of |τ_s|/|τ_d| at 4 Hz from held to released: PID %.2f → %.2f, PD "
                "%.2f → %.2f, ILA %.3f → %.3f",
                pid.ratio_held, pid.ratio_released, pd.ratio_held, pd.ratio_released,
                ila.ratio_held, ila.ratio_released)});
  }
}

}  // namespace seaforce::reproduce
