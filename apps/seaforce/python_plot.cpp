#include "python_plot.hpp"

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
  const std::string check = quoted(python) + " -c 'import matplotlib, numpy' >/dev/null 2>&1";
  if (std::system(check.c_str()) != 0) {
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
