#include "seaforce/pil/qemu_target.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "seaforce/c/seaforce_pil_frame.h"

extern char** environ;

namespace seaforce::pil {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Milliseconds left to a deadline, for poll(): at least 0, at most a day.
int millis_until(double deadline) {
  const double left = (deadline - now()) * 1e3;
  if (!(left > 0.0)) return 0;
  return left > 8.64e7 ? 86400000 : static_cast<int>(left) + 1;
}

std::filesystem::path make_socket_dir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "seaforce-pil-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw PilError("pil: cannot create a temporary directory for the UART socket: " +
                   std::string(std::strerror(errno)));
  }
  return pattern;
}

int listen_on(const std::filesystem::path& path) {
  const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw PilError("pil: socket(): " + std::string(std::strerror(errno)));
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::string text = path.string();
  if (text.size() >= sizeof address.sun_path) {
    close(fd);
    throw PilError("pil: the socket path is too long: " + text);
  }
  std::memcpy(address.sun_path, text.c_str(), text.size() + 1);
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 ||
      listen(fd, 1) != 0) {
    const std::string why = std::strerror(errno);
    close(fd);
    throw PilError("pil: cannot listen on " + text + ": " + why);
  }
  return fd;
}

std::vector<std::string> qemu_arguments(const QemuSettings& s, const std::filesystem::path& sock) {
  return {s.qemu,
          "-M",
          s.machine,
          "-display",
          "none",
          "-monitor",
          "none",
          "-nodefaults",
          "-kernel",
          s.firmware.string(),
          "-icount",
          "shift=" + std::to_string(s.icount_shift) + ",align=off,sleep=on",
          "-semihosting-config",
          "enable=on,target=native",
          "-chardev",
          "socket,id=uart0,path=" + sock.string(),
          "-serial",
          "chardev:uart0"};
}

pid_t spawn(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // QEMU's own messages go to our stderr; its stdin is closed off.
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error == ENOENT) {
    throw PilError("pil: " + arguments[0] +
                   " not found: the processor-in-the-loop run needs QEMU (Debian's "
                   "qemu-system-arm, installed by scripts/install-deps.sh), or --qemu PATH");
  }
  if (error != 0) {
    throw PilError("pil: cannot start " + arguments[0] + ": " + std::strerror(error));
  }
  return pid;
}

}  // namespace

std::string machine_of_target(const std::string& target) {
  if (target == "m7") return "mps2-an500";
  if (target == "m4") return "mps2-an386";
  throw std::invalid_argument("--target = '" + target +
                              "' is not a target: m7 (Cortex-M7, QEMU mps2-an500) or m4 "
                              "(Cortex-M4, QEMU mps2-an386)");
}

QemuTarget::QemuTarget(const QemuSettings& settings) : settings_(settings) {
  if (!std::filesystem::is_regular_file(settings.firmware)) {
    throw PilError("pil: the firmware " + settings.firmware.string() +
                   " is not a file (build it with the desktop build, or give --firmware)");
  }
  socket_dir_ = make_socket_dir();
  try {
    listener_ = listen_on(socket_dir_ / "uart0");
    pid_ = spawn(qemu_arguments(settings, socket_dir_ / "uart0"));
    const double deadline = now() + settings.start_timeout;
    while (link_ < 0) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        throw PilError("pil: " + settings.qemu + " exited before connecting to the UART (" +
                       (WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                          : std::string("killed by a signal")) +
                       ")");
      }
      pollfd p{listener_, POLLIN, 0};
      if (poll(&p, 1, 100) > 0) link_ = accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC);
      if (link_ < 0 && now() > deadline) {
        throw PilError("pil: " + settings.qemu + " did not connect to the UART within " +
                       std::to_string(settings.start_timeout) + " s");
      }
    }
  } catch (...) {
    release();
    throw;
  }
}

QemuTarget::~QemuTarget() {
  if (!finished_) finish();
  release();
}

void QemuTarget::release() noexcept {
  if (link_ >= 0) close(link_);
  if (listener_ >= 0) close(listener_);
  link_ = listener_ = -1;
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  std::error_code ignored;
  if (!socket_dir_.empty()) std::filesystem::remove_all(socket_dir_, ignored);
  socket_dir_.clear();
}

void QemuTarget::fail(std::string why) {
  if (failure_.empty()) failure_ = std::move(why);
}

bool QemuTarget::read_exact(std::uint8_t* bytes, std::size_t n, double deadline) {
  std::size_t got = 0;
  while (got < n) {
    pollfd p{link_, POLLIN, 0};
    const int ready = poll(&p, 1, millis_until(deadline));
    if (ready == 0) {
      fail("the firmware did not answer within " + std::to_string(settings_.reply_timeout) + " s");
      return false;
    }
    const ssize_t r = ready < 0 ? -1 : read(link_, bytes + got, n - got);
    if (r <= 0) {
      if (r < 0 && errno == EINTR) continue;
      fail("the UART link closed (QEMU ended)");
      return false;
    }
    got += static_cast<std::size_t>(r);
  }
  return true;
}

bool QemuTarget::exchange(std::uint8_t type, std::span<const std::uint8_t> payload,
                          std::uint8_t reply_type, std::vector<std::uint8_t>& reply) {
  if (!failure_.empty() || link_ < 0) return false;
  std::uint8_t frame[SF_PIL_MAX_FRAME];
  const std::size_t n =
      sf_pil_encode(frame, type, payload.data(), static_cast<std::uint16_t>(payload.size()));
  for (std::size_t sent = 0; sent < n;) {
    const ssize_t w = send(link_, frame + sent, n - sent, MSG_NOSIGNAL);
    if (w <= 0) {
      if (w < 0 && errno == EINTR) continue;
      fail("cannot write to the UART link: " + std::string(std::strerror(errno)));
      return false;
    }
    sent += static_cast<std::size_t>(w);
  }
  const double deadline = now() + settings_.reply_timeout;
  std::uint8_t header[SF_PIL_HEADER_SIZE];
  if (!read_exact(header, sizeof header, deadline)) return false;
  const std::uint16_t length = sf_pil_get_u16(header + 3);
  if (header[0] != SF_PIL_SYNC0 || header[1] != SF_PIL_SYNC1 || header[2] != reply_type ||
      length > SF_PIL_MAX_PAYLOAD) {
    fail("the firmware's reply is not a '" + std::string(1, static_cast<char>(reply_type)) +
         "' frame");
    return false;
  }
  std::uint8_t rest[SF_PIL_MAX_PAYLOAD + SF_PIL_CRC_SIZE];
  if (!read_exact(rest, length + SF_PIL_CRC_SIZE, deadline)) return false;
  std::uint8_t checked[3 + SF_PIL_MAX_PAYLOAD];
  std::memcpy(checked, header + 2, 3);
  std::memcpy(checked + 3, rest, length);
  if (sf_pil_get_u32(rest + length) != sf_pil_crc32(checked, 3u + length)) {
    fail("the firmware's reply failed its CRC");
    return false;
  }
  reply.assign(rest, rest + length);
  return true;
}

int QemuTarget::finish() {
  finished_ = true;
  if (pid_ <= 0) return -1;
  if (link_ >= 0 && failure_.empty()) {
    std::uint8_t frame[SF_PIL_HEADER_SIZE + SF_PIL_CRC_SIZE];
    const std::size_t n = sf_pil_encode(frame, SF_PIL_EXIT, nullptr, 0);
    (void)!send(link_, frame, n, MSG_NOSIGNAL);
  }
  // The firmware ends the emulation itself on the exit frame; one that does not is killed.
  const double deadline = now() + 2.0;
  while (now() < deadline) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    usleep(10000);
  }
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
  return -1;
}

}  // namespace seaforce::pil
