#pragma once
/// Reading configuration text safely. Every file the CLI or the Python bindings read as
/// configuration goes through read_config_file(), and every piece of configuration text (a file, a
/// Python string) through check_config_text(), so that a wrong path gives a message, not a hang or
/// an out-of-memory abort:
///   - only a regular file is read: a directory, a FIFO (reading it would block until a writer
///     comes), a device (/dev/zero never ends) or a socket is refused by its kind;
///   - a file larger than kMaxConfigFileBytes is refused with its size, before it is read;
///   - the text must be UTF-8 without NUL bytes: a binary file or text in another encoding is
///     refused with the line and column of the first bad byte.
///
///   std::string yaml = read_config_file("configs/fig6_ila.yaml");  // throws ConfigError
///   // "/dev/zero: cannot read the configuration: it is a character device, not a regular file"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace seaforce {

/// The largest configuration file read: 1 MiB, a hundred times the largest shipped scenario.
inline constexpr std::uintmax_t kMaxConfigFileBytes = std::uintmax_t{1} << 20;

/// The whole text of a regular file of at most kMaxConfigFileBytes, checked by
/// check_config_text(). Throws ConfigError "<file>: cannot read the configuration: <why>", where
/// why is the file's kind, its size or the system's error text (errno).
[[nodiscard]] std::string read_config_file(const std::filesystem::path& file);

/// Throws ConfigError "<source>:<line>: ..." when text holds a NUL byte or is not valid UTF-8.
void check_config_text(std::string_view text, std::string_view source);

/// The whole content of a data file (a logged run, a trace) read as CSV text, with the same
/// guards as a configuration file except the size: only a regular file is read (opened without
/// blocking, so a FIFO is refused by its kind instead of waited on), and one larger than the
/// memory available now (available_memory_bytes(), which honours `ulimit -v`) is refused with both
/// sizes before it is read. An HDF5 file and any other file holding a NUL byte are refused as
/// binary, naming the format when it is HDF5. Throws ConfigError
/// "<file>: cannot read <what>: <why>".
[[nodiscard]] std::string read_csv_data_file(const std::filesystem::path& file,
                                             std::string_view what);

}  // namespace seaforce
