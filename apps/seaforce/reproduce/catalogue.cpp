#include "reproduce/catalogue.hpp"

#include "reproduce/experiments/experiments.hpp"

namespace seaforce::reproduce {

Catalogue catalogue() {
  using enum HoldReleaseClaim;
  Catalogue c;
  auto add = [&c](std::unique_ptr<Experiment> e) { c.experiments.push_back(std::move(e)); };
  // Figs. 4-9 with the captions' release times.
  add(hold_release_experiment(sliding_mode_figure("fig4", "sm", "SM", 1.1, 3.0)));
  add(hold_release_experiment(sliding_mode_figure("fig5", "ism", "ISM", 1.1, 3.0)));
  add(hold_release_experiment(sliding_mode_figure("fig6", "ila", "ILA", 1.4, 3.0)));
  add(hold_release_experiment(sliding_mode_figure("fig7", "ilar", "ILAR", 1.4, 3.0)));
  add(hold_release_experiment(
      sliding_mode_figure("fig8", "ilar", "ILAR (long run)", 3.2, 6.0, kResonatorBuildUp)));
  add(hold_release_experiment(sliding_mode_figure("fig9", "stw", "STW", 1.4, 3.0)));
  add(step_experiment());
  add(zero_gain_experiment());
  add(hold_release_experiment(
      passive_figure("fig11", "pid", "PID", "passive_pid.yaml", 3.5, kPidReleaseWorse)));
  add(hold_release_experiment(
      passive_figure("fig12", "pd", "PD", "passive_pd.yaml", 3.0, kPdHeldOvershoot)));
  add(table4_experiment());
  add(impact_experiment());
  // The sweep before the Bode analysis, which draws the sweep's best cell.
  add(sweep_experiment());
  add(margins_experiment());
  add(bode_experiment());
  c.comparisons.push_back(sine_comparison());
  return c;
}

}  // namespace seaforce::reproduce
