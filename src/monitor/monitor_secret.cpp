#include "seaforce/monitor/monitor_secret.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "seaforce/core/config_error.hpp"

namespace seaforce::monitor {
namespace {

constexpr std::size_t kMinLength = 16;
constexpr std::size_t kMaxLength = 256;

void initialise_sodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  [[nodiscard]] int fd() const noexcept { return fd_; }

 private:
  int fd_;
};

std::string read_all(int fd, const std::string& where) {
  std::string text;
  std::array<char, 512> buffer{};
  while (text.size() <= kMaxLength + 2) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0) throw ConfigError(where + ": cannot read: " + std::strerror(errno));
    if (n == 0) break;
    text.append(buffer.data(), static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace

std::string make_monitor_secret() {
  initialise_sodium();
  std::array<unsigned char, 32> bytes{};
  randombytes_buf(bytes.data(), bytes.size());
  std::array<char, 2 * 32 + 1> hex{};
  sodium_bin2hex(hex.data(), hex.size(), bytes.data(), bytes.size());
  return std::string(hex.data(), 2 * 32);
}

std::string read_monitor_secret(const std::string& path, const std::string& field) {
  const std::string where = field + " = '" + path + "'";
  const Descriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY));
  if (file.fd() < 0) throw ConfigError(where + ": cannot open: " + std::strerror(errno));
  struct stat info {};
  if (::fstat(file.fd(), &info) != 0 || !S_ISREG(info.st_mode)) {
    throw ConfigError(where + " is not a regular file");
  }
  if ((info.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof(mode), "%04o", static_cast<unsigned>(info.st_mode & 07777));
    throw ConfigError(where + " has mode " + mode +
                      ": a secret file must not be accessible by group or others (allowed: 0600 "
                      "or 0400; chmod 600 " +
                      path + ")");
  }
  std::string text = read_all(file.fd(), where);
  if (const auto nl = text.find('\n'); nl != std::string::npos) text.erase(nl);
  if (!text.empty() && text.back() == '\r') text.pop_back();
  if (text.size() < kMinLength || text.size() > kMaxLength) {
    throw ConfigError(where + ": the secret has " + std::to_string(text.size()) +
                      " characters (allowed: " + std::to_string(kMinLength) + " to " +
                      std::to_string(kMaxLength) + " on the first line)");
  }
  for (const char c : text) {
    if (c <= ' ' || c > '~') {
      throw ConfigError(where +
                        ": the secret holds a space or a non-printable character "
                        "(allowed: printable ASCII without spaces)");
    }
  }
  return text;
}

bool secret_matches(std::string_view given, std::string_view secret) noexcept {
  if (given.size() != secret.size() || secret.empty()) return false;
  return sodium_memcmp(given.data(), secret.data(), secret.size()) == 0;
}

}  // namespace seaforce::monitor
