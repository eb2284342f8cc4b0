#pragma once
/// Boundary functions h(w) replacing sign(w) in u = tau_eq - g h(w), Eq. (5).
///   SignBoundary:   h = sign(w)                                   (SM, ISM)
///   LinearBoundary: h = sign(w) if |w| > Phi, w / Phi otherwise    Eq. (7) (ILA)
/// The resonator variant of Eq. (21) (ILAR) adds k_r R(s) w inside the boundary; it has state and
/// lives in IntegralSlidingModeController with Resonator.

#include <cstdint>

#include "seaforce/core/field_spec.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

enum class BoundaryKind : std::uint8_t {
  kSign,             ///< sign(w): ISM
  kLinear,           ///< Eq. (7): ILA
  kLinearResonator,  ///< Eq. (21): ILAR
};

struct SignBoundary {
  [[nodiscard]] constexpr double operator()(double w) const noexcept { return sign(w); }
};

class LinearBoundary {
 public:
  /// boundary_layer: Phi [Nm/s], > 0 (validated by the owning controller).
  constexpr explicit LinearBoundary(double boundary_layer = 20.0) noexcept
      : boundary_layer_(boundary_layer), inverse_(1.0 / boundary_layer) {}

  /// Eq. (7). NaN maps to 0 (no switching effort from a meaningless surface).
  [[nodiscard]] constexpr double operator()(double w) const noexcept {
    if (w > boundary_layer_) return 1.0;
    if (w < -boundary_layer_) return -1.0;
    if (!(w == w)) return 0.0;
    return w * inverse_;
  }
  /// |w| <= Phi
  [[nodiscard]] constexpr bool inside(double w) const noexcept {
    return w <= boundary_layer_ && w >= -boundary_layer_;
  }
  /// Phi sat(w / Phi): w clipped to the boundary layer [Nm/s].
  [[nodiscard]] constexpr double clip(double w) const noexcept {
    if (w > boundary_layer_) return boundary_layer_;
    if (w < -boundary_layer_) return -boundary_layer_;
    if (!(w == w)) return 0.0;
    return w;
  }
  [[nodiscard]] constexpr double boundary_layer() const noexcept { return boundary_layer_; }

  /// The configured numbers, for law_image.hpp (a target restores them instead of configuring).
  template <class V>
  void visit_configuration(V& v) {
    v.field("boundary_layer", boundary_layer_, {"Nm/s", {}, "Phi"});
    v.field("inverse", inverse_, {"s/Nm", {}, "1 / Phi"});
  }

 private:
  double boundary_layer_;
  double inverse_;  ///< 1 / Phi: a multiplication on the real-time path instead of a division
};

}  // namespace seaforce
