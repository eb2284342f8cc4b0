#pragma once
/// Runs the built `seaforce` executable and reads what it wrote: shared by the CLI tests.

#include <gtest/gtest.h>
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

/// What a PNG shows, read back by tests/support/png_content.py: its size in pixels and the
/// fraction of pixels that are not background. ink < 0 when it could not be read as an image.
struct PngContent {
  int width = 0;
  int height = 0;
  double ink = -1.0;
};

inline PngContent png_content(const std::filesystem::path& file,
                              const std::filesystem::path& scratch) {
  const auto out = scratch / "png_content.txt";
  const std::string command =
      "/usr/bin/python3 " +
      shell_quote(std::string(SEAFORCE_SOURCE_DIR) + "/tests/support/png_content.py") + " " +
      shell_quote(file.string()) + " >" + shell_quote(out.string()) + " 2>&1";
  PngContent content;
  if (std::system(command.c_str()) != 0) return content;
  std::istringstream(read_file(out)) >> content.width >> content.height >> content.ink;
  return content;
}

/// A PNG of a drawn figure, not only a file: at least 500 x 300 pixels, of which at least 3 %
/// are drawn (a blank figure of the same size passes a size or magic-bytes check).
inline ::testing::AssertionResult is_drawn_png(const std::filesystem::path& file,
                                               const std::filesystem::path& scratch) {
  const std::string bytes = read_file(file);
  if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) {
    return ::testing::AssertionFailure() << file << " is not a PNG";
  }
  const PngContent c = png_content(file, scratch);
  if (c.width < 500 || c.height < 300 || c.ink < 0.03) {
    return ::testing::AssertionFailure() << file << ": " << c.width << " x " << c.height
                                         << " pixels, " << c.ink << " of them drawn";
  }
  return ::testing::AssertionSuccess();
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
