#pragma once
/// The emulated microcontroller of a processor-in-the-loop run: QEMU running the PIL firmware
/// (examples/firmware) with its UART0 on a Unix socket that this process listens on.
///
///   QemuTarget target({.machine = "mps2-an500", .firmware = "seaforce_pil_firmware.elf"});
///   std::vector<std::uint8_t> reply;
///   if (!target.exchange(SF_PIL_UPDATE, payload, SF_PIL_UPDATE_REPLY, reply)) { ... }
///
/// QEMU runs with -icount (every instruction advances virtual time by 2^shift ns), so the
/// firmware's SysTick counts instructions, the same number on every run. A QEMU that is not
/// installed, does not start, or does not connect within the timeout is a PilError naming it;
/// a reply that does not come within the reply timeout makes exchange() return false, never
/// hang. The destructor ends the emulation (an exit frame, then SIGKILL after a grace period).

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace seaforce::pil {

/// A PIL run that cannot go on: the emulator is missing, the firmware does not answer, ...
class PilError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct QemuSettings {
  std::string qemu = "qemu-system-arm";  ///< the emulator, found on PATH unless a path
  std::string machine = "mps2-an500";    ///< QEMU's -M: mps2-an500 (M7), mps2-an386 (M4)
  std::filesystem::path firmware;        ///< the ELF to run
  int icount_shift = 7;                  ///< -icount shift: 2^7 ns per instruction
  double start_timeout = 10.0;           ///< QEMU must connect within this [s]
  double reply_timeout = 2.0;            ///< each reply must arrive within this [s]
};

class QemuTarget {
 public:
  explicit QemuTarget(const QemuSettings& settings);
  ~QemuTarget();
  QemuTarget(const QemuTarget&) = delete;
  QemuTarget& operator=(const QemuTarget&) = delete;

  /// Sends one frame and waits for the reply of the expected type (its payload in `reply`).
  /// False on a timeout, a closed link or a reply of another type: the target is then
  /// considered dead and every later exchange fails at once.
  [[nodiscard]] bool exchange(std::uint8_t type, std::span<const std::uint8_t> payload,
                              std::uint8_t reply_type, std::vector<std::uint8_t>& reply);
  /// Why the last exchange failed ("" while none has).
  [[nodiscard]] const std::string& failure() const noexcept { return failure_; }
  /// Sends the exit frame and waits for QEMU's exit code (-1 if it had to be killed).
  int finish();

 private:
  bool read_exact(std::uint8_t* bytes, std::size_t n, double deadline);
  void fail(std::string why);
  /// Closes the sockets, kills QEMU if it still runs, removes the socket's directory.
  void release() noexcept;

  QemuSettings settings_;
  std::filesystem::path socket_dir_;
  int listener_ = -1;
  int link_ = -1;
  pid_t pid_ = -1;
  std::string failure_;
  bool finished_ = false;
};

/// The QEMU machine of a target name: "m7" -> mps2-an500, "m4" -> mps2-an386. Throws
/// std::invalid_argument naming the allowed names.
[[nodiscard]] std::string machine_of_target(const std::string& target);

}  // namespace seaforce::pil
