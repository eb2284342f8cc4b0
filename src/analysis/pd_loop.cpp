#include "seaforce/analysis/pd_loop.hpp"

#include <algorithm>
#include <cmath>

#include "seaforce/analysis/state_space.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/model/human_parameters.hpp"

namespace seaforce {

namespace {

void require_valid(const PdLoop& loop) {
  if (auto error = loop.validate()) throw ConfigError(*error);
}
void require_valid(const SampledLoopSettings& settings) {
  if (auto error = settings.validate()) throw ConfigError(*error);
}

PdLoop scaled(PdLoop loop, double factor) {
  loop.proportional_gain *= factor;
  loop.derivative_gain *= factor;
  return loop;
}

}  // namespace

std::optional<std::string> PdLoop::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.positive("spring_stiffness", spring_stiffness, 1.0e9, "Nm/rad")
      .positive("motor_inertia", motor_inertia, 1.0e6, "kg m^2")
      .in_range("link_inertia", link_inertia, 0.0, 1.0e6, "kg m^2")
      .in_range("human_inertia", human_inertia, 0.0, 1.0e6, "kg m^2")
      .require(link_inertia + human_inertia > 0.0, "human_inertia",
               "link_inertia + human_inertia must be positive")
      .in_range("proportional_gain", proportional_gain, -1.0e9, 1.0e9)
      .in_range("derivative_gain", derivative_gain, -1.0e9, 1.0e9, "s");
  return v.error();
}

std::optional<std::string> SampledLoopSettings::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.positive("control_rate", control_rate, 1.0e9, "Hz")
      .in_range_int("delay_samples", delay_samples, 0, 10000);
  return v.error();
}

std::optional<std::string> PdMarginSweepSettings::validate(const std::string& prefix) const {
  // The model's ranges are its declared ones (those of the plant it believes in). Its torque
  // constant, unused here, is checked too: a NominalModel is valid or not as a whole.
  if (auto error = model.validate(prefix + ".model")) return error;
  Validator v(prefix);
  if (!std::isnan(sm_lambda)) v.positive("sm_lambda", sm_lambda, 1.0e9, "rad/s");
  if (!std::isnan(lambda1)) v.positive("lambda1", lambda1, 1.0e9, "rad/s");
  // A logarithmic grid, so the smallest inertia must be positive; the largest is the human's.
  const double human_max = HumanParameters::kInertia.hi;
  v.positive("min_human_inertia", min_human_inertia, human_max, "kg m^2")
      .positive("max_human_inertia", max_human_inertia, human_max, "kg m^2")
      .require(max_human_inertia >= min_human_inertia, "max_human_inertia",
               "must not be below min_human_inertia")
      .in_range_int("points", static_cast<long long>(points), 1, 100000);
  if (!v.ok()) return v.error();
  return sampling.validate(prefix + ".sampling");
}

PdLoop sm_equivalent_loop(const NominalModel& model, double human_inertia, double lambda) {
  PdLoop loop;
  loop.spring_stiffness = model.spring_stiffness;
  loop.motor_inertia = model.motor_inertia;
  loop.link_inertia = model.link_inertia;
  loop.human_inertia = human_inertia;
  loop.proportional_gain = -1.0;
  loop.derivative_gain = model.motor_inertia * lambda / model.spring_stiffness;
  return loop;
}

PdLoop ism_equivalent_loop(const NominalModel& model, double human_inertia, double lambda1,
                           double lambda2) {
  PdLoop loop;
  loop.spring_stiffness = model.spring_stiffness;
  loop.motor_inertia = model.motor_inertia;
  loop.link_inertia = model.link_inertia;
  loop.human_inertia = human_inertia;
  loop.proportional_gain = model.motor_inertia * lambda2 / model.spring_stiffness - 1.0;
  // lambda2 = k/Jm computed in floating point leaves k_p at rounding level: that is the
  // Appendix A design, k_p = 0 exactly, whose classical gain margin is infinite.
  if (std::abs(loop.proportional_gain) < 1.0e-12) loop.proportional_gain = 0.0;
  loop.derivative_gain = model.motor_inertia * lambda1 / model.spring_stiffness;
  return loop;
}

TransferFunction closed_loop_transfer(const PdLoop& loop) {
  require_valid(loop);
  const double kp = loop.proportional_gain;
  const double kd = loop.derivative_gain;
  return {Polynomial{{kd, kp}}, Polynomial{{loop.motor_inertia / loop.spring_stiffness, kd,
                                            kp + loop.load_coefficient()}}};
}

TransferFunction loop_transfer(const PdLoop& loop) {
  require_valid(loop);
  return {Polynomial{{loop.derivative_gain, loop.proportional_gain}},
          Polynomial{{loop.motor_inertia / loop.spring_stiffness, 0.0, loop.load_coefficient()}}};
}

std::vector<std::complex<double>> closed_loop_poles(const PdLoop& loop) {
  return poles(closed_loop_transfer(loop));
}

bool continuous_stable(const PdLoop& loop) {
  require_valid(loop);
  return loop.proportional_gain > -loop.load_coefficient() && loop.derivative_gain > 0.0;
}

double paper_gain_margin(const PdLoop& loop) {
  require_valid(loop);
  return loop.proportional_gain + loop.load_coefficient();
}

double classical_gain_margin(const PdLoop& loop) {
  require_valid(loop);
  // Loop gain K L: characteristic polynomial (Jm/k) s^2 + K k_d s + K k_p + c0.
  if (loop.derivative_gain <= 0.0) return 0.0;
  if (loop.proportional_gain >= 0.0) return kInf;
  return loop.load_coefficient() / -loop.proportional_gain;
}

CrossoverAnalysis crossover_analysis(const PdLoop& loop) {
  const TransferFunction l = loop_transfer(loop);
  const double q = loop.spring_stiffness / loop.motor_inertia;
  const double c0 = loop.load_coefficient();
  const double kp = loop.proportional_gain;
  const double kd = loop.derivative_gain;
  // |L(j w)| = 1  <=>  w^4 - (2 c0 q + kd^2 q^2) w^2 + (c0^2 - kp^2) q^2 = 0.
  const double b = 2.0 * c0 * q + kd * kd * q * q;
  const double c = (c0 * c0 - kp * kp) * q * q;
  const double discriminant = b * b - 4.0 * c;
  std::vector<double> omega_squared;
  if (discriminant >= 0.0) {
    const double larger = 0.5 * (b + std::sqrt(discriminant));  // b > 0: no cancellation
    if (larger > 0.0) {
      omega_squared.push_back(larger);
      const double smaller = c / larger;
      if (smaller > 0.0 && smaller != larger) omega_squared.push_back(smaller);
    }
  }
  std::sort(omega_squared.begin(), omega_squared.end());

  CrossoverAnalysis analysis;
  const bool stable = continuous_stable(loop);
  for (double w2 : omega_squared) {
    GainCrossover crossover;
    crossover.omega = std::sqrt(w2);
    const double phase = std::arg(evaluate(l, {0.0, crossover.omega}));
    // A delay tau adds -w tau to the phase: the loop meets -1 at this w when w tau equals the
    // phase margin taken in [0, 2 pi).
    double lag = std::fmod(phase + kPi, 2.0 * kPi);
    if (lag < 0.0) lag += 2.0 * kPi;
    crossover.phase_margin = lag;
    crossover.delay = lag / crossover.omega;
    analysis.crossovers.push_back(crossover);
    if (stable) analysis.delay_margin = std::min(analysis.delay_margin, crossover.delay);
  }
  if (!stable) analysis.delay_margin = 0.0;
  return analysis;
}

DenseMatrix sampled_state_matrix(const PdLoop& loop, const SampledLoopSettings& settings) {
  require_valid(loop);
  require_valid(settings);
  const double period = 1.0 / settings.control_rate;
  const double q = loop.spring_stiffness / loop.motor_inertia;

  // Eq. (16) with x = [tau_s, tau_s']: x' = [[0, 1], [-c0 k/Jm, 0]] x + [0, k/Jm] tau_m.
  StateSpace plant;
  plant.a = DenseMatrix{2, 2, {0.0, 1.0, -loop.load_coefficient() * q, 0.0}};
  plant.b = {0.0, q};
  plant.c = {1.0, 0.0};
  const DiscreteStateSpace d = discretize_zoh(plant, period);

  const bool backward = settings.derivative == DerivativeKind::kBackwardDifference;
  const auto delay = static_cast<std::size_t>(settings.delay_samples);
  const std::size_t previous = 2;                   // tau_s[n-1], backward difference only
  const std::size_t first_slot = backward ? 3 : 2;  // u[n-1], ..., u[n-N]
  const std::size_t n = first_slot + delay;

  // u[n] = g1 tau_s[n] + g2 tau_s'[n] + gp tau_s[n-1]  (tau_d = 0, e = -tau_s).
  const double kp = loop.proportional_gain;
  const double kd = loop.derivative_gain;
  const double g1 = backward ? -(kp + kd / period) : -kp;
  const double g2 = backward ? 0.0 : -kd;
  const double gp = backward ? kd / period : 0.0;

  DenseMatrix m = DenseMatrix::zeros(n, n);
  for (std::size_t r = 0; r < 2; ++r) {
    for (std::size_t c = 0; c < 2; ++c) m(r, c) = d.a(r, c);
    if (delay == 0) {
      m(r, 0) += d.b[r] * g1;
      m(r, 1) += d.b[r] * g2;
      if (backward) m(r, previous) += d.b[r] * gp;
    } else {
      m(r, first_slot + delay - 1) += d.b[r];  // the command computed N periods ago
    }
  }
  if (backward) m(previous, 0) = 1.0;
  if (delay > 0) {
    m(first_slot, 0) = g1;
    m(first_slot, 1) = g2;
    if (backward) m(first_slot, previous) = gp;
    for (std::size_t j = 1; j < delay; ++j) m(first_slot + j, first_slot + j - 1) = 1.0;
  }
  return m;
}

SampledStability sampled_stability(const PdLoop& loop, const SampledLoopSettings& settings) {
  SampledStability result;
  result.spectral_radius = spectral_radius(sampled_state_matrix(loop, settings));
  result.stable = result.spectral_radius < 1.0;
  result.decay_rate = std::log(result.spectral_radius) * settings.control_rate;
  return result;
}

double sampled_gain_margin(const PdLoop& loop, const SampledLoopSettings& settings) {
  constexpr double kRatio = 1.1;
  constexpr double kHighest = 1.0e6;
  constexpr double kLowest = 1.0e-6;
  const auto stable_at = [&](double factor) {
    return sampled_stability(scaled(loop, factor), settings).stable;
  };
  double stable_factor = 1.0;
  double unstable_factor = 1.0;
  if (stable_at(1.0)) {
    unstable_factor = kRatio;
    while (stable_at(unstable_factor)) {
      stable_factor = unstable_factor;
      unstable_factor *= kRatio;
      if (unstable_factor > kHighest) return kInf;
    }
  } else {
    stable_factor = 1.0 / kRatio;
    while (!stable_at(stable_factor)) {
      unstable_factor = stable_factor;
      stable_factor /= kRatio;
      if (stable_factor < kLowest) return 0.0;
    }
  }
  while (std::abs(unstable_factor / stable_factor - 1.0) > 1.0e-9) {
    const double middle = std::sqrt(stable_factor * unstable_factor);
    (stable_at(middle) ? stable_factor : unstable_factor) = middle;
  }
  return std::sqrt(stable_factor * unstable_factor);
}

PdLoopMargins pd_loop_margins(const PdLoop& loop, const SampledLoopSettings& settings) {
  PdLoopMargins m;
  m.loop = loop;
  m.continuous_stable = continuous_stable(loop);
  m.paper_gain_margin = paper_gain_margin(loop);
  m.classical_gain_margin = classical_gain_margin(loop);
  m.dominant_pole_real = -kInf;
  for (const auto& p : closed_loop_poles(loop)) {
    m.dominant_pole_real = std::max(m.dominant_pole_real, p.real());
  }
  m.delay_margin = crossover_analysis(loop).delay_margin;
  m.sampled = sampled_stability(loop, settings);
  m.sampled_gain_margin = sampled_gain_margin(loop, settings);
  return m;
}

std::vector<PdMarginPoint> pd_margin_sweep(const PdMarginSweepSettings& settings) {
  if (auto error = settings.validate()) throw ConfigError(*error);
  const NominalModel& model = settings.model;
  const double natural = std::sqrt(model.spring_stiffness / model.motor_inertia);
  const double lambda1 = std::isnan(settings.lambda1) ? 2.0 * natural : settings.lambda1;
  const double sm_lambda = std::isnan(settings.sm_lambda) ? lambda1 : settings.sm_lambda;
  const double lambda2 = model.spring_stiffness / model.motor_inertia;  // k_p = 0

  const std::vector<double> grid =
      settings.points == 1
          ? std::vector<double>{settings.min_human_inertia}
          : log_grid(settings.min_human_inertia, settings.max_human_inertia, settings.points);
  std::vector<PdMarginPoint> sweep;
  sweep.reserve(grid.size());
  for (double human_inertia : grid) {
    PdMarginPoint point;
    point.human_inertia = human_inertia;
    point.sm =
        pd_loop_margins(sm_equivalent_loop(model, human_inertia, sm_lambda), settings.sampling);
    point.ism = pd_loop_margins(ism_equivalent_loop(model, human_inertia, lambda1, lambda2),
                                settings.sampling);
    sweep.push_back(point);
  }
  return sweep;
}

}  // namespace seaforce
