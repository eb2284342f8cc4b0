#include "seaforce/sim/analytic_limits.hpp"

#include "seaforce/analysis/boundary_dynamics.hpp"
#include "seaforce/analysis/pd_loop.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/controller_registry.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {
namespace {

struct EquivalentPd {
  double k_p = 0.0;
  double k_d = 0.0;
};

// The PD of the sliding-mode laws' equivalent control, as each law reports it (PID, PD and the
// adaptive law are not screened: their gains are the tuned quantities themselves, or vary).
std::optional<EquivalentPd> equivalent_pd(const Scenario& s) {
  if (!outputs_sliding_variable(s.controller.kind())) return std::nullopt;
  const AnyController controller = make_controller(s.controller, s.sim.control_period());
  const EquivalentPdGains gains = std::visit(
      [](const auto& law) noexcept { return law.equivalent_pd_gains(); }, controller.law());
  if (!gains.defined) return std::nullopt;
  return EquivalentPd{gains.k_p, gains.k_d};
}

std::optional<std::string> margin_rejection(const Scenario& s, const EquivalentPd& pd,
                                            const char* label, double human_inertia) {
  const NominalModel& n = s.controller.nominal();
  const double scale = (s.plant.torque_constant / n.torque_constant) *
                       (n.spring_stiffness / s.plant.spring_stiffness);
  PdLoop loop;
  loop.spring_stiffness = s.plant.spring_stiffness;
  loop.motor_inertia = s.plant.motor_inertia;
  loop.link_inertia = s.plant.link_inertia;
  loop.human_inertia = human_inertia;
  loop.proportional_gain = scale * pd.k_p;
  loop.derivative_gain = scale * pd.k_d;
  const std::string where = std::string(label) + " human (J_h = " + format_number(human_inertia) +
                            " kg m^2): k_p = " + format_number(loop.proportional_gain) +
                            ", k_d = " + format_number(loop.derivative_gain) + " s";
  if (!continuous_stable(loop)) {
    return "Eq. (17) margin: the continuous loop is unstable with the " + where +
           " (needs k_p > -c0 = " + format_number(-loop.load_coefficient()) + " and k_d > 0)";
  }
  const SampledLoopSettings sampling{s.sim.control_rate, s.sensors.actuation_delay_samples,
                                     DerivativeKind::kBackwardDifference};
  const SampledStability sampled = sampled_stability(loop, sampling);
  if (!sampled.stable) {
    return "Eq. (17) margin: the sampled loop is unstable with the " + where +
           " (spectral radius " + format_number(sampled.spectral_radius) + " at " +
           format_number(sampling.control_rate) + " Hz)";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> analytic_rejection(const Scenario& s) {
  if (const std::optional<EquivalentPd> pd = equivalent_pd(s)) {
    if (s.human.schedule != HumanSchedule::kFree) {
      if (auto why = margin_rejection(s, *pd, "held", s.human.inertia)) return why;
    }
    if (s.human.schedule != HumanSchedule::kHeld) {
      if (auto why = margin_rejection(s, *pd, "released", s.human.released_inertia)) return why;
    }
  }
  if (s.controller.kind() == ControllerKind::kIlar) {
    const BoundaryDynamics d = boundary_dynamics_from(s.controller);
    if (!boundary_stable(d)) {
      const ResonatorGainBound bound = resonator_gain_bound(d);
      return "ILAR k_r bound (Eq. (25)): k_r = " + format_number(d.resonator_gain) +
             " s/Nm is outside (" + format_number(bound.lower) + ", " + format_number(bound.upper) +
             ") s/Nm for psi = " + format_number(d.resonator_damping) +
             ", Phi = " + format_number(d.boundary_layer) +
             " Nm/s, g = " + format_number(d.switching_gain) + " Nm";
    }
  }
  return std::nullopt;
}

}  // namespace seaforce
