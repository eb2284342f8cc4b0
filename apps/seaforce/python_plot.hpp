#pragma once
/// The figures of a command's output directory, drawn by python/seaforce/plot_commands.py (the
/// seaforce.plot module) in one Python process with the Agg backend:
///
///   require_plotting("--plot");                     // before the work: fails fast
///   ... write DIR ...
///   render_plots("simulate", dir, {"--release-time", "2.5"});
///
/// A command that wants figures (identify, tune) adds its sub-command to plot_commands.py and
/// calls these two functions. The interpreter is $SEAFORCE_PYTHON, else /usr/bin/python3.

#include <filesystem>
#include <string>
#include <vector>

namespace seaforce::cli {

/// $SEAFORCE_PYTHON when set and not empty, else /usr/bin/python3.
[[nodiscard]] std::string python_interpreter();

/// Throws std::runtime_error with the reason when the plot script is missing or the interpreter
/// cannot import matplotlib and numpy, or does not finish importing them within
/// $SEAFORCE_PLOT_CHECK_TIMEOUT seconds (default 10). `opt_out` names what the user can do instead
/// (e.g. "pass --no-plots"), for the message.
void require_plotting(const std::string& opt_out);

/// Runs `python plot_commands.py COMMAND DIR ARGS...`; throws std::runtime_error when it fails
/// (its own message is on stderr). Returns the wall time [s].
double render_plots(const std::string& command, const std::filesystem::path& dir,
                    const std::vector<std::string>& args = {});

}  // namespace seaforce::cli
