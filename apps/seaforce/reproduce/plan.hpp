#pragma once
/// The runs of `seaforce reproduce`: every run of the paper's Section 5 is a shipped scenario file
/// (configs/) plus per-run `dotted.key=value` overrides, exactly what
///   seaforce simulate --config configs/<config> --set <override> ...
/// would run. Each experiment (experiment.hpp) plans its own runs; docs/reproduction.md lists
/// them, and nothing about a run is hidden in code beyond these overrides.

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

/// The period of the sine references of Figs. 4-9 and Table 4 (4 Hz) [s].
inline constexpr double kSinePeriod = 0.25;

}  // namespace seaforce::reproduce
