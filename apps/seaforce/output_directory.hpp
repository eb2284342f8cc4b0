#pragma once
/// Writing a verb's results so that a failed run never leaves a truncated file, or a mix of this
/// run's files and an older run's, where --out points; and so that every write error says why
/// (the system's errno text).
///
///   OutputDirectory out(options.out);                // refused now if --out is not ours to
///   replace write_text_file(out.path() / "metrics.json", text); out.commit(); // --out now holds
///   exactly this run's files
///
/// The files are written into a hidden staging directory beside the target
/// (`.NAME.seaforce-XXXXXX` in the same parent, so the final rename stays on one file system).
/// commit() renames it onto the target in one step; when the verb fails before, the destructor
/// removes it and the target is left as it was. An existing target is replaced only when it is
/// an empty directory or an earlier seaforce output (it holds the kOutputMarker file): a
/// directory holding anything else is refused before any work, so that `--out ~` can never
/// delete a home directory. A SIGINT or SIGTERM removes the staging directory (or file) before
/// the process ends (interrupt_cleanup.hpp).

#include <filesystem>
#include <string>
#include <string_view>

#include "interrupt_cleanup.hpp"

namespace seaforce::cli {

/// The file every output directory holds, naming the verb that wrote it.
inline constexpr std::string_view kOutputMarker = ".seaforce-output";

class OutputDirectory {
 public:
  /// Checks the target and creates the staging directory (and the target's parent directories).
  /// Throws UsageError when the target is a file or a foreign directory, std::runtime_error with
  /// the errno text when the staging directory cannot be created. `verb` goes into the marker.
  OutputDirectory(std::filesystem::path target, std::string_view verb);
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  /// Removes the staging directory unless commit() moved it.
  ~OutputDirectory();

  /// Where the verb writes its files until commit().
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return staging_; }
  /// The --out directory, for messages.
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }

  /// Replaces the target by the staging directory. Throws std::runtime_error with the errno
  /// text; the target then still holds the previous output.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
  InterruptCleanup on_interrupt_;  // SIGINT/SIGTERM remove the staging directory
};

/// A file written in pieces (a trace CSV): buffered, and every error names the file and says
/// why. close() must be called to know that everything reached the file.
class OutputFile {
 public:
  /// Creates or truncates the file; throws std::runtime_error "<shown>: cannot write: <why>",
  /// where `shown` is the name messages give (default: the file; a StagedFile's target).
  explicit OutputFile(const std::filesystem::path& file, std::filesystem::path shown = {});
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  void write(std::string_view text);
  /// Flushes and closes; throws std::runtime_error "<file>: cannot write: <why>".
  void close();

 private:
  void flush();

  std::filesystem::path file_;
  int fd_ = -1;
  std::string buffer_;
};

/// A single output file (`run --out trace.csv`, --json FILE) written under a temporary name
/// beside it (`.NAME.seaforce-XXXXXX`) and renamed onto it by commit(): a reader, and a run that
/// fails, never leave a part where the target was. A target that exists and is not a regular
/// file (/dev/null, a pipe) has nothing to replace: path() is the target itself.
class StagedFile {
 public:
  /// Creates the temporary file; throws std::runtime_error "<file>: cannot write: <why>".
  explicit StagedFile(const std::filesystem::path& target);
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  /// Removes the temporary file unless commit() moved it.
  ~StagedFile();

  /// Where to write until commit().
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return staging_; }
  /// Renames the temporary file onto the target; throws std::runtime_error with the errno text.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool staged_ = false;  // false: the target is written in place
  bool committed_ = false;
  InterruptCleanup on_interrupt_;  // SIGINT/SIGTERM remove the temporary file
};

/// Creates or truncates the file and writes text to it; throws std::runtime_error
/// "<file>: cannot write: <why>".
void write_text_file(const std::filesystem::path& file, std::string_view text);

/// Writes text to a temporary file beside `file`, then renames it onto `file`: a reader sees the
/// old content or the new, never a part (single-file outputs such as --json FILE).
void replace_file(const std::filesystem::path& file, std::string_view text);

/// Writes text to standard output and flushes it; throws std::runtime_error with the errno text
/// when it cannot (`seaforce config-doc > /dev/full`).
void write_standard_output(std::string_view text);

}  // namespace seaforce::cli
