#pragma once
/// The analytic checks that reject a controller configuration without simulating it, for a tuner
/// that should not spend simulations on candidates the linear analysis already condemns:
///
///  - Eq. (17): the equivalent control of the sliding-mode laws (SM: (14), ISM, ILA, ILAR, STW:
///    (19)) closed around the true plant with a pure-inertia human, at the scenario's held and
///    released inertias as its schedule uses them, continuous and sampled (sim.control_rate,
///    sensors.actuation_delay_samples, backward-difference derivative). The loop is the one
///    `seaforce analyze` tabulates: gains from the nominal model, scaled by the loop-gain factor
///    (kt / kt_nom)(k_nom / k) of a mismatched plant (analysis/pd_loop.hpp).
///  - ILAR: the Routh-Hurwitz interval of the resonator gain k_r for the configured damping psi
///    (corrected Eq. (25), analysis/boundary_dynamics.hpp).
///
/// Other controllers (PD, PID, adaptive) have no check here and always pass.
///
///   if (auto why = analytic_rejection(scenario)) skip the candidate: *why says which check failed

#include <optional>
#include <string>

#include "seaforce/sim/scenario.hpp"

namespace seaforce {

/// nullopt when every applicable check passes, else the first failed check with its numbers,
/// e.g. "ILAR k_r bound: controller.resonator.gain = 0.5 outside (-0.05, 0.4248) s/Nm for
/// psi = 0.9". The scenario must be valid (Scenario::validate()).
[[nodiscard]] std::optional<std::string> analytic_rejection(const Scenario& scenario);

}  // namespace seaforce
