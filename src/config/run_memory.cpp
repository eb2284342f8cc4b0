#include "seaforce/config/run_memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce {

std::uint64_t trace_row_bytes() noexcept {
  return Trace::kDoubleColumns * sizeof(double) + sizeof(std::uint16_t);
}

std::uint64_t trace_bytes(const Scenario& scenario) noexcept {
  return static_cast<std::uint64_t>(scenario.sim.control_steps()) * trace_row_bytes();
}

namespace {

// What the physical memory can give: MemAvailable, else the free pages.
std::optional<std::uint64_t> available_physical_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    std::istringstream fields(line);
    std::string key;
    std::uint64_t kib = 0;
    if (fields >> key >> kib && key == "MemAvailable:") return kib * 1024;
  }
  const long pages = ::sysconf(_SC_AVPHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page_size > 0) {
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
  }
  return std::nullopt;
}

// What the address-space limit (`ulimit -v`, RLIMIT_AS) leaves this process: the limit less the
// virtual memory it maps now (/proc/self/statm); nullopt without a limit.
std::optional<std::uint64_t> address_space_headroom_bytes() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return std::nullopt;
  std::ifstream statm("/proc/self/statm");
  std::uint64_t mapped_pages = 0;
  const long page_size = ::sysconf(_SC_PAGESIZE);
  if (!(statm >> mapped_pages) || page_size <= 0) return std::uint64_t{limit.rlim_cur};
  const std::uint64_t mapped = mapped_pages * static_cast<std::uint64_t>(page_size);
  return limit.rlim_cur > mapped ? limit.rlim_cur - mapped : 0;
}

}  // namespace

std::optional<std::uint64_t> available_memory_bytes() {
  const std::optional<std::uint64_t> physical = available_physical_bytes();
  const std::optional<std::uint64_t> headroom = address_space_headroom_bytes();
  if (physical && headroom) return std::min(*physical, *headroom);
  return physical ? physical : headroom;
}

std::string memory_size_text(std::uint64_t bytes) {
  constexpr std::uint64_t kKiB = 1024;
  if (bytes >= kKiB * kKiB * kKiB) return std::to_string(bytes / (kKiB * kKiB * kKiB)) + " GiB";
  if (bytes >= kKiB * kKiB) return std::to_string(bytes / (kKiB * kKiB)) + " MiB";
  if (bytes >= kKiB) return std::to_string(bytes / kKiB) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::optional<std::string> memory_shortfall(const Scenario& scenario, std::size_t runs_at_once,
                                            std::uint64_t available, std::string_view what) {
  const std::uint64_t one = trace_bytes(scenario);
  const std::uint64_t needed = one * runs_at_once;
  if (needed <= available) return std::nullopt;
  std::string message = std::string(what) + " needs " + memory_size_text(needed) + " for ";
  message += runs_at_once == 1 ? std::string("its trace")
                               : std::to_string(runs_at_once) + " traces at once, " +
                                     memory_size_text(one) + " each";
  message += " (sim.duration " + format_number(scenario.sim.duration) + " s x sim.control_rate " +
             format_number(scenario.sim.control_rate) +
             " Hz = " + std::to_string(scenario.sim.control_steps()) + " control periods x " +
             std::to_string(trace_row_bytes()) + " bytes), more than the " +
             memory_size_text(available) +
             " of memory available: shorten sim.duration or lower sim.control_rate";
  if (runs_at_once > 1) message += ", or run fewer at once";
  return message;
}

void check_memory_for_runs(const Scenario& scenario, std::size_t runs_at_once,
                           std::string_view what) {
  const std::optional<std::uint64_t> available = available_memory_bytes();
  if (!available) return;
  if (auto problem = memory_shortfall(scenario, runs_at_once, *available, what)) {
    throw ConfigError(*problem);
  }
}

}  // namespace seaforce
