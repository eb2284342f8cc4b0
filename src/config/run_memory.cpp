#include "seaforce/config/run_memory.hpp"

#include <unistd.h>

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

std::optional<std::uint64_t> available_memory_bytes() {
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
