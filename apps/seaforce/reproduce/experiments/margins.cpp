// Eq. (17): the force loop closed by SM's and ISM's PD equivalent controls against a pure-inertia
// human, and its gain margin as the human inertia grows. No simulation.

#include <fmt/core.h>

#include <cmath>

#include "json_number.hpp"
#include "reproduce/experiments/experiments.hpp"
#include "seaforce/analysis/pd_loop.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/surface_gains.hpp"

namespace seaforce::reproduce {
namespace {

using nlohmann::json;

json number(double value) { return cli::json_number(value, cli::NanMeaning::kNoValue); }

// A gain factor in dB; NaN when there is no finite positive margin.
double db(double k) { return std::isfinite(k) && k > 0.0 ? 20.0 * std::log10(k) : kNaN; }

class Margins final : public Experiment {
 public:
  ExperimentSpec plan(const PlanSettings&) const override {
    return {"margins", "Eq. (17) margins against human inertia (SM vs ISM)", {}};
  }
  void evaluate(const ExperimentResult& e, const EvaluationContext& context, Findings& findings,
                Report& report) const override;
};

void Margins::evaluate(const ExperimentResult&, const EvaluationContext& context, Findings&,
                       Report& report) const {
  const Scenario s = context.load("sine_hold_release.yaml");
  PdMarginSweepSettings settings;
  settings.model = s.controller.nominal();
  const SurfaceGains gains = resolve_surface_gains(s.controller);
  settings.lambda1 = gains.lambda1;
  settings.min_human_inertia = 1e-5;
  settings.max_human_inertia = 1.0;
  settings.points = 41;
  settings.sampling.control_rate = s.sim.control_rate;
  settings.sampling.delay_samples = s.sensors.actuation_delay_samples;
  const std::vector<PdMarginPoint> points = pd_margin_sweep(settings);

  json inertia = json::array(), sm_cont = json::array(), sm_samp = json::array(),
       ism_samp = json::array();
  for (const PdMarginPoint& p : points) {
    inertia.push_back(p.human_inertia);
    sm_cont.push_back(number(db(p.sm.classical_gain_margin)));
    sm_samp.push_back(number(db(p.sm.sampled_gain_margin)));
    ism_samp.push_back(number(db(p.ism.sampled_gain_margin)));
  }
  // The held hand of the scenarios and two reference inertias.
  const double held = s.human.inertia;
  std::string body = fmt::format(
      "Eq. (17): the force loop closed by the PD equivalent controls against a pure-inertia "
      "human J_h, with Table 1 and the wood frame (J_l = {:g} kg m²). SM's Eq. (14) has k_p = −1, "
      "ISM's Eq. (19) with λ2 = k/Jm has k_p = 0; both have k_d = Jm λ1/k = {:.4f} s. Sampled: "
      "{:g} Hz zero-order hold with {} sample(s) of actuation delay.\n\n"
      "| J_h [kg m²] | SM μ_g = k_p + c0 | SM gain margin, continuous [dB] | SM sampled [dB] | ISM "
      "μ_g | ISM continuous | ISM sampled [dB] |\n|---|---|---|---|---|---|---|\n",
      s.plant.link_inertia,
      s.controller.nominal().motor_inertia * settings.lambda1 /
          s.controller.nominal().spring_stiffness,
      settings.sampling.control_rate, settings.sampling.delay_samples);
  auto margins_at = [&](double human_inertia) {
    return std::pair{
        pd_loop_margins(sm_equivalent_loop(s.controller.nominal(), human_inertia, gains.lambda1),
                        settings.sampling),
        pd_loop_margins(ism_equivalent_loop(s.controller.nominal(), human_inertia, gains.lambda1,
                                            gains.lambda2),
                        settings.sampling)};
  };
  json table = json::array();
  for (double j : {0.0, held, 0.01, 0.1}) {
    const auto [sm, ism] = margins_at(j);
    body += fmt::format(
        "| {:g} | {:.4f} | {:.2f} | {:.2f} | {:.4f} | {} | {:.2f} |\n", j, sm.paper_gain_margin,
        db(sm.classical_gain_margin), db(sm.sampled_gain_margin), ism.paper_gain_margin,
        std::isinf(ism.classical_gain_margin) ? "infinite" : "finite", db(ism.sampled_gain_margin));
    table.push_back({{"human_inertia", j},
                     {"sm_paper_gain_margin", sm.paper_gain_margin},
                     {"sm_gain_margin_db", number(db(sm.classical_gain_margin))},
                     {"sm_sampled_gain_margin_db", number(db(sm.sampled_gain_margin))},
                     {"ism_paper_gain_margin", ism.paper_gain_margin},
                     {"ism_gain_margin_infinite", std::isinf(ism.classical_gain_margin)},
                     {"ism_sampled_gain_margin_db", number(db(ism.sampled_gain_margin))}});
  }
  report.summary["margins"] = {{"points", table}};
  const auto [sm_held, ism_held] = margins_at(held);
  body +=
      "\nμ_g is the paper's margin (the constant term of F's denominator); the gain margins "
      "are the factor on the PD gains at which the loop turns unstable.";
  const std::string sampling =
      fmt::format("sampled {:g} kHz, {}-sample delay", settings.sampling.control_rate / 1000.0,
                  settings.sampling.delay_samples);
  report.figures.push_back(
      {{"file", "margins_eq17.png"},
       {"kind", "margins"},
       {"title", "Eq. (17): gain margin of the equivalent controls against human inertia"},
       {"inertia", inertia},
       {"curves",
        {{"SM (k_p = -1), continuous", sm_cont},
         {"SM (k_p = -1), " + sampling, sm_samp},
         {"ISM (k_p = 0), " + sampling + " (continuous: infinite)", ism_samp}}},
       {"marker_inertia", {{"held hand", held}}},
       {"ylabel", "gain margin [dB]"}});
  const double sm_sampled_db = db(sm_held.sampled_gain_margin);
  const double ism_sampled_db = db(ism_held.sampled_gain_margin);
  report.claims.push_back(judge(
      "margins",
      "SM's Eq. (14) (k_p = −1) has a small gain margin μ_g = Jm/(Jl + Jh) that vanishes with "
      "the human inertia; ISM's k_p = 0 avoids it",
      sm_held.paper_gain_margin < ism_held.paper_gain_margin && sm_sampled_db < ism_sampled_db
          ? Verdict::kYes
          : Verdict::kNo,
      fmt::format("held hand J_h = {:g}: SM μ_g = {:.3f}, gain margin {:.2f} dB (sampled {:.2f} "
                  "dB); ISM μ_g = {:.3f}, continuous margin infinite, sampled {:.2f} dB",
                  held, sm_held.paper_gain_margin, db(sm_held.classical_gain_margin), sm_sampled_db,
                  ism_held.paper_gain_margin, ism_sampled_db),
      {sm_held.paper_gain_margin, ism_held.paper_gain_margin, sm_sampled_db, ism_sampled_db}));
  report.sections.push_back(
      {"margins", "Eq. (17): stability margins against human inertia", {"margins_eq17.png"}, body});
}

}  // namespace

std::unique_ptr<Experiment> margins_experiment() { return std::make_unique<Margins>(); }

}  // namespace seaforce::reproduce
