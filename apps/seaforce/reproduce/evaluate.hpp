#pragma once
/// Turns finished experiments into figures (manifest entries for plot.py), numbers (summary),
/// report sections and verdicts on the paper's claims. Every number comes from the runs or from
/// analysis/ at run time; only the paper's own values (Table 4, the reaching times of Fig. 10)
/// are quoted, as the paper's.

#include <filesystem>
#include <map>
#include <string>

#include "reproduce/plan.hpp"
#include "reproduce/report.hpp"
#include "reproduce/runner.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/io/trace_writer.hpp"

namespace seaforce::reproduce {

struct EvaluationContext {
  PlanSettings plan;
  std::filesystem::path configs_dir;  ///< for the analyses' nominal model and gains
  std::filesystem::path out_dir;      ///< traces/ are written under it
  io::TraceFormat trace_format = io::TraceFormat::kCsv;
};

class Evaluator {
 public:
  Evaluator(EvaluationContext context, Report& report);

  /// Writes the experiment's traces, adds its figures, numbers, section and claims to the report,
  /// then releases its traces.
  void evaluate(ExperimentResult& experiment);
  /// The claims that compare several experiments (Figs. 4-9 together) and the shared error scale
  /// of Figs. 4-9; call once after the last experiment.
  void finish();

 private:
  /// Numbers of one hold-and-release sine run, kept for the cross-figure claims.
  struct HoldRelease {
    std::string label;
    double held_rms = 0.0, released_rms = 0.0;      ///< [Nm]
    double held_max = 0.0, released_max = 0.0;      ///< [Nm]
    double chattering = 0.0;                        ///< RMS of tau_m above 50 Hz [Nm]
    double tau_m_held = 0.0, tau_m_released = 0.0;  ///< tau_m amplitude at 4 Hz [Nm]
    double ratio_held = 0.0, ratio_released = 0.0;  ///< |tau_s| / |tau_d| at 4 Hz [-]
    double phase_held = 0.0, phase_released = 0.0;  ///< [rad]
    double error_peak = 0.0;  ///< max |e| after the first 0.1 s, for the shared scale [Nm]
    bool diverged = false;
  };

  void hold_release(ExperimentResult& e, const std::string& paper_figure, bool passive);
  void steps(ExperimentResult& e);
  void zero_gain(ExperimentResult& e);
  void table4(ExperimentResult& e);
  void impact(ExperimentResult& e);
  void sweep(ExperimentResult& e);
  void margins();
  void bode();

  /// traces/<run id>.csv or .h5, relative to out_dir.
  [[nodiscard]] std::string trace_file(const RunSpec& run) const;
  void write_traces(const ExperimentResult& e);
  void claim(const std::string& experiment, const std::string& statement, Verdict verdict,
             const std::string& evidence);

  EvaluationContext context_;
  Report& report_;
  std::map<std::string, HoldRelease> hold_release_;  ///< by experiment id
  double sweep_ila_rms_ = 0.0;                       ///< [Nm]
  double sweep_best_psi_ = kNaN;                     ///< the sweep's best ILAR cell [-]
  double sweep_best_kr_ = kNaN;                      ///< [s/Nm]
};

}  // namespace seaforce::reproduce
