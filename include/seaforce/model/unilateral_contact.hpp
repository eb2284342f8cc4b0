#pragma once
/// The environment's semi-rigid body (the intermittent impact test of Fig. 14): a spring-damper
/// that acts only past `position` on `side` and only pushes.
///
///   p = side (theta_h - position),  f = max(0, k p + d side theta_h')  for p > 0, else 0
///   tau_contact = side f          (tau_load sign convention: it pushes the link back)
///
/// As a LinkLoad for one sub-step it is the linear spring-damper {k, d, rest = position} when
/// the contact pushes at the start of the sub-step and nothing otherwise, so a sub-step never
/// starts with a pulling contact; within one sub-step (83 us, against a ~55 Hz contact mode) the
/// linearisation is accurate.

#include "seaforce/model/human_parameters.hpp"
#include "seaforce/model/link_load.hpp"
#include "seaforce/model/sea_state.hpp"

namespace seaforce {

class UnilateralContact {
 public:
  /// Validates (ConfigError naming contact.<field>).
  explicit UnilateralContact(const ContactParameters& parameters);

  /// Penetration p [rad]; positive inside the body.
  [[nodiscard]] double penetration(double theta_h) const noexcept {
    return side_ * (theta_h - position_);
  }
  /// The pushing force magnitude f >= 0 [Nm].
  [[nodiscard]] double force(double theta_h, double omega_h) const noexcept {
    if (!enabled_) return 0.0;
    const double p = penetration(theta_h);
    if (p <= 0.0) return 0.0;
    const double f = stiffness_ * p + damping_ * side_ * omega_h;
    return f > 0.0 ? f : 0.0;
  }
  /// tau_contact = side f [Nm].
  [[nodiscard]] double torque(const SeaState& s) const noexcept {
    return side_ * force(s.theta_h, s.omega_h);
  }
  /// The load for the sub-step that starts in state s.
  [[nodiscard]] LinkLoad load(const SeaState& s) const noexcept {
    if (force(s.theta_h, s.omega_h) <= 0.0) return {};
    return {stiffness_, damping_, 0.0, position_, 0.0};
  }
  [[nodiscard]] bool enabled() const noexcept { return enabled_; }

 private:
  bool enabled_;
  double position_;
  double side_;
  double stiffness_;
  double damping_;
};

}  // namespace seaforce
