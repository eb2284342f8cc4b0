// Example 03: tracking error against the stiffness of the human holding the link, on the
// measurement chain of the hold-and-release run. The human is a pure spring K (no damping, no
// added inertia) on the wood frame, K from 0 to 100 Nm/rad: the hardest load, since nothing damps
// the spring-frame resonance sqrt(K / J_W) / 2 pi (5.5 Hz for K = 0.3 Nm/rad, near the 4 Hz task).
// ISM is in a true sliding regime, e'' + lambda1 e' + lambda2 e = 0 whatever the load: its error
// stays small and nearly the same for every K. ILA lets the residual disturbance through its
// boundary layer (w / eta = 1 / (s + alpha), Eq. (25) with k_r = 0), so it is invariant only where
// the filtered acceleration estimate follows the link; like the passive PID and PD, it degrades at
// the resonance. The last column is the spread max/min over K.
//
//   build/examples/03_human_stiffness_sweep [configs-dir]

#include <algorithm>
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
  const double stiffness[] = {0.0, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0};  // [Nm/rad]
  const TimeWindow window{0.5, 2.0};  // whole 4 Hz periods after the start [s]
  try {
    const std::vector<std::string> overrides = {"human.schedule=held", "human.damping=0.0",
                                                "human.inertia=0.0", "sim.duration=2.0"};
    const Scenario base = load_scenario(configs / "sine_hold_release.yaml", overrides);
    std::printf("per-period RMS error [1e-3 Nm] over %g-%g s, human stiffness K [Nm/rad]:\n",
                window.begin, window.end);
    std::printf("%-5s", "law");
    for (const double k : stiffness) std::printf("%8g", k);
    std::printf("%9s\n", "max/min");
    for (const char* name : {"ism", "ila", "pid", "pd"}) {
      std::vector<double> row;
      for (const double k : stiffness) {
        Scenario s = base;
        s.controller.set_kind(*parse_controller_kind(name));
        s.human.stiffness = k;
        const SimulationResult r = simulate(s);
        row.push_back(periodic_error_statistics(r.trace.column("t"), r.trace.column("tau_d"),
                                                r.trace.column("tau_s"), s.reference.frequency,
                                                window)
                          .rms_mean);
      }
      std::string law = name;
      for (char& c : law) c = static_cast<char>(c - 'a' + 'A');
      std::printf("%-5s", law.c_str());
      for (const double rms : row) std::printf("%8.2f", 1e3 * rms);
      const auto [lo, hi] = std::minmax_element(row.begin(), row.end());
      std::printf("%9.2f\n", *hi / *lo);
    }
  } catch (const ConfigError& error) {
    std::fprintf(stderr, "configuration error: %s\n", error.what());
    return 1;
  }
  return 0;
}
