#include "python_plot.hpp"

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

#include "data_paths.hpp"

namespace seaforce::cli {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) {
    if (c == '\'') {
      q.append("'\\''");
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}

// How long the interpreter may take to import matplotlib and numpy [s]:
// $SEAFORCE_PLOT_CHECK_TIMEOUT when it is a positive number, else 10. The import takes 0.2 s on an
// idle 2-core machine, but 1.5 s was measured too short while two test suites and a build shared
// it.
std::string plot_check_timeout() {
  const char* env = std::getenv("SEAFORCE_PLOT_CHECK_TIMEOUT");
  if (env != nullptr && *env != '\0') {
    char* end = nullptr;
    const double seconds = std::strtod(env, &end);
    if (*end == '\0' && seconds > 0.0 && seconds <= 3600.0) return env;
    throw std::runtime_error(std::string("SEAFORCE_PLOT_CHECK_TIMEOUT = '") + env +
                             "' is not a time in (0, 3600] s");
  }
  return "10";
}

fs::path plot_script() { return python_dir() / "seaforce" / "plot_commands.py"; }

}  // namespace

std::string python_interpreter() {
  const char* env = std::getenv("SEAFORCE_PYTHON");
  return env != nullptr && *env != '\0' ? env : "/usr/bin/python3";
}

void require_plotting(const std::string& opt_out) {
  const fs::path script = plot_script();
  if (!fs::exists(script)) throw std::runtime_error("plot script not found: " + script.string());
  const std::string python = python_interpreter();
  // Bounded: an interpreter that never returns (a wrapper waiting on a lock or a terminal) must
  // not hang the verb. timeout(1) exits 124 when it had to stop it, and kills its whole process
  // group.
  const std::string limit = plot_check_timeout();
  const std::string check = "timeout --kill-after=0.5 " + limit + " " + quoted(python) +
                            " -c 'import matplotlib, numpy' >/dev/null 2>&1";
  const int status = std::system(check.c_str());
  if (WIFEXITED(status) && WEXITSTATUS(status) == 124) {
    throw std::runtime_error("cannot draw the figures: " + python +
                             " did not finish `import matplotlib, numpy` within " + limit +
                             " s (SEAFORCE_PYTHON names another interpreter, "
                             "SEAFORCE_PLOT_CHECK_TIMEOUT another limit; or " +
                             opt_out + ")");
  }
  if (status != 0) {
    throw std::runtime_error("cannot draw the figures: " + python +
                             " cannot import matplotlib and numpy (install python3-matplotlib "
                             "python3-numpy, set SEAFORCE_PYTHON to an interpreter that has "
                             "them, or " +
                             opt_out + ")");
  }
}

double render_plots(const std::string& command, const fs::path& dir,
                    const std::vector<std::string>& args) {
  const auto start = std::chrono::steady_clock::now();
  std::string line = quoted(python_interpreter());
  for (const std::string& word : {plot_script().string(), command, dir.string()}) {
    line.append(" ").append(quoted(word));
  }
  for (const std::string& a : args) line.append(" ").append(quoted(a));
  if (std::system(line.c_str()) != 0) {
    throw std::runtime_error("plot_commands.py " + command + " failed on " + dir.string());
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace seaforce::cli
