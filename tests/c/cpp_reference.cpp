// The C++ side of the C ABI test (c_abi_test.c): drives the C++ IntegralSlidingModeController,
// configured from the scenario file as `seaforce simulate --controller ilar` configures it, with
// the fixed input sequence, and writes the bits of every tau_m (16 hex digits a line) for the C
// test to compare with. It also checks that the exported C++ header (seaforce_law.hpp, from
// `seaforce export-firmware`) restores a controller that gives the same bits.
// Usage: seaforce_c_abi_reference SCENARIO.yaml OUT.txt

#include <bit>
#include <cinttypes>
#include <cstdio>
#include <string>
#include <vector>

#include "input_sequence.h"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/integral_sliding_mode_controller.hpp"
#include "seaforce_law.hpp"

namespace {

seaforce::ControllerInput to_cpp(const sf_input& in) {
  return {in.tau_d,   in.tau_d_dot, in.tau_d_ddot, in.theta_m,
          in.theta_h, in.omega_m,   in.omega_h,    in.alpha_h};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  using seaforce::IntegralSlidingModeController;
  const std::vector<std::string> overrides = {"controller.kind=ilar"};
  const seaforce::Scenario scenario = seaforce::load_scenario(argv[1], overrides);
  IntegralSlidingModeController host(
      scenario.controller.parameters<IntegralSlidingModeController::Parameters>(),
      scenario.sim.control_period());
  seaforce::ImageStatus status = seaforce::ImageStatus::kCorrupted;
  seaforce::exported::ExportedController exported =
      seaforce::exported::make_exported_controller(status);
  if (status != seaforce::ImageStatus::kOk) {
    std::fprintf(stderr, "seaforce_law.hpp: the image was refused\n");
    return 1;
  }
  std::FILE* out = std::fopen(argv[2], "w");
  if (out == nullptr) return 1;
  unsigned differ = 0;
  for (std::uint32_t n = 0; n < SF_TEST_SAMPLES; ++n) {
    const seaforce::ControllerInput in = to_cpp(sf_test_input(n));
    const auto bits = std::bit_cast<std::uint64_t>(host.update(in).tau_m);
    if (std::bit_cast<std::uint64_t>(exported.update(in).tau_m) != bits) ++differ;
    std::fprintf(out, "%016" PRIx64 "\n", bits);
  }
  if (std::fclose(out) != 0) return 1;
  std::printf(
      "C++ IntegralSlidingModeController: %u samples written; seaforce_law.hpp's "
      "controller differs in %u\n",
      SF_TEST_SAMPLES, differ);
  return differ == 0 ? 0 : 1;
}
