#pragma once
/// Removing a verb's staging outputs when it is interrupted: OutputDirectory and StagedFile
/// (output_directory.hpp) register their hidden staging path here while it exists, and a
/// SIGINT or SIGTERM removes every registered path before the process ends by that signal, so
/// that Ctrl-C in `seaforce simulate` or `sweep` leaves no `.NAME.seaforce-XXXXXX` with a
/// partial trace beside --out. The handler uses only async-signal-safe calls (open, getdents64,
/// unlinkat, rmdir, signal, raise): it walks the staging tree itself, to a depth of 4.
///
/// The handler is installed for a signal only while its disposition is the default one: a verb
/// that handles SIGINT itself (`seaforce run` stops its loop and writes its report) keeps its
/// own, and removes its staging files on its normal path.

#include <cstddef>
#include <filesystem>

namespace seaforce::cli {

/// A registration: after arm(), the staging path is removed on SIGINT/SIGTERM until it is
/// destroyed or release()d (once the path is committed). Paths of 4 KiB or more, or more than
/// 16 at once, are not registered (nothing is removed for them on a signal).
class InterruptCleanup {
 public:
  InterruptCleanup() = default;
  InterruptCleanup(const InterruptCleanup&) = delete;
  InterruptCleanup& operator=(const InterruptCleanup&) = delete;
  ~InterruptCleanup() { release(); }

  /// Registers the path (a directory, removed with what it holds, or a file).
  void arm(const std::filesystem::path& staging);

  /// The path is no longer removed on a signal (committed, or removed by the caller).
  void release() noexcept;

 private:
  std::ptrdiff_t slot_ = -1;
};

}  // namespace seaforce::cli
