#pragma once
/// What a logged run holds for identification: the command that drove the actuator and the angles
/// its encoders measured, one row per control period. Only what hardware records: `seaforce run`
/// writes these columns, and so does `seaforce simulate` (whose angles are the true ones).
///
///   LoggedRun log = read_logged_run_csv("out/run/trace.csv");   // throws std::runtime_error
///   log.tau_m[i] was sent at log.t[i], when the encoders read log.theta_m[i], log.theta_h[i]
///
/// Each quantity is found under the first of its column names that the file has, declared once
/// in logged_run_columns(): `t` (simulate) or `time` (run); `tau_m` (simulate) or `tau_command`
/// (run); `theta_m`; `theta_h`; optionally `tau_d`.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace seaforce {

struct LoggedRun {
  std::vector<double> t;        ///< start of each control period [s]
  std::vector<double> tau_m;    ///< motor torque command [Nm]
  std::vector<double> theta_m;  ///< measured motor-side angle [rad]
  std::vector<double> theta_h;  ///< measured human-side angle [rad]
  std::vector<double> tau_d;    ///< reference torque [Nm]; empty when the log has none

  [[nodiscard]] std::size_t size() const noexcept { return t.size(); }
};

/// One quantity of a LoggedRun and the trace columns it may come from, in order of preference.
struct LoggedColumn {
  std::string_view quantity;                  ///< "t", "tau_m", ...
  std::span<const std::string_view> sources;  ///< accepted CSV column names
  bool required = true;
};

/// The quantities of a LoggedRun, in struct order.
[[nodiscard]] std::span<const LoggedColumn> logged_run_columns() noexcept;

/// The member of run that holds logged_run_columns()[quantity] (quantity < the column count).
[[nodiscard]] std::vector<double>& logged_quantity(LoggedRun& run, std::size_t quantity);
[[nodiscard]] const std::vector<double>& logged_quantity(const LoggedRun& run,
                                                         std::size_t quantity);

/// For a LoggedRun assembled in memory: throws std::invalid_argument naming the quantity (and
/// the row) when a column other than the optional empty one has another length than t, a
/// required one holds a non-finite value, or there are fewer than two rows.
void check_logged_run(const LoggedRun& run);

/// Reads a CSV trace (a header line of column names, then one row per period; lines starting
/// with '#' are comments, as in seaforce's traces; `nan` and empty cells read as NaN). Throws
/// ConfigError (read_csv_data_file(): "<file>: cannot read the logged run: <why>") when it is not
/// a regular file, is binary (HDF5) or larger than the memory; std::runtime_error naming the
/// file, and the row and column, when it lacks a required column or holds a non-finite value.
[[nodiscard]] LoggedRun read_logged_run_csv(const std::filesystem::path& file);

}  // namespace seaforce
