#include "seaforce/pil/pil_run.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

#include "seaforce/c/image_of.hpp"
#include "seaforce/c/seaforce_pil_frame.h"
#include "seaforce/control/law_image.hpp"
#include "seaforce/pil/target_controller.hpp"

namespace seaforce::pil {
namespace {

struct Calibration {
  double ticks_per_instruction = 0.0;
  double overhead_ticks = 0.0;
};

/// Times the firmware's loop of 2 x iterations instructions and an empty interval: the ratio of
/// ticks to instructions that -icount sets, and what timing itself costs.
Calibration calibrate(QemuTarget& target, std::uint32_t iterations) {
  std::uint8_t payload[4];
  sf_pil_put_u32(payload, iterations);
  std::vector<std::uint8_t> reply;
  if (!target.exchange(SF_PIL_CALIBRATE, payload, SF_PIL_CALIBRATE_REPLY, reply) ||
      reply.size() != 8) {
    throw PilError("pil: the firmware did not answer the timing calibration: " + target.failure());
  }
  const double loop = sf_pil_get_u32(reply.data());
  const double empty = sf_pil_get_u32(reply.data() + 4);
  return {(loop - empty) / (2.0 * iterations), empty};
}

void compare(const Trace& host, const Trace& target, PilReport& report) {
  const std::span<const double> a = host.column("tau_m");
  const std::span<const double> b = target.column("tau_m");
  report.samples = a.size();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i >= b.size() || std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) {
      ++report.differing_samples;
    }
    if (i < b.size()) {
      const double d = std::abs(a[i] - b[i]);
      if (!(d <= report.max_abs_tau_m_difference)) report.max_abs_tau_m_difference = d;
    }
  }
  report.bit_identical =
      report.differing_samples == 0 && a.size() == b.size() && !report.target_failed;
}

}  // namespace

PilResult run_pil(const Scenario& scenario, const PilSettings& settings) {
  PilResult result{simulate(scenario), SimulationResult{scenario, Trace{}}, PilReport{}};
  PilReport& report = result.report;
  QemuSettings qemu = settings.qemu;
  qemu.machine = machine_of_target(settings.target);
  report.target = settings.target;
  report.machine = qemu.machine;
  report.firmware = qemu.firmware.string();
  report.size = firmware_size(qemu.firmware);

  QemuTarget target(qemu);
  const Calibration calibration = calibrate(target, settings.calibration_iterations);
  report.ticks_per_instruction = calibration.ticks_per_instruction;
  report.timing_overhead_ticks = calibration.overhead_ticks;

  const AnyController host = make_controller(scenario.controller, scenario.sim.control_period());
  TargetController controller(target, {image_of(host)});
  result.target = simulate_with(scenario, controller);

  const TargetController::State& measured = controller.state();
  report.target_failed = measured.failed;
  report.failure = measured.failure;
  if (measured.updates > 0 && calibration.ticks_per_instruction > 0.0) {
    const double mean_ticks =
        static_cast<double>(measured.ticks_sum) / static_cast<double>(measured.updates);
    report.instructions_mean =
        (mean_ticks - calibration.overhead_ticks) / calibration.ticks_per_instruction;
    report.instructions_max =
        (measured.ticks_max - calibration.overhead_ticks) / calibration.ticks_per_instruction;
  }
  report.stack_bytes = measured.stack_max;
  compare(result.host.trace, result.target.trace, report);
  report.qemu_exit_code = target.finish();
  return result;
}

}  // namespace seaforce::pil
