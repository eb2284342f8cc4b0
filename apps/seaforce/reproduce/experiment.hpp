#pragma once
/// One experiment of `seaforce reproduce`: a figure, a table or a group of the paper's claims. It
/// plans its runs and, once they are done, turns them into figures (manifest entries for plot.py),
/// numbers (summary.json), a report section and verdicts on the paper's claims. Every number comes
/// from the runs or from analysis/ at run time; only the paper's own values are quoted, as the
/// paper's. catalogue.hpp lists the experiments in report order.
///
///   class MyFigure : public Experiment {
///     ExperimentSpec plan(const PlanSettings&) const override;      // id, title, runs
///     void evaluate(const ExperimentResult&, const EvaluationContext&, Findings&,
///                   Report&) const override;                         // figures, claims, ...
///   };

#include <filesystem>
#include <map>
#include <string>

#include "reproduce/plan.hpp"
#include "reproduce/report.hpp"
#include "reproduce/runner.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/io/trace_writer.hpp"

namespace seaforce::reproduce {

/// Where the experiments read their inputs and write their traces.
struct EvaluationContext {
  PlanSettings plan;
  std::filesystem::path configs_dir;  ///< for the analyses' nominal model and gains
  std::filesystem::path out_dir;      ///< traces/ are written under it
  io::TraceFormat trace_format = io::TraceFormat::kCsv;
  std::filesystem::path model;  ///< merged after every config file (`--model`); empty: none

  /// configs_dir / config with the model, as the runs load it (runner.hpp load_run_scenario()).
  [[nodiscard]] Scenario load(const std::string& config) const;

  /// traces/<run id>.csv or .h5, relative to out_dir.
  [[nodiscard]] std::string trace_file(const RunSpec& run) const;
};

/// The numbers of one hold-and-release sine run that the comparisons across figures read.
struct HoldReleaseFindings {
  std::string label;
  double held_rms = 0.0, released_rms = 0.0;      ///< [Nm]
  double chattering = 0.0;                        ///< RMS of tau_m above 50 Hz [Nm]
  double tau_m_held = 0.0, tau_m_released = 0.0;  ///< tau_m amplitude at 4 Hz [Nm]
  double ratio_held = 0.0, ratio_released = 0.0;  ///< |tau_s| / |tau_d| at 4 Hz [-]
  double error_peak = 0.0;  ///< max |e| after the first 0.1 s, for the shared scale [Nm]
  bool diverged = false;
  bool passive = false;  ///< a passive controller: its figure keeps its own error scale
};

/// What experiments leave for the ones after them and for the comparisons.
struct Findings {
  std::map<std::string, HoldReleaseFindings> hold_release;  ///< by experiment id
  double sweep_best_psi = kNaN;  ///< the sweep's best ILAR cell [-]; NaN before the sweep
  double sweep_best_kr = kNaN;   ///< [s/Nm]
};

class Experiment {
 public:
  virtual ~Experiment() = default;

  /// The id, the progress title and the runs, in the order evaluate() reads them.
  [[nodiscard]] virtual ExperimentSpec plan(const PlanSettings& settings) const = 0;
  /// Adds the experiment's figures, summary numbers, section and claims to the report. The
  /// traces of the runs are already written; experiments that need no simulation get no runs.
  virtual void evaluate(const ExperimentResult& result, const EvaluationContext& context,
                        Findings& findings, Report& report) const = 0;
};

/// Claims across experiments, drawn once every experiment is evaluated.
class Comparison {
 public:
  virtual ~Comparison() = default;
  virtual void conclude(const Findings& findings, Report& report) const = 0;
};

}  // namespace seaforce::reproduce
