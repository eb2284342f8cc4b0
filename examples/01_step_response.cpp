// Example 01: torque steps with the frame held (Fig. 10). SM has a reaching phase whose length
// grows with the step; ISM and ILA start on their integral surface (Eq. (20)), so their response
// has the same shape, and the same reaching time, whatever the amplitude.
//
//   build/examples/01_step_response [configs-dir]

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/sim/closed_loop.hpp"

int main(int argc, char** argv) {
  using namespace seaforce;
  const std::filesystem::path configs = argc > 1 ? argv[1] : SEAFORCE_EXAMPLES_CONFIG_DIR;
  try {
    std::printf("%-4s %9s %14s %10s %14s\n", "law", "step [Nm]", "reaching [ms]", "rise [ms]",
                "overshoot [%]");
    for (const char* kind : {"sm", "ism", "ila"}) {
      for (const double amplitude : {0.5, 1.0}) {
        const std::vector<std::string> overrides = {
            std::string("controller.kind=") + kind,
            "reference.amplitude=" + std::to_string(amplitude)};
        const Scenario s = load_scenario(configs / "step.yaml", overrides);
        const SimulationResult r = simulate(s);
        StepMetricsSettings settings;
        settings.step_time = s.reference.start_time;
        const StepMetrics m = step_metrics(r.trace.column("t"), r.trace.column("tau_d"),
                                           r.trace.column("tau_s"), settings);
        std::string law = kind;
        for (char& c : law) c = static_cast<char>(c - 'a' + 'A');
        std::printf("%-4s %9.1f %14.1f %10.1f %14.2f\n", law.c_str(), amplitude,
                    1e3 * m.reaching_time, 1e3 * m.rise_time, 100.0 * m.overshoot);
      }
    }
  } catch (const ConfigError& error) {
    std::fprintf(stderr, "configuration error: %s\n", error.what());
    return 1;
  }
  return 0;
}
