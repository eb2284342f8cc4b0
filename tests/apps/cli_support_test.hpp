#pragma once
/// Runs the built `seaforce` executable and reads what it wrote: shared by the CLI tests.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace seaforce::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_file(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

/// A fresh directory under the system temp dir, removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("seaforce_cli_test_" + std::to_string(::getpid()) + "_" + name)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string shell_quote(const std::string& arg) {
  std::string out = "'";
  for (const char c : arg) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

/// `seaforce args...` with stdout and stderr captured through files in scratch.
inline CommandResult run_seaforce(const std::vector<std::string>& args,
                                  const std::filesystem::path& scratch) {
  std::string command = shell_quote(SEAFORCE_CLI_PATH);
  for (const std::string& a : args) command.append(" ").append(shell_quote(a));
  const auto out = scratch / "stdout.txt";
  const auto err = scratch / "stderr.txt";
  command.append(" >").append(shell_quote(out.string()));
  command.append(" 2>").append(shell_quote(err.string())).append(" </dev/null");
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

/// A CSV file as a header and rows of cells (no quoting: the trace has none).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  [[nodiscard]] std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    return header.size();
  }
};

inline std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

/// A CSV file after its leading `#` comment lines (a trace's format, units and scenario).
inline Csv read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  Csv csv;
  std::string line;
  while (std::getline(in, line) && line.starts_with('#')) {
  }
  if (in) csv.header = split_cells(line);
  while (std::getline(in, line)) csv.rows.push_back(split_cells(line));
  return csv;
}

}  // namespace seaforce::testing
