#pragma once
/// The measures of the paper's Section 5 experiments on one simulated run, as `seaforce
/// reproduce` reports them and the calibration (calibration/calibrator.hpp) fits them: Table 4's
/// per-period statistics after a settling time, with the adaptive controller's error taken
/// against its reference model, and Fig. 10's surface reaching time.
///
///   const SimulationResult r = simulate(scenario);
///   const RunMetrics m = settled_run_metrics(r.scenario, r.trace, 1.0);
///   m.periodic.rms_mean;                                   // Table 4's RMS [Nm]
///   surface_reaching_time(r.trace, scenario.reference.start_time,
///                         surface_reaching_band(scenario));   // Fig. 10 [s]

#include <cstddef>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce {

/// The column the tracking error is measured against: "tau_r" for the adaptive controller, which
/// tracks its reference model (26) (Appendix B: e = tau_s - tau_r), "tau_d" for every other law.
[[nodiscard]] const char* error_reference_column(const Scenario& scenario) noexcept;

/// The signals of a trace as analysis/metrics.hpp takes them, tau_d being the reference column.
[[nodiscard]] RunSignals error_signals(const Trace& trace, const Scenario& scenario);

/// summarize_run() over [settle_time, end) of the trace (divergence over the whole run, with the
/// controller's torque limit); the periodic statistics only for a sine reference, over its whole
/// periods from settle_time on.
[[nodiscard]] RunMetrics settled_run_metrics(const Scenario& scenario, const Trace& trace,
                                             double settle_time);

/// Whole reference periods per Table 4 cell: the paper's 120 (30 s at 4 Hz), and the shorter
/// count of `reproduce --quick` and `calibrate --quick`.
inline constexpr std::size_t kTable4Periods = 120;
inline constexpr std::size_t kTable4QuickPeriods = 12;

/// The share of the boundary layer Phi within which |w| counts as on the surface [-].
inline constexpr double kSurfaceBandFraction = 0.05;

/// kSurfaceBandFraction times the boundary layer of the scenario's law, or, for a law without one
/// (SM, ISM, STW, ...), of the ILA law the same controller settings would give [Nm/s]: Fig. 10
/// measures SM, ISM and ILA with one band.
[[nodiscard]] double surface_reaching_band(const Scenario& scenario);

/// The first time after step_time at which |w| <= band, the end of the reaching phase [s after
/// the step]; NaN when w is undefined, not finite before it gets there, or never gets there.
[[nodiscard]] double surface_reaching_time(const Trace& trace, double step_time, double band);

}  // namespace seaforce
