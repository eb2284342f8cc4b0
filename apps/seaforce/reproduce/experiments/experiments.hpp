#pragma once
/// The experiments of `seaforce reproduce`, one per file of this folder; catalogue.cpp puts them
/// in report order.

#include <memory>
#include <string>

#include "reproduce/experiment.hpp"

namespace seaforce::reproduce {

/// The claim a hold-and-release figure judges on its own (the others are in sine_comparison).
enum class HoldReleaseClaim {
  kNone,
  kResonatorBuildUp,  ///< Fig. 8: the resonator needs time to acquire the oscillating energy
  kPidReleaseWorse,   ///< Fig. 11: the passive PID's errors increase when the load is released
  kPdHeldOvershoot,   ///< Fig. 12: the passive PD is accurate when free, overshoots when held
};

/// What a hold-and-release figure (Figs. 4-9, 11, 12) runs.
struct HoldReleaseFigure {
  std::string id;            ///< "fig4"
  std::string paper_figure;  ///< "Fig. 4"
  std::string title;         ///< the progress line's
  RunSpec run;
  bool passive = false;  ///< its own error scale, as the paper zooms out for Fig. 11
  HoldReleaseClaim claim = HoldReleaseClaim::kNone;
};

/// Figs. 4-9: configs/sine_hold_release.yaml with `kind` released at release_time [s].
[[nodiscard]] HoldReleaseFigure sliding_mode_figure(
    const std::string& id, const std::string& kind, const std::string& label, double release_time,
    double duration, HoldReleaseClaim claim = HoldReleaseClaim::kNone);
/// Figs. 11, 12: a passive controller's own scenario file, released at release_time [s] (the
/// file's, quoted in the title).
[[nodiscard]] HoldReleaseFigure passive_figure(const std::string& id, const std::string& kind,
                                               const std::string& label, const std::string& config,
                                               double release_time, HoldReleaseClaim claim);

[[nodiscard]] std::unique_ptr<Experiment> hold_release_experiment(HoldReleaseFigure figure);
[[nodiscard]] std::unique_ptr<Experiment> step_experiment();       ///< Fig. 10
[[nodiscard]] std::unique_ptr<Experiment> zero_gain_experiment();  ///< switching gain 0
[[nodiscard]] std::unique_ptr<Experiment> table4_experiment();     ///< Table 4 and Fig. 13
[[nodiscard]] std::unique_ptr<Experiment> impact_experiment();     ///< Fig. 14
[[nodiscard]] std::unique_ptr<Experiment> sweep_experiment();      ///< ILAR psi x k_r
[[nodiscard]] std::unique_ptr<Experiment> margins_experiment();    ///< Eq. (17)
[[nodiscard]] std::unique_ptr<Experiment> bode_experiment();       ///< Eq. (25)

/// The claims that compare Figs. 4-9, 11 and 12, and the shared error scale of Figs. 4-9.
[[nodiscard]] std::unique_ptr<Comparison> sine_comparison();

}  // namespace seaforce::reproduce
