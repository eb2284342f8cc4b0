// Example 04, the C++ twin of 04_python_controller.py: the same PD force controller, written as
// a class that satisfies the Controller concept, so that the simulator's loop (and the real-time
// runner, and the benchmarks) take it without virtual calls:
//
//   tau_m = tau_d + P (tau_d - tau_s) + D (tau_d' - tau_s'),
//
// tau_s and tau_s' measured through the nominal stiffness from the encoders and the velocity
// estimates. It prints the same figures as the Python version.
//
//   build/examples/04_python_controller [configs-dir]

#include <cstdio>
#include <filesystem>
#include <span>
#include <vector>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/controller.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace {

using namespace seaforce;

/// PD on the spring-torque error with the reference fed forward (see the file comment).
class PdController {
 public:
  struct Parameters {
    double nominal_stiffness = 1.040;  ///< k used to measure tau_s [Nm/rad]
    double p_gain = 10.0;              ///< P [-]
    double d_gain = 0.13;              ///< D [s]
    double torque_limit = 2.0;         ///< |tau_m| <= torque_limit [Nm]
  };
  struct State {
    double last_command = 0.0;  ///< [Nm]
  };

  /// Not real-time: validates (ConfigError naming the field).
  void configure(const Parameters& parameters, double dt) {
    Validator("pd")
        .positive("nominal_stiffness", parameters.nominal_stiffness, 1e6, "Nm/rad")
        .in_range("p_gain", parameters.p_gain, 0.0, 1e3)
        .in_range("d_gain", parameters.d_gain, 0.0, 10.0, "s")
        .positive("torque_limit", parameters.torque_limit, 1e3, "Nm")
        .positive("dt", dt, 1.0, "s")
        .throw_if_invalid();
    parameters_ = parameters;
  }
  void reset() noexcept { state_ = {}; }
  /// Real-time safe: no allocation, no exception; finite |tau_m| <= torque_limit.
  [[nodiscard]] ControllerOutput update(const ControllerInput& in) noexcept {
    ControllerOutput out;
    if (!input_is_finite(in)) {
      out.status.set(kStatusInvalidInput);
      return out;
    }
    const MeasuredSpringTorque m = measure_spring_torque(in, parameters_.nominal_stiffness);
    const double raw = in.tau_d + parameters_.p_gain * (in.tau_d - m.tau_s) +
                       parameters_.d_gain * (in.tau_d_dot - m.tau_s_dot);
    out.tau_m = finalize_torque(raw, parameters_.torque_limit, out.status);
    state_.last_command = out.tau_m;
    return out;
  }
  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] const Parameters& parameters() const noexcept { return parameters_; }

 private:
  Parameters parameters_;
  State state_;
};
static_assert(Controller<PdController>);

double mean(std::span<const double> x) {
  double sum = 0.0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path configs = argc > 1 ? argv[1] : SEAFORCE_EXAMPLES_CONFIG_DIR;
  try {
    const Scenario s = load_scenario(configs / "step.yaml");
    PdController pd;
    PdController::Parameters parameters;
    parameters.nominal_stiffness = s.controller.nominal().spring_stiffness;
    pd.configure(parameters, s.sim.control_period());

    SimulatedSea sea(s);
    const ReferenceGenerator reference(s.reference, s.sim.duration);
    Trace trace(s.sim);
    sea.reset();
    pd.reset();
    run_closed_loop(sea, pd, reference, trace);

    const auto t = trace.column("t");
    const auto tau_d = trace.column("tau_d");
    const auto tau_s = trace.column("tau_s");
    StepMetricsSettings settings;
    settings.step_time = s.reference.start_time;
    const StepMetrics m = step_metrics(t, tau_d, tau_s, settings);
    // Mean error over the last 0.1 s of the run.
    const std::vector<double> e = tracking_error(tau_d, tau_s);
    std::size_t first = 0;
    while (first < t.size() && t[first] < s.sim.duration - 0.1) ++first;
    const double steady = mean(std::span<const double>(e).subspan(first));

    std::printf("C++ PD (P = %g, D = %g s) on '%s': %g Nm step at %g s\n", parameters.p_gain,
                parameters.d_gain, s.name.c_str(), s.reference.amplitude, s.reference.start_time);
    std::printf("  reaching time (5 %% band) %.1f ms, rise time %.1f ms, overshoot %.2f %%\n",
                1e3 * m.reaching_time, 1e3 * m.rise_time, 100.0 * m.overshoot);
    std::printf(
        "  steady error over the last 0.1 s %.2fe-3 Nm (friction bound F_c / (1 + P) = "
        "%.2fe-3 Nm)\n",
        1e3 * steady, 1e3 * s.plant.motor_friction / (1.0 + parameters.p_gain));
    std::printf("  run by run_closed_loop: %zu periods, no virtual calls\n", trace.size());
  } catch (const ConfigError& error) {
    std::fprintf(stderr, "configuration error: %s\n", error.what());
    return 1;
  }
  return 0;
}
