#pragma once
/// Typed access to the law Parameters a ControllerConfig holds, for tests:
///   ism(s.controller).switching_gain = 0.2;   // std::bad_variant_access for another law

#include "seaforce/control/controller_config.hpp"

namespace seaforce::testing {

using SmParameters = SlidingModeController::Parameters;
using IsmParameters = IntegralSlidingModeController::Parameters;
using StwParameters = SuperTwistingController::Parameters;
using PidParameters = PassivePidController::Parameters;
using AdaptiveParameters = AdaptiveController::Parameters;

inline SmParameters& sm(ControllerConfig& c) { return c.parameters<SmParameters>(); }
inline const SmParameters& sm(const ControllerConfig& c) { return c.parameters<SmParameters>(); }
inline IsmParameters& ism(ControllerConfig& c) { return c.parameters<IsmParameters>(); }
inline const IsmParameters& ism(const ControllerConfig& c) { return c.parameters<IsmParameters>(); }
inline StwParameters& stw(ControllerConfig& c) { return c.parameters<StwParameters>(); }
inline PidParameters& pid(ControllerConfig& c) { return c.parameters<PidParameters>(); }
inline const PidParameters& pid(const ControllerConfig& c) { return c.parameters<PidParameters>(); }
inline AdaptiveParameters& adaptive(ControllerConfig& c) {
  return c.parameters<AdaptiveParameters>();
}
inline const AdaptiveParameters& adaptive(const ControllerConfig& c) {
  return c.parameters<AdaptiveParameters>();
}

}  // namespace seaforce::testing
