#pragma once
/// A processor-in-the-loop run: the scenario's closed loop twice, once with the controller on
/// the host and once with the same controller on the emulated microcontroller (QEMU), and what
/// the second one proves (docs/embedded.md):
///
///   PilResult r = run_pil(scenario, settings);    // PilError if the target cannot be run
///   r.report.bit_identical                        // tau_m the same, sample by sample
///   r.report.instructions_max                     // of one update(), measured on the target
///
/// The host configures the controller (validation, resolution, coefficients) and sends the
/// firmware its image (law_image.hpp); the plant, the human and the sensors stay on the host.
/// Both runs start from the same state and see the same reference, so equal commands give
/// equal trajectories: the comparison is of tau_m at every period.

#include <cstdint>
#include <filesystem>
#include <string>

#include "seaforce/c/seaforce_control.h"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/pil/qemu_target.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace seaforce::pil {

struct PilSettings {
  std::string target = "m7";  ///< m7 (Cortex-M7, double FPU) or m4 (Cortex-M4, soft double)
  QemuSettings qemu;          ///< machine is set from target by run_pil()
  /// Iterations of the firmware's two-instruction calibration loop.
  std::uint32_t calibration_iterations = 100000;
};

/// Flash and RAM of a firmware ELF, from its section headers.
struct FirmwareSize {
  std::uint64_t flash_bytes = 0;  ///< code, constants and the initial values of data
  std::uint64_t ram_bytes = 0;    ///< data, zeroed data and the reserved stack
  std::uint64_t stack_bytes = 0;  ///< the reserved stack alone (part of ram_bytes)
};
/// Throws PilError when the file is not a 32-bit little-endian ARM ELF.
[[nodiscard]] FirmwareSize firmware_size(const std::filesystem::path& elf);

struct PilReport {
  std::string target;                     ///< m7 or m4
  std::string machine;                    ///< QEMU's -M
  std::string firmware;                   ///< the ELF run
  std::uint64_t samples = 0;              ///< control periods compared
  std::uint64_t differing_samples = 0;    ///< periods whose tau_m differs in any bit
  double max_abs_tau_m_difference = 0.0;  ///< max |tau_m(target) - tau_m(host)| [Nm]
  bool bit_identical = false;             ///< every tau_m the same, bit for bit, and none missing
  bool target_failed = false;             ///< the firmware stopped answering or refused the image
  std::string failure;                    ///< why, when it did
  double ticks_per_instruction = 0.0;     ///< SysTick ticks per instruction, from calibration
  double timing_overhead_ticks = 0.0;     ///< of an empty timed interval, subtracted
  double instructions_mean = 0.0;         ///< per update()
  double instructions_max = 0.0;          ///< of the slowest update()
  std::uint32_t stack_bytes = 0;          ///< deepest stack an update() used
  FirmwareSize size;
  int qemu_exit_code = -1;  ///< 0 when the firmware ended the emulation itself
};

struct PilResult {
  SimulationResult host;    ///< the run with the controller on the host
  SimulationResult target;  ///< the run with the controller on the emulated MCU
  PilReport report;
};

/// Runs both closed loops. Throws ConfigError for a bad scenario, PilError when QEMU or the
/// firmware cannot be started; a target that stops answering mid-run is reported
/// (target_failed) with the run up to there and zero torque after.
[[nodiscard]] PilResult run_pil(const Scenario& scenario, const PilSettings& settings);

}  // namespace seaforce::pil
