#pragma once
/// The mechanical state of the SEA of Eq. (8): motor and link (human joint) angles and velocities.

namespace seaforce {

struct SeaState {
  double theta_m = 0.0;  ///< motor angle [rad]
  double omega_m = 0.0;  ///< motor velocity [rad/s]
  double theta_h = 0.0;  ///< link (human joint) angle [rad]
  double omega_h = 0.0;  ///< link velocity [rad/s]
};

}  // namespace seaforce
