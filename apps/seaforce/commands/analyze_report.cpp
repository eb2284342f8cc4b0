#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <variant>

#include "json_number.hpp"
#include "seaforce/analysis/boundary_dynamics.hpp"
#include "seaforce/analysis/transfer_function.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/equivalent_pd_gains.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/model/human_parameters.hpp"
#include "tools/analysis_report.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

json num(double v) { return json_number(v, NanMeaning::kNoValue); }

// What a kind's law declares decides what applies: an integral surface declares lambda2, a
// linear boundary its boundary_layer, a switching law its switching_gain.
bool declares(const ControllerConfig& c, std::string_view field) {
  return find_number(c, field) != nullptr || find_flag(c, field) != nullptr;
}
double number(const ControllerConfig& c, std::string_view field) {
  const double* value = find_number(c, field);
  return value != nullptr ? *value : kNaN;
}
bool is_periodic(const ReferenceParameters& r) {
  return (r.kind == ReferenceKind::kSine || r.kind == ReferenceKind::kSquare) && r.frequency > 0;
}

/// The PD on e that Eq. (17) closes the loop with, as the configured law reports it.
EquivalentPdGains feedback_gains(const Scenario& s) {
  const AnyController controller = make_controller(s.controller, s.sim.control_period());
  return std::visit([](const auto& law) noexcept { return law.equivalent_pd_gains(); },
                    controller.law());
}

json surface_section(const Scenario& s, const EquivalentPdGains& feedback) {
  const ControllerConfig& c = s.controller;
  const NominalModel& n = c.nominal();
  json j;
  j["controller"] = to_string(c.kind());
  j["law"] = describe(c.kind());
  if (declares(c, "lambda2")) {
    const SurfaceGains g = resolve_surface_gains(c);
    j["surface"] = "integral surface (18), w = e' + lambda1 e + lambda2 int(e)";
    j["lambda1"] = num(g.lambda1);
    j["lambda2"] = num(g.lambda2);
    j["lambda1_source"] = std::isnan(number(c, "lambda1")) ? "auto" : "configured";
    j["lambda2_source"] = std::isnan(number(c, "lambda2")) ? "auto" : "configured";
    j["k_p"] = num(feedback.k_p);
    j["k_d"] = num(feedback.k_d);
    j["natural_frequency_rad"] = num(g.natural_frequency());
    j["natural_frequency_hz"] = num(g.natural_frequency() / kTwoPi);
    j["damping_ratio"] = num(g.damping_ratio());
    j["k_p_zero_lambda2"] = num(n.spring_stiffness / n.motor_inertia);
  } else if (declares(c, "lambda1")) {
    const double lambda = resolve_surface_gains(c).lambda1;
    j["surface"] = "standard surface (12), w = e' + lambda e";
    j["lambda"] = num(lambda);
    j["lambda_source"] = std::isnan(number(c, "lambda1")) ? "auto" : "configured";
    j["k_p"] = feedback.k_p;
    j["k_d"] = num(feedback.k_d);
    j["corner_frequency_hz"] = num(lambda / kTwoPi);
    j["time_constant"] = num(1.0 / lambda);
  } else if (const auto* pid = std::get_if<PassivePidController::Parameters>(&c.law())) {
    const PassivePidController::Parameters& p = *pid;
    j["surface"] = nullptr;
    j["p_gain"] = num(p.p_gain);
    j["d_gain"] = num(p.d_gain);
    j["i_gain"] = num(p.i_gain);
    j["integral_rolloff_hz"] = num(p.integral_rolloff);
    j["feedforward_gain"] = num(p.feedforward_gain);
    j["k_p"] = num(feedback.k_p);
    j["k_d"] = num(feedback.k_d);
  } else if (declares(c, "reference_bandwidth")) {
    j["surface"] = nullptr;
    j["reference_bandwidth_hz"] = num(number(c, "reference_bandwidth"));
    j["tracking_bandwidth_hz"] = num(number(c, "tracking_bandwidth"));
  } else {
    // A law this report has no section for: its own gains as it declares them.
    j["surface"] = nullptr;
    json gains = json::array();
    for (const FieldValue& f : field_values(c)) {
      const double* value = std::get_if<double>(&f.value);
      if (value == nullptr || f.path.find('.') != std::string::npos || f.path == "torque_limit") {
        continue;
      }
      gains.push_back(
          {{"name", f.path}, {"value", num(*value)}, {"unit", std::string(f.spec.unit)}});
    }
    j["gains"] = gains;
    j["k_p"] = num(feedback.k_p);
    j["k_d"] = num(feedback.k_d);
  }
  return j;
}

json switching_section(const Scenario& s) {
  const ControllerConfig& c = s.controller;
  json j;
  const bool applies = declares(c, "switching_gain");
  j["applies"] = applies;
  if (!applies) return j;
  j["switching_gain"] = num(number(c, "switching_gain"));
  // v = Jm (theta_h'' - estimate) of Eq. (11) is dominated while |v| < g.
  j["acceleration_error_covered"] = num(number(c, "switching_gain") / c.nominal().motor_inertia);
  j["boundary_layer"] =
      declares(c, "boundary_layer") ? num(number(c, "boundary_layer")) : json(nullptr);
  const bool* reinitialize = find_flag(c, "reinitialize");
  j["reset_threshold"] =
      reinitialize != nullptr && *reinitialize ? num(number(c, "reset_threshold")) : json(nullptr);
  return j;
}

json margin_point(const Scenario& s, const EquivalentPdGains& f, const AnalyzeSettings& settings,
                  const SampledLoopSettings& sampling, double human_inertia) {
  const SeaParameters& plant = s.plant;
  const NominalModel& n = s.controller.nominal();
  const double actuation = plant.torque_constant / n.torque_constant;
  const double scale = actuation * n.spring_stiffness / plant.spring_stiffness;
  PdLoop loop;
  loop.spring_stiffness = plant.spring_stiffness;
  loop.motor_inertia = plant.motor_inertia;
  loop.link_inertia = plant.link_inertia;
  loop.human_inertia = human_inertia;
  loop.proportional_gain = scale * f.k_p;
  if (settings.fold_feedforward) {
    // + Jm_nom theta_h'' with theta_h'' = tau_s / (Jl + J_h): a negative k_p on tau_d - tau_s.
    loop.proportional_gain -= actuation * n.motor_inertia / (plant.link_inertia + human_inertia);
  }
  loop.derivative_gain = scale * f.k_d;
  const PdLoopMargins m = pd_loop_margins(loop, sampling);
  return {{"human_inertia", num(human_inertia)},
          {"load_coefficient", num(loop.load_coefficient())},
          {"k_p", num(loop.proportional_gain)},
          {"k_d", num(loop.derivative_gain)},
          {"continuous_stable", m.continuous_stable},
          {"paper_gain_margin", num(m.paper_gain_margin)},
          {"classical_gain_margin", num(m.classical_gain_margin)},
          {"dominant_pole_real", num(m.dominant_pole_real)},
          {"delay_margin", num(m.delay_margin)},
          {"sampled_stable", m.sampled.stable},
          {"sampled_spectral_radius", num(m.sampled.spectral_radius)},
          {"sampled_decay_rate", num(m.sampled.decay_rate)},
          {"sampled_gain_margin", num(m.sampled_gain_margin)}};
}

json margins_section(const Scenario& s, const EquivalentPdGains& f,
                     const AnalyzeSettings& settings) {
  json j;
  j["applies"] = f.defined;
  if (!f.defined) {
    j["reason"] = std::string(f.reason);
    return j;
  }
  const SeaParameters& plant = s.plant;
  const NominalModel& n = s.controller.nominal();
  const double actuation = plant.torque_constant / n.torque_constant;
  j["loop"] = std::string(f.law);
  j["human_model"] = "pure inertia J_h, Eq. (15) (its stiffness and damping are left out)";
  j["controller_k_p"] = num(f.k_p);
  j["controller_k_d"] = num(f.k_d);
  j["loop_gain_factor"] = num(actuation * n.spring_stiffness / plant.spring_stiffness);
  j["feedforward_folded"] = settings.fold_feedforward;
  j["plant"] = {{"spring_stiffness", num(plant.spring_stiffness)},
                {"motor_inertia", num(plant.motor_inertia)},
                {"link_inertia", num(plant.link_inertia)}};
  const SampledLoopSettings sampling{s.sim.control_rate, s.sensors.actuation_delay_samples,
                                     settings.derivative};
  j["sampling"] = {
      {"control_rate", num(sampling.control_rate)},
      {"delay_samples", sampling.delay_samples},
      {"derivative", settings.derivative == DerivativeKind::kSampledRate ? "sampled_rate"
                                                                         : "backward_difference"}};
  const std::vector<double> grid =
      settings.inertia_points == 1 ? std::vector<double>{settings.min_human_inertia}
                                   : log_grid(settings.min_human_inertia,
                                              settings.max_human_inertia, settings.inertia_points);
  j["grid"] = json::array();
  for (const double jh : grid) j["grid"].push_back(margin_point(s, f, settings, sampling, jh));
  j["configured_human"] = json::array();
  auto configured = [&](const char* label, const char* field, double jh) {
    json p = margin_point(s, f, settings, sampling, jh);
    p["label"] = label;
    p["field"] = field;
    j["configured_human"].push_back(p);
  };
  if (s.human.schedule != HumanSchedule::kFree) {
    configured("held", "human.inertia", s.human.inertia);
  }
  if (s.human.schedule != HumanSchedule::kHeld) {
    configured("released", "human.released_inertia", s.human.released_inertia);
  }
  return j;
}

// |eta -> e|(j omega) of ILAR over ILA's.
double relative_error_gain(const BoundaryDynamics& ilar, double frequency) {
  BoundaryDynamics ila = ilar;
  ila.resonator_gain = 0.0;
  const std::complex<double> s(0.0, kTwoPi * frequency);
  return std::abs(evaluate(boundary_error_transfer(ilar), s)) /
         std::abs(evaluate(boundary_error_transfer(ila), s));
}

json boundary_section(const Scenario& s) {
  const ControllerConfig& c = s.controller;
  json j;
  const bool boundary_layer = declares(c, "boundary_layer");
  j["applies"] = boundary_layer && number(c, "switching_gain") > 0.0;
  if (!boundary_layer) {
    j["reason"] = "only ILA and ILAR have a linear boundary layer";
    return j;
  }
  if (!(number(c, "switching_gain") > 0.0)) {
    j["reason"] = "switching gain 0: the boundary layer has no feedback";
    return j;
  }
  BoundaryDynamics d = boundary_dynamics_from(c);
  // ILA: show what ILAR with its preset resonator would give.
  d.resonator_gain = c.parameters<IntegralSlidingModeController::Parameters>().resonator.gain;
  j["resonator_active"] = declares(c, "resonator.gain");
  j["switching_gain"] = num(d.switching_gain);
  j["boundary_layer"] = num(d.boundary_layer);
  j["plant_gain"] = num(d.switching_gain * d.spring_stiffness / d.motor_inertia);
  j["alpha"] = num(d.alpha());
  j["alpha_hz"] = num(d.alpha() / kTwoPi);
  j["beta"] = num(d.beta());
  j["resonator"] = {{"frequency", num(d.resonator_frequency)},
                    {"damping", num(d.resonator_damping)},
                    {"gain", num(d.resonator_gain)}};
  const CubicCoefficients cubic = boundary_denominator(d);
  j["cubic"] = {{"a", num(cubic.a)}, {"b", num(cubic.b)}, {"c", num(cubic.c)}};
  j["stable"] = boundary_stable(d);
  const ResonatorGainBound bound = resonator_gain_bound(d);
  j["k_r_bound"] = {{"lower", num(bound.lower)}, {"upper", num(bound.upper)}};
  const double break_even = resonator_break_even_gain(d);
  j["break_even_k_r"] = num(break_even);
  std::string verdict;
  if (!(d.resonator_gain > bound.lower && d.resonator_gain < bound.upper)) {
    verdict = "outside the stability bound: the boundary dynamics are unstable";
  } else if (d.resonator_gain <= 0.0) {
    verdict = "no resonator gain: ILA's error";
  } else if (d.resonator_gain < break_even) {
    verdict = "below break-even: the error at the resonator frequency is larger than ILA's";
  } else {
    verdict = "between break-even and the bound: the resonator lowers the error at its frequency";
  }
  j["k_r_verdict"] = verdict;
  j["notch_depth"] = num(notch_depth(d));
  const ResonanceGain at = error_gain_at_resonance(d);
  j["at_resonator_frequency"] = {{"frequency", num(d.resonator_frequency)},
                                 {"ilar", num(at.ilar)},
                                 {"ila", num(at.ila)},
                                 {"relative", num(at.relative)}};
  if (is_periodic(s.reference) &&
      std::abs(s.reference.frequency - d.resonator_frequency) > 1e-9 * d.resonator_frequency) {
    j["at_reference_frequency"] = {
        {"frequency", num(s.reference.frequency)},
        {"relative", num(relative_error_gain(d, s.reference.frequency))}};
  } else {
    j["at_reference_frequency"] = nullptr;
  }
  return j;
}

}  // namespace

void AnalyzeSettings::validate_or_throw() const {
  // The grid is logarithmic (a positive start) and spans human inertias, whose range is the
  // human model's.
  const double human_max = HumanParameters::kInertia.hi;
  Validator v;
  v.positive("--inertia-min", min_human_inertia, human_max, "kg m^2")
      .positive("--inertia-max", max_human_inertia, human_max, "kg m^2")
      .in_range_int("--inertia-points", static_cast<long long>(inertia_points), 1, 1000)
      .require(inertia_points == 1 || max_human_inertia > min_human_inertia, "--inertia-max",
               "must be larger than --inertia-min");
  v.throw_if_invalid();
}

json analyze_scenario(const Scenario& s, const AnalyzeSettings& settings) {
  settings.validate_or_throw();
  json j;
  j["scenario"] = s.name;
  j["controller"] = to_string(s.controller.kind());
  const NominalModel& n = s.controller.nominal();
  j["nominal"] = {{"spring_stiffness", num(n.spring_stiffness)},
                  {"motor_inertia", num(n.motor_inertia)},
                  {"link_inertia", num(n.link_inertia)},
                  {"torque_constant", num(n.torque_constant)}};
  j["plant"] = {{"spring_stiffness", num(s.plant.spring_stiffness)},
                {"motor_inertia", num(s.plant.motor_inertia)},
                {"link_inertia", num(s.plant.link_inertia)},
                {"torque_constant", num(s.plant.torque_constant)}};
  j["units"] = {{"lambda1", "rad/s"},
                {"lambda2", "rad^2/s^2"},
                {"k_p", "-"},
                {"k_d", "s"},
                {"human_inertia", "kg m^2"},
                {"dominant_pole_real", "1/s"},
                {"delay_margin", "s"},
                {"alpha", "1/s"},
                {"k_r", "s/Nm"},
                {"switching_gain", "Nm"},
                {"boundary_layer", "Nm/s"},
                {"acceleration_error_covered", "rad/s^2"},
                {"error_gain", "Nm / (Nm/s^2)"}};
  const EquivalentPdGains feedback = feedback_gains(s);
  j["surface"] = surface_section(s, feedback);
  j["switching"] = switching_section(s);
  j["margins"] = margins_section(s, feedback, settings);
  j["boundary"] = boundary_section(s);
  return j;
}

json gains_for_bandwidth(double bandwidth, double damping, const NominalModel& nominal) {
  Validator v;
  v.positive("--bandwidth", bandwidth, 1.0e5, "Hz").positive("--damping", damping, 100.0);
  v.throw_if_invalid();
  if (const auto problem = nominal.validate()) throw ConfigError(*problem);
  const SurfaceGains g = surface_gains_from_bandwidth(bandwidth, damping);
  const EquivalentControlGains e = equivalent_control_gains(g, nominal);
  const SurfaceGains safe = surface_gains_without_proportional_action(nominal);
  const EquivalentControlGains safe_e = equivalent_control_gains(safe, nominal);
  json j;
  j["bandwidth_hz"] = num(bandwidth);
  j["damping_ratio"] = num(damping);
  j["nominal"] = {{"spring_stiffness", num(nominal.spring_stiffness)},
                  {"motor_inertia", num(nominal.motor_inertia)}};
  j["lambda1"] = num(g.lambda1);
  j["lambda2"] = num(g.lambda2);
  j["k_p"] = num(e.k_p);
  j["k_d"] = num(e.k_d);
  j["set"] = {"controller.lambda1=" + format_number(g.lambda1),
              "controller.lambda2=" + format_number(g.lambda2)};
  j["without_proportional_action"] = {
      {"lambda1", num(safe.lambda1)},
      {"lambda2", num(safe.lambda2)},
      {"k_p", num(safe_e.k_p)},
      {"k_d", num(safe_e.k_d)},
      {"natural_frequency_hz", num(safe.natural_frequency() / kTwoPi)},
      {"damping_ratio", num(safe.damping_ratio())}};
  return j;
}

double json_double(const json& value) {
  if (value.is_number()) return value.get<double>();
  if (value.is_string()) {
    const std::string& text = value.get_ref<const std::string&>();
    if (text == "inf") return kInf;
    if (text == "-inf") return -kInf;
  }
  return kNaN;
}

}  // namespace seaforce::cli
