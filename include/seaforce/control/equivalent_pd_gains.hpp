#pragma once
/// The PD on the torque error that a law closes the force loop with, the k_p and k_d of
/// Eq. (17): its margins against the human's inertia (analysis/pd_loop.hpp, `seaforce analyze`)
/// are those of this PD on the SEA. Each law reports its own from its configured parameters
/// (equivalent_pd_gains() of the controller); a law whose feedback is not a fixed PD says why.

#include <string_view>

#include "seaforce/core/numeric.hpp"

namespace seaforce {

struct EquivalentPdGains {
  bool defined = false;     ///< false: Eq. (17) does not apply to the law (see reason)
  double k_p = kNaN;        ///< on the torque error [-]
  double k_d = kNaN;        ///< on its rate [s]
  std::string_view law;     ///< what the PD is, e.g. "equivalent control (19)"
  std::string_view reason;  ///< why there is none, when !defined
};

/// A law with a fixed PD.
[[nodiscard]] constexpr EquivalentPdGains fixed_pd(double k_p, double k_d,
                                                   std::string_view law) noexcept {
  return {true, k_p, k_d, law, {}};
}
/// A law without one.
[[nodiscard]] constexpr EquivalentPdGains no_fixed_pd(std::string_view reason) noexcept {
  return {false, kNaN, kNaN, {}, reason};
}

}  // namespace seaforce
