#include "interrupt_cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>

namespace seaforce::cli {
namespace {

constexpr std::size_t kSlots = 16;
constexpr std::size_t kPathBytes = 4096;
constexpr int kMaxDepth = 4;

struct Slot {
  std::atomic<bool> used{false};   // claimed by a registration
  std::atomic<bool> armed{false};  // path is complete: the handler may remove it
  char path[kPathBytes];
};

std::array<Slot, kSlots> g_slots;

// The entries of getdents64(2); declared here because glibc has no wrapper for it.
struct LinuxDirent64 {
  ino64_t d_ino;
  off64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];
};

bool is_dot(const char* name) {
  return name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'));
}

// Removes what directory `fd` holds; async-signal-safe.
void remove_contents(int fd, int depth) {
  alignas(LinuxDirent64) char buffer[4096];
  for (;;) {
    const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof(buffer));
    if (n <= 0) return;
    bool removed = false;
    for (long at = 0; at < n;) {
      const auto* entry = reinterpret_cast<const LinuxDirent64*>(buffer + at);
      at += entry->d_reclen;
      if (is_dot(entry->d_name)) continue;
      if (entry->d_type == DT_DIR && depth < kMaxDepth) {
        const int sub = ::openat(fd, entry->d_name, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (sub >= 0) {
          remove_contents(sub, depth + 1);
          ::close(sub);
        }
        if (::unlinkat(fd, entry->d_name, AT_REMOVEDIR) == 0) removed = true;
      } else if (::unlinkat(fd, entry->d_name, 0) == 0) {
        removed = true;
      }
    }
    // Entries were removed under the reader: read again from the start, until a pass removes
    // nothing (only "." and "..", or what cannot be removed, is left).
    if (!removed) return;
    ::lseek(fd, 0, SEEK_SET);
  }
}

void remove_path(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    ::unlink(path);  // a staged file
    return;
  }
  remove_contents(fd, 1);
  ::close(fd);
  ::rmdir(path);
}

extern "C" void remove_staging_and_die(int signal_number) {
  for (Slot& slot : g_slots) {
    if (slot.armed.load(std::memory_order_acquire)) remove_path(slot.path);
  }
  // End by the signal, as without the handler: the shell sees 130 / 143.
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

// Installs the handler for a signal still at its default disposition, once.
void install_handlers() {
  static const bool installed = [] {
    for (const int s : {SIGINT, SIGTERM}) {
      struct sigaction current {};
      if (::sigaction(s, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
      struct sigaction action {};
      action.sa_handler = remove_staging_and_die;
      sigemptyset(&action.sa_mask);
      sigaddset(&action.sa_mask, SIGINT);
      sigaddset(&action.sa_mask, SIGTERM);
      ::sigaction(s, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

}  // namespace

void InterruptCleanup::arm(const std::filesystem::path& staging) {
  release();
  const std::string& text = staging.native();
  if (text.size() >= kPathBytes) return;
  install_handlers();
  for (std::size_t i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (!g_slots[i].used.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
    g_slots[i].armed.store(true, std::memory_order_release);
    slot_ = static_cast<std::ptrdiff_t>(i);
    return;
  }
}

void InterruptCleanup::release() noexcept {
  if (slot_ < 0) return;
  Slot& slot = g_slots[static_cast<std::size_t>(slot_)];
  slot.armed.store(false, std::memory_order_release);
  slot.used.store(false, std::memory_order_release);
  slot_ = -1;
}

}  // namespace seaforce::cli
