#pragma once
/// The declarations of the quantities several laws share, so that `lambda1` or `torque_limit`
/// has one name, unit, range and description whichever law declares it in its visit().

#include "seaforce/core/field_spec.hpp"

namespace seaforce::law_fields {

inline constexpr FieldSpec kTorqueLimit{"Nm", positive(1.0e3), "|tau_m| <= torque_limit"};
inline constexpr FieldSpec kLambda1{
    "rad/s", positive(1.0e5).or_auto(),
    "surface gain lambda1 of Eqs. (12), (18); auto = 2 sqrt(lambda2), with SM's lambda2 = k/J_m "
    "(critical damping, ERRATA 2)"};
inline constexpr FieldSpec kLambda2{
    "rad^2/s^2", positive(1.0e10).or_auto(),
    "surface gain lambda2 of Eq. (18); auto = k/J_m (k_p = 0, Appendix A)"};
inline constexpr FieldSpec kSwitchingGain{"Nm", closed(0.0, 100.0),
                                          "switching gain g (Table 2's k: 0.5 Nm; ERRATA 3)"};
inline constexpr FieldSpec kBoundaryLayer{"Nm/s", positive(1.0e9), "boundary layer Phi of Eq. (7)"};
inline constexpr FieldSpec kResetThreshold{
    "Nm/s", positive(1.0e9), "w_th: re-initialise the integral (Eq. (20)) when |w| exceeds it"};
inline constexpr FieldSpec kReinitialize{
    "", {}, "apply Eq. (20) at start and whenever |w| > reset_threshold"};
inline constexpr FieldSpec kAccelerationFeedforward{
    "", {}, "include the + J_m theta_h'' estimate of Eqs. (14), (19)"};

}  // namespace seaforce::law_fields

namespace seaforce::law_fields {

/// The control period dt every law and building block is configured with [s].
inline constexpr FieldSpec kControlPeriod{"s", positive(0.1), "control period"};
/// The highest frequency a bandwidth or a resonator may be given [Hz].
inline constexpr double kMaxFrequency = 1.0e3;

}  // namespace seaforce::law_fields
