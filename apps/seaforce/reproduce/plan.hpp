#pragma once
/// The experiment plan of `seaforce reproduce`: every run of the paper's Section 5, as a shipped
/// scenario file (configs/) plus per-run `dotted.key=value` overrides, exactly what
///   seaforce simulate --config configs/<config> --set <override> ...
/// would run. The table of runs is documented in docs/reproduction.md; nothing about a run is
/// hidden in code beyond these overrides.

#include <string>
#include <vector>

namespace seaforce::reproduce {

/// One closed-loop simulation.
struct RunSpec {
  std::string id;                      ///< unique; the trace file is traces/<id>.csv or .h5
  std::string label;                   ///< for figures and the report, e.g. "ILAR"
  std::string config;                  ///< file name under configs/
  std::vector<std::string> overrides;  ///< "dotted.key=value", applied in order
  bool keep_trace = true;              ///< keep the samples (figures, step metrics) and write them
  /// Start of the window for the periodic error statistics [s]: whole reference periods from here
  /// to the end of the run.
  double settle_time = 1.0;
};

/// The runs one figure, table or claim needs; an experiment is reported once all are done.
struct ExperimentSpec {
  std::string id;     ///< "fig4", "table4", ...
  std::string title;  ///< one line for the progress output
  std::vector<RunSpec> runs;
};

/// Reproduction settings that change the plan's size.
struct PlanSettings {
  bool quick = false;  ///< shorter runs and a coarser sweep (CI)
};

/// Table 4 and the sweep: how many whole reference periods are averaged.
struct PeriodCounts {
  int table4 = 120;  ///< per controller and condition (the paper: 120, 30 s at 4 Hz)
  int sweep = 12;    ///< per psi / k_r cell
};
[[nodiscard]] PeriodCounts period_counts(const PlanSettings& settings);

/// The psi / k_r grid of the ILAR sweep.
struct SweepGrid {
  std::vector<double> resonator_damping;  ///< psi [-]
  std::vector<double> resonator_gain;     ///< k_r [s/Nm]
};
[[nodiscard]] SweepGrid sweep_grid(const PlanSettings& settings);

/// Every experiment in report order.
[[nodiscard]] std::vector<ExperimentSpec> make_plan(const PlanSettings& settings);

/// The motor Coulomb friction of the extra SM step runs [Nm]: "a few tenths of a Nm" (ERRATA 12),
/// enough to lengthen the ideal reaching time about 2.5 times.
inline constexpr const char* kErrataFriction = "0.3";

/// Settling time before the periodic statistics of Table 4 [s] (4 whole periods at 4 Hz).
inline constexpr double kTable4SettleTime = 1.0;
/// Settling time of the sweep runs [s]: a lightly damped resonator needs a few of its time
/// constants 1 / (psi wr) to acquire the disturbance's energy.
inline constexpr double kSweepSettleTime = 3.0;

}  // namespace seaforce::reproduce
