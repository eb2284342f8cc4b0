#include "seaforce/rt/protocol_key.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "seaforce/core/config_error.hpp"

namespace seaforce::rt {

namespace {

constexpr std::size_t kHexDigits = 2 * kProtocolKeySize;

std::string octal_mode(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof(text), "%04o", static_cast<unsigned>(mode & 07777));
  return text;
}

// What a file that is not a regular file is, for the message.
std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISSOCK(mode)) return "a socket";
  return "a special file";
}

// Closes the descriptor on every path out of read_key_file().
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

void initialize_crypto() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
}

ProtocolKey::~ProtocolKey() { sodium_memzero(bytes_.data(), bytes_.size()); }

ProtocolKey ProtocolKey::generate() {
  initialize_crypto();
  std::array<std::uint8_t, kProtocolKeySize> bytes{};
  randombytes_buf(bytes.data(), bytes.size());
  ProtocolKey key(bytes);
  sodium_memzero(bytes.data(), bytes.size());
  return key;
}

ProtocolKey read_key_file(const std::string& path, const std::string& field) {
  initialize_crypto();
  const std::string where = field + " = '" + path + "'";
  // O_NONBLOCK: a FIFO without a writer opens at once (and is refused by its kind below)
  // instead of blocking the verb until something writes to it. A regular file reads as ever.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) {
    throw ConfigError(where + ": cannot open the key file: " + std::strerror(errno) +
                      " (make one with `seaforce keygen " + path + "`)");
  }
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) {
    throw ConfigError(where + ": cannot read the key file: " + std::strerror(errno));
  }
  if (!S_ISREG(info.st_mode)) {
    throw ConfigError(where + " is " + file_kind(info.st_mode) +
                      ", not a regular file (a key file is the file `seaforce keygen` writes)");
  }
  if ((info.st_mode & 077) != 0) {
    throw ConfigError(where + " has mode " + octal_mode(info.st_mode) +
                      ": a key file must not be accessible by group or others (allowed: 0600 or "
                      "0400; chmod 600 " +
                      path + ")");
  }
  // One byte more than a valid file may hold, so that a longer file is seen as such.
  std::array<char, kHexDigits + 2> text{};
  std::size_t length = 0;
  while (length < text.size()) {
    const ssize_t n = ::read(file.fd, text.data() + length, text.size() - length);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw ConfigError(where + ": cannot read the key file: " + std::strerror(errno));
    if (n == 0) break;
    length += static_cast<std::size_t>(n);
  }
  std::size_t digits = length;
  if (digits == kHexDigits + 1 && text[kHexDigits] == '\n') digits = kHexDigits;
  std::array<std::uint8_t, kProtocolKeySize> bytes{};
  std::size_t decoded = 0;
  const char* end = nullptr;
  const bool ok = digits == kHexDigits &&
                  sodium_hex2bin(bytes.data(), bytes.size(), text.data(), digits, nullptr, &decoded,
                                 &end) == 0 &&
                  decoded == kProtocolKeySize && end == text.data() + kHexDigits;
  sodium_memzero(text.data(), text.size());
  if (!ok) {
    sodium_memzero(bytes.data(), bytes.size());
    throw ConfigError(where + " is not a key: expected exactly " + std::to_string(kHexDigits) +
                      " hexadecimal digits (a " + std::to_string(kProtocolKeySize) +
                      "-byte key) and an optional newline, found " +
                      (length > kHexDigits + 1 ? "more than " + std::to_string(kHexDigits + 1)
                                               : std::to_string(length)) +
                      " bytes" + (digits == kHexDigits ? " with a non-hexadecimal digit" : ""));
  }
  ProtocolKey key(bytes);
  sodium_memzero(bytes.data(), bytes.size());
  return key;
}

void write_new_key_file(const std::string& path) {
  const ProtocolKey key = ProtocolKey::generate();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0) {
    if (errno == EEXIST) {
      throw ConfigError("key file '" + path + "' exists already: a key is never overwritten");
    }
    throw std::system_error(errno, std::generic_category(), "create key file " + path);
  }
  const Descriptor file{fd};
  // The umask may have taken bits away, never added any; make the mode exact anyway.
  if (::fchmod(fd, 0600) != 0) {
    throw std::system_error(errno, std::generic_category(), "chmod key file " + path);
  }
  std::array<char, kHexDigits + 1> text{};
  sodium_bin2hex(text.data(), text.size(), key.bytes().data(), key.bytes().size());
  text[kHexDigits] = '\n';
  // A short write is retried: it ends in an error with its errno (a file-size limit gives
  // EFBIG, a full disk ENOSPC), never in a message that says "Success".
  int error = 0;
  for (std::size_t done = 0; done < text.size() && error == 0;) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) error = errno;
    if (n == 0) error = ENOSPC;
    if (n > 0) done += static_cast<std::size_t>(n);
  }
  sodium_memzero(text.data(), text.size());
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (error != 0) {
    ::unlink(path.c_str());
    throw std::runtime_error(path + ": cannot write the key file: " + std::strerror(error) +
                             " (nothing is left behind)");
  }
}

}  // namespace seaforce::rt
