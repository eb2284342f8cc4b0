// Example 02: every controller on the hold-and-release run of Figs. 4-9 (4 Hz, 0.2 Nm sine; the
// wood frame held by hand, then released). Prints the RMS tracking error of each reference
// period, held and released, in 1e-3 Nm. The adaptive controller (AD) tracks its reference model
// (26) by design, so its error is taken against tau_r (marked *).
//
//   build/examples/02_hold_release_comparison [configs-dir]

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace {

std::string per_period(const seaforce::PeriodicErrorStatistics& stats) {
  std::string text;
  char number[32];
  for (const double rms : stats.rms) {
    std::snprintf(number, sizeof number, "%s%.1f", text.empty() ? "" : " ", 1e3 * rms);
    text += number;
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace seaforce;
  const std::filesystem::path configs = argc > 1 ? argv[1] : SEAFORCE_EXAMPLES_CONFIG_DIR;
  try {
    const Scenario base = load_scenario(configs / "sine_hold_release.yaml");
    // Whole reference periods before the release (after the first) and after it [s].
    const double period = 1.0 / base.reference.frequency;
    const double release = base.human.release_time;
    const TimeWindow held{period, period * std::floor(release / period)};
    const TimeWindow released{period * std::ceil(release / period), base.sim.duration};
    std::printf(
        "%s: release at %g s; per-period RMS error [1e-3 Nm], held %g-%g s | released "
        "%g-%g s\n",
        base.name.c_str(), release, held.begin, held.end, released.begin, released.end);
    std::printf("%-9s%13s%13s   per period\n", "law", "held", "released");
    for (const char* name : {"sm", "ism", "ila", "ilar", "stw", "pid", "pd", "adaptive"}) {
      Scenario s = base;
      s.controller.set_kind(*parse_controller_kind(name));
      const SimulationResult r = simulate(s);
      // AD's error is e = tau_s - tau_r (Appendix B), the others' e = tau_s - tau_d.
      const bool adaptive = s.controller.kind() == ControllerKind::kAdaptive;
      const auto target = r.trace.column(adaptive ? "tau_r" : "tau_d");
      const auto t = r.trace.column("t");
      const auto tau_s = r.trace.column("tau_s");
      const double f = s.reference.frequency;
      const PeriodicErrorStatistics before = periodic_error_statistics(t, target, tau_s, f, held);
      const PeriodicErrorStatistics after =
          periodic_error_statistics(t, target, tau_s, f, released);
      std::string label = name;
      for (char& c : label) c = static_cast<char>(c - 'a' + 'A');
      if (adaptive) label += "*";
      std::printf("%-9s%7.1f +-%4.1f%7.1f +-%4.1f   %s | %s\n", label.c_str(),
                  1e3 * before.rms_mean, 1e3 * before.rms_std, 1e3 * after.rms_mean,
                  1e3 * after.rms_std, per_period(before).c_str(), per_period(after).c_str());
    }
  } catch (const ConfigError& error) {
    std::fprintf(stderr, "configuration error: %s\n", error.what());
    return 1;
  }
  return 0;
}
