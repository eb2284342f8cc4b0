#pragma once
/// Memory a simulated run needs, estimated before it starts, so that a run too large for the
/// machine is refused with the numbers rather than ending in std::bad_alloc halfway through.
/// The estimate is the trace, which dominates: sim.duration x sim.control_rate rows of
/// Trace::kDoubleColumns doubles and the 16-bit status (sim/trace.hpp).
///
///   check_memory_for_runs(scenario, 1, "the simulation");   // throws ConfigError
///   // "the simulation needs 41 GiB for its trace (3600 s x 100000 Hz = 360000000 control
///   //  periods x 114 bytes), more than the 23 GiB of memory available"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "seaforce/sim/scenario.hpp"

namespace seaforce {

/// Bytes of one trace row: Trace::kDoubleColumns doubles and the status.
[[nodiscard]] std::uint64_t trace_row_bytes() noexcept;
/// Bytes of the trace of one run of the scenario: control_steps() rows.
[[nodiscard]] std::uint64_t trace_bytes(const Scenario& scenario) noexcept;

/// The memory this process can get without swapping: MemAvailable of /proc/meminfo (else the
/// free physical pages, sysconf), and no more than what the address-space limit (`ulimit -v`)
/// leaves beside what the process maps already; nullopt when none of these can be read.
[[nodiscard]] std::optional<std::uint64_t> available_memory_bytes();

/// The refusal for `runs_at_once` simultaneous runs of the scenario when they need more than
/// `available` bytes, or nullopt when they fit. `what` names the work ("the simulation").
[[nodiscard]] std::optional<std::string> memory_shortfall(const Scenario& scenario,
                                                          std::size_t runs_at_once,
                                                          std::uint64_t available,
                                                          std::string_view what);

/// Throws ConfigError with memory_shortfall()'s message when the runs do not fit in the memory
/// available now; does nothing when the available memory cannot be read.
void check_memory_for_runs(const Scenario& scenario, std::size_t runs_at_once,
                           std::string_view what);

/// "41 GiB", "512 MiB", "12 KiB", "100 bytes": the size for messages, rounded down.
[[nodiscard]] std::string memory_size_text(std::uint64_t bytes);

}  // namespace seaforce
