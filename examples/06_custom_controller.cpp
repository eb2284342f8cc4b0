// Example 06: a law added through the registry (docs/extending.md), the disturbance observer
// (kind "dob"), used from C++ in both ways a law can be: as its own class driving the simulated
// actuator, and as a scenario's controller.kind like every other kind. On the held 4 Hz sine of
// configs/sine_held.yaml the motor's Coulomb friction is the disturbance: the observer removes
// most of the error that the same PD without it (observer_bandwidth = 0) leaves, and that the
// paper's passive PD leaves too.
//
//   build/examples/06_custom_controller [configs-dir]

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/disturbance_observer_controller.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sim/reference.hpp"
#include "seaforce/sim/simulated_sea.hpp"
#include "seaforce/sim/trace.hpp"

namespace {

/// The mean of the per-period RMS errors tau_s - tau_d over whole periods after the first [Nm].
double held_rms(const seaforce::Scenario& s, const seaforce::Trace& trace) {
  const double period = 1.0 / s.reference.frequency;
  const seaforce::PeriodicErrorStatistics stats = seaforce::periodic_error_statistics(
      trace.column("t"), trace.column("tau_d"), trace.column("tau_s"), s.reference.frequency,
      {period, s.sim.duration});
  return stats.rms_mean;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace seaforce;
  const std::filesystem::path configs = argc > 1 ? argv[1] : SEAFORCE_EXAMPLES_CONFIG_DIR;
  try {
    const std::vector<std::string> short_run = {"sim.duration=3"};
    const Scenario base = load_scenario(configs / "sine_held.yaml", short_run);

    // The law as a class: its default gains, the plant as the nominal model, then run against
    // the simulated actuator by hand.
    DisturbanceObserverController::Parameters p;
    p.nominal = NominalModel::from(base.plant);
    DisturbanceObserverController dob(p, base.sim.control_period());
    std::printf("DisturbanceObserverController: P = %g, D = %g s, Q-filter at %g Hz\n", p.p_gain,
                p.d_gain, p.observer_bandwidth);
    SimulatedSea sea(base);
    const ReferenceGenerator reference(base.reference, base.sim.duration);
    Trace trace(base.sim);
    run_closed_loop(sea, dob, reference, trace);
    std::printf("  by hand on %s: held RMS error %.2f mNm, final d-hat %.4f Nm\n",
                base.name.c_str(), 1e3 * held_rms(base, trace), dob.state().disturbance);

    // The same law as a scenario's controller.kind, against the PD it contains and the paper's PD.
    std::printf("%-28s %22s %22s\n", "controller", "RMS error [mNm]", "RMS, no friction");
    const std::vector<std::pair<const char*, std::vector<std::string>>> runs = {
        {"dob", {"controller.kind=dob"}},
        {"dob, observer_bandwidth=0", {"controller.kind=dob", "controller.observer_bandwidth=0"}},
        {"pd", {"controller.kind=pd"}}};
    for (const auto& [label, overrides] : runs) {
      double rms[2];
      for (int frictionless = 0; frictionless < 2; ++frictionless) {
        std::vector<std::string> settings = short_run;
        settings.insert(settings.end(), overrides.begin(), overrides.end());
        if (frictionless == 1) settings.emplace_back("plant.motor_friction=0");
        const Scenario s = load_scenario(configs / "sine_held.yaml", settings);
        rms[frictionless] = held_rms(s, simulate(s).trace);
      }
      std::printf("%-28s %22.2f %22.2f\n", label, 1e3 * rms[0], 1e3 * rms[1]);
    }
  } catch (const ConfigError& error) {
    std::fprintf(stderr, "configuration error: %s\n", error.what());
    return 1;
  }
  return 0;
}
