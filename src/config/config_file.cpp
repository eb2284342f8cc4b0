#include "seaforce/config/config_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>

#include "seaforce/config/run_memory.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

[[noreturn]] void cannot_read(const std::filesystem::path& file, const std::string& why) {
  throw ConfigError(file.string() + ": cannot read the configuration: " + why);
}

std::string system_error_text(int error) { return std::strerror(error); }

// The kind of a file that is not a regular file, for the message.
std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string limit_text() {
  return std::to_string(kMaxConfigFileBytes >> 20) + " MiB (" +
         std::to_string(kMaxConfigFileBytes) + " bytes)";
}

// Closes the descriptor on every path out of the readers.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) noexcept : fd_(fd) {}
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  FileDescriptor& operator=(FileDescriptor&&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const noexcept { return fd_; }

 private:
  int fd_;
};

// The length of the UTF-8 sequence that starts at text[at], or 0 when it is not valid (overlong
// forms, surrogates and code points above U+10FFFF included).
std::size_t utf8_sequence_length(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[at + i]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80;
  unsigned char high = 0xbf;
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) low = 0xa0;
    if (lead == 0xed) high = 0x9f;
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) low = 0x90;
    if (lead == 0xf4) high = 0x8f;
  } else {
    return 0;
  }
  if (at + length > text.size()) return 0;
  if (byte(1) < low || byte(1) > high) return 0;
  for (std::size_t i = 2; i < length; ++i) {
    if (byte(i) < 0x80 || byte(i) > 0xbf) return 0;
  }
  return length;
}

}  // namespace

void check_config_text(std::string_view text, std::string_view source) {
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t at = 0; at < text.size();) {
    const auto where = [&] { return std::string(source) + ":" + std::to_string(line) + ": "; };
    const auto column = [&] { return " at column " + std::to_string(at - line_start + 1); };
    if (text[at] == '\0') {
      throw ConfigError(where() + "a NUL byte" + column() +
                        ": this is a binary file, not YAML text");
    }
    const std::size_t length = utf8_sequence_length(text, at);
    if (length == 0) {
      static constexpr char kHex[] = "0123456789abcdef";
      const auto byte = static_cast<unsigned char>(text[at]);
      throw ConfigError(where() + "the byte 0x" + kHex[byte >> 4] + kHex[byte & 0xf] + column() +
                        " is not UTF-8: a binary file, or text in another encoding (save it as "
                        "UTF-8)");
    }
    if (text[at] == '\n') {
      ++line;
      line_start = at + 1;
    }
    at += length;
  }
}

namespace {

// Opens a regular file for reading, or calls fail(why) with its kind or the errno text.
// O_NONBLOCK: opening a FIFO without a writer returns at once instead of blocking; the kind
// check then refuses it. It changes nothing for a regular file.
template <class Fail>
FileDescriptor open_regular_file(const std::filesystem::path& file, std::uintmax_t& size,
                                 Fail fail) {
  FileDescriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) fail(system_error_text(errno));
  struct stat status {};
  if (::fstat(fd.get(), &status) != 0) fail(system_error_text(errno));
  if (!S_ISREG(status.st_mode)) fail("it is " + kind_of(status.st_mode) + ", not a regular file");
  size = static_cast<std::uintmax_t>(status.st_size);
  return fd;
}

// Reads up to `limit` bytes; fail(why) on a read error.
template <class Fail>
std::string read_at_most(const FileDescriptor& fd, std::uintmax_t limit, Fail fail) {
  std::string text(static_cast<std::size_t>(limit), '\0');
  std::size_t used = 0;
  while (used < text.size()) {
    const ssize_t got = ::read(fd.get(), text.data() + used, text.size() - used);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) fail(system_error_text(errno));
    if (got == 0) break;
    used += static_cast<std::size_t>(got);
  }
  text.resize(used);
  return text;
}

constexpr std::string_view kHdf5Signature = "\x89HDF\r\n\x1a\n";

}  // namespace

std::string read_csv_data_file(const std::filesystem::path& file, std::string_view what) {
  const auto fail = [&](const std::string& why) {
    throw ConfigError(file.string() + ": cannot read " + std::string(what) + ": " + why);
  };
  std::uintmax_t size = 0;
  const FileDescriptor fd = open_regular_file(file, size, fail);
  if (const std::optional<std::uint64_t> available = available_memory_bytes();
      available && size > *available) {
    fail("it is " + memory_size_text(size) + ", more than the " + memory_size_text(*available) +
         " of memory available");
  }
  // One byte more than fstat() said, in case the file grew since: then it is refused.
  std::string text = read_at_most(fd, size + 1, fail);
  if (text.size() > size) fail("it grew while it was read");
  if (text.starts_with(kHdf5Signature)) {
    fail("it is an HDF5 file, and this reads CSV text (write the trace with --trace-format csv)");
  }
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    fail("a NUL byte at offset " + std::to_string(nul) + ": this is a binary file, not CSV text");
  }
  return text;
}

std::string read_config_file(const std::filesystem::path& file) {
  std::uintmax_t size = 0;
  const FileDescriptor fd =
      open_regular_file(file, size, [&](const std::string& why) { cannot_read(file, why); });
  if (size > kMaxConfigFileBytes) {
    cannot_read(file, "it is " + std::to_string(size) + " bytes, more than the " + limit_text() +
                          " a configuration file may have");
  }
  // Read one byte more than the limit, in case the file grew since fstat().
  std::string text = read_at_most(fd, kMaxConfigFileBytes + 1,
                                  [&](const std::string& why) { cannot_read(file, why); });
  if (text.size() > kMaxConfigFileBytes) {
    cannot_read(file, "it grew beyond the " + limit_text() +
                          " a configuration file may have while it was read");
  }
  check_config_text(text, file.string());
  return text;
}

}  // namespace seaforce
