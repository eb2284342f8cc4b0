// Built with `pkg-config --cflags --libs seaforce` alone: loads the YAML scenario (argv[1]),
// simulates it and checks that the run has its 1500 periods and a finite tracking error.
#include <cmath>
#include <cstdio>
#include <seaforce/analysis/metrics.hpp>
#include <seaforce/config/scenario_yaml.hpp>
#include <seaforce/sim/closed_loop.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const seaforce::SimulationResult r = seaforce::simulate(seaforce::load_scenario(argv[1]));
  const seaforce::ErrorSummary e = seaforce::error_summary(
      r.trace.column("t"), r.trace.column("tau_d"), r.trace.column("tau_s"));
  std::printf("pkg-config consumer: %zu periods, RMS error %.5f Nm\n", r.trace.size(), e.rms);
  return r.trace.size() == 1500 && std::isfinite(e.rms) ? 0 : 1;
}
