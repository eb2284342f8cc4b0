#pragma once
/// The exit codes of `seaforce`, declared once: main.cpp maps errors to them, docs/cli.md lists
/// them, and tests/rt/cli_smoke.sh checks them.
///
///   0  success
///   1  a runtime failure (an output cannot be written, a socket error, ...)
///   2  a configuration or usage error (ConfigError, UsageError, a CLI11 parse error)
///   3  `seaforce run` ended with the safety supervisor in fault (unless --allow-fault-exit-zero),
///      or the operator stopped it from the monitor page (--monitor)
///   4  a simulation produced NaN or Inf (simulate, sweep, reproduce), or a claim of reproduce
///      rests on one: the outputs are written and kept for inspection, but the result is not to
///      be trusted
///   5  a fit or a search found no result to trust: `seaforce identify` did not converge, or
///      `seaforce tune` found no feasible candidate (or its choice diverged on the held-out
///      samples), or `seaforce calibrate` found no finite fit (or a target has no value with
///      it); the JSON says why, and no identified.yaml / tuned.yaml / calibrated.yaml is written

#include <stdexcept>
#include <string>

namespace seaforce::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitFault = 3;
inline constexpr int kExitNonFinite = 4;
inline constexpr int kExitNoResult = 5;

/// A verb that finished but whose result must not pass for a success: main() prints the message
/// as an error line and exits with `code`.
class ExitFailure : public std::runtime_error {
 public:
  ExitFailure(const std::string& what, int code) : std::runtime_error(what), code_(code) {}
  [[nodiscard]] int code() const noexcept { return code_; }

 private:
  int code_;
};

/// Thrown after the outputs are written, when a run produced non-finite values; the message says
/// which run, which signal and when.
class NonFiniteResult : public ExitFailure {
 public:
  explicit NonFiniteResult(const std::string& what) : ExitFailure(what, kExitNonFinite) {}
};

}  // namespace seaforce::cli
