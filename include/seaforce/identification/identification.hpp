#pragma once
/// Output-error identification of plant and human fields from a logged run: the logged command
/// is replayed open loop into the scenario's model (command_replay.hpp), and the chosen fields
/// are fitted by bounded nonlinear least squares (Ceres, Levenberg-Marquardt, central numeric
/// differences of the simulation) to the measured angles, or to the measured spring torque.
///
///   std::vector<FittedParameter> p = {fitted_parameter(s, "plant.spring_stiffness"), ...};
///   IdentificationResult r = identify(s, read_logged_run_csv("trace.csv"), p);
///   if (!r.solver.converged) ... ;            // not to be used
///   r.estimates[0].identifiability            // kIdentified, or why not
///
/// Residuals. Each signal is weighted by the inverse RMS of its residual: a first fit weights it
/// by the inverse spread of its measurement, a second one, started at the first's optimum, by
/// the inverse RMS of the first's residual, so that encoders of different resolution count by
/// their noise and not by their unit.
///
/// Plausibility and outliers. A log no actuator of the scenario could have produced (a command
/// far beyond its torque limit, an encoder step faster than any joint turns;
/// log_plausibility.hpp) is refused before the fit, naming the rows. After the second pass, a
/// residual sample more than 10 robust spreads (1.4826 MAD) from its signal's median, in a run of
/// at most 3 such samples, is a glitch: it is left out and a third pass refits without it
/// (IdentificationResult::outliers lists them). A longer run is model error and stays in.
///
/// Intervals. The covariance is Ceres' (DENSE_SVD) at the optimum, scaled by the residual
/// variance per degree of freedom; the 95 % interval is the estimate +- 1.96 standard errors. It
/// treats the residuals as independent: model error that is correlated in time makes the true
/// uncertainty larger. A parameter is reported as
///   - kNoEffect when its column of the Jacobian is (near) null: the log does not depend on it;
///   - kRankDeficient when it lies in a (near) null direction of the Jacobian: it changes the
///     outputs only in a fixed combination with other fitted fields;
///   - kBelowResolution when changing it by max_relative_half_width of its estimate moves no
///     predicted reading by one encoder count: then only the pattern of the quantisation error
///     depends on it, and that error is not the independent noise the interval assumes (a link
///     held so stiffly that it moves less than a count tells nothing of the hand's inertia,
///     whatever the interval says);
///   - kUncertain when its 95 % interval is wider than max_relative_half_width of the estimate;
///   - kIdentified otherwise.
/// Only kIdentified estimates go into IdentificationResult::identified.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "seaforce/identification/fitted_parameter.hpp"
#include "seaforce/identification/logged_run.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce {

enum class IdentificationOutput : std::uint8_t {
  kAngles,        ///< theta_m and theta_h
  kSpringTorque,  ///< k_nominal (theta_m - theta_h), the torque the controller closes on
};
/// "angles", "spring_torque".
[[nodiscard]] std::string_view to_string(IdentificationOutput output) noexcept;
/// The output of a name of to_string(); throws ConfigError listing the names.
[[nodiscard]] IdentificationOutput identification_output(std::string_view name);

enum class Identifiability : std::uint8_t {
  kIdentified,
  kNoEffect,
  kRankDeficient,
  kBelowResolution,
  kUncertain,
};
/// "identified", "no_effect", "rank_deficient", "below_resolution", "uncertain".
[[nodiscard]] std::string_view to_string(Identifiability identifiability) noexcept;

struct IdentificationOptions {
  IdentificationOutput output = IdentificationOutput::kAngles;
  int max_iterations = 100;  ///< per pass
  /// Above this half-width of the 95 % interval over |estimate|, a parameter is kUncertain; a
  /// change of this fraction of the estimate must move a reading by one count.
  double max_relative_half_width = 0.2;
  /// A column of the Jacobian (per unit of relative change) smaller than this fraction of the
  /// largest one is null.
  double null_column_tolerance = 1.0e-6;
  /// A singular value of the column-normalised Jacobian below this fraction of the largest one
  /// is a null direction.
  double rank_tolerance = 1.0e-6;
};

struct ParameterEstimate {
  FittedParameter parameter;
  double estimate = 0.0;        ///< the optimum [unit]
  double standard_error = 0.0;  ///< [unit]; NaN when there is no covariance for it
  double interval_lower = 0.0;  ///< 95 % interval [unit]; NaN without a covariance
  double interval_upper = 0.0;
  /// The Jacobian column's norm over the largest column's (both per unit of relative change).
  double relative_sensitivity = 0.0;
  /// The largest change of a predicted reading for a change of max_relative_half_width of the
  /// estimate, in encoder counts (linearised; NaN without quantisation).
  double effect_counts = 0.0;
  bool at_bound = false;  ///< the optimum lies on LO or HI: the interval is not symmetric there
  Identifiability identifiability = Identifiability::kIdentified;
  std::string reason;  ///< why it is not identified; empty when it is
};

/// One fitted signal: what was measured, and what the model predicts before and after the fit.
struct SignalFit {
  std::string name;  ///< "theta_m", "theta_h" or "spring_torque"
  std::string unit;
  std::vector<double> measured;
  std::vector<double> initial;  ///< the model at the starting values
  std::vector<double> fitted;   ///< the model at the optimum
  double rms_initial = 0.0;     ///< residual RMS [unit]
  double rms_fitted = 0.0;
};

struct SolverReport {
  bool converged = false;     ///< Ceres reported CONVERGENCE on the final pass, at a finite cost
  std::string termination;    ///< Ceres' termination type
  std::string message;        ///< Ceres' reason
  int iterations = 0;         ///< over both passes
  double initial_cost = 0.0;  ///< final pass, with its weights (half the weighted sum of squares)
  double final_cost = 0.0;
  std::size_t residuals = 0;
  std::size_t simulations = 0;  ///< replays of the log
  /// Largest over smallest singular value of the column-normalised Jacobian of the parameters
  /// with an effect (1: independent effects; large: some combination is poorly determined, and
  /// the intervals, which assume independent noise, are then the first to be too optimistic).
  /// NaN when fewer than two parameters have an effect.
  double jacobian_condition = 0.0;
};

/// A sample left out of the fit: its residual was an isolated glitch (see Outliers above).
struct ResidualOutlier {
  std::string signal;      ///< "theta_m", "theta_h" or "spring_torque"
  std::size_t row = 0;     ///< index into the log (0 = the first data row)
  double measured = 0.0;   ///< [the signal's unit]
  double predicted = 0.0;  ///< by the fit before it was left out
  double spread = 0.0;     ///< the residual's robust spread it was measured against
};

struct IdentificationResult {
  std::vector<ParameterEstimate> estimates;  ///< in the order of the parameters
  std::vector<SignalFit> signals;
  std::vector<ResidualOutlier> outliers;  ///< samples left out of the final pass
  std::vector<double> t;                  ///< the log's time [s]
  SolverReport solver;
  /// The scenario with the kIdentified estimates; every other field as given.
  Scenario identified;
};

/// One call at a time per process: glog's level is raised during the solve so that Ceres' report
/// of a failed evaluation goes into SolverReport instead of stderr.
/// Throws ConfigError when the log does not fit the scenario (its period is not the scenario's
/// control period, it does not start at t = 0, it holds implausible rows) or when no parameter
/// is given; the fit itself does
/// not throw: see SolverReport::converged.
[[nodiscard]] IdentificationResult identify(const Scenario& scenario, const LoggedRun& log,
                                            std::span<const FittedParameter> parameters,
                                            const IdentificationOptions& options = {});

/// Sets controller.nominal.NAME to every identified plant.NAME the nominal model has, for
/// `--update-nominal`; returns the paths it set.
std::vector<std::string> update_nominal_model(Scenario& scenario,
                                              std::span<const ParameterEstimate> estimates);

}  // namespace seaforce
