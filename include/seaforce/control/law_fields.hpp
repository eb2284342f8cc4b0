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
/// The PD gains on the torque error e_p = tau_d - tau_s of the passive PID and the DOB.
inline constexpr FieldSpec kProportionalGain{"", closed(0.0, 1.0e3),
                                             "proportional gain P on the torque error"};
inline constexpr FieldSpec kDerivativeGain{"s", closed(0.0, 10.0),
                                           "derivative gain D on the torque-error rate"};
inline constexpr FieldSpec kSwitchingGain{"Nm", closed(0.0, 100.0),
                                          "switching gain g (Table 2's k: 0.5 Nm; ERRATA 3)"};
inline constexpr FieldSpec kBoundaryLayer{"Nm/s", positive(1.0e9), "boundary layer Phi of Eq. (7)"};
inline constexpr FieldSpec kResetThreshold{
    "Nm/s", positive(1.0e9), "w_th: re-initialise the integral (Eq. (20)) when |w| exceeds it"};
inline constexpr FieldSpec kReinitialize{
    "", {}, "apply Eq. (20) at start and whenever |w| > reset_threshold"};
inline constexpr FieldSpec kAccelerationFeedforward{
    "", {}, "include the + J_m theta_h'' estimate of Eqs. (14), (19)"};

/// The fields every law declares first: its nominal model and its torque limit.
template <class V, class P>
void visit_nominal_and_limit(V& v, P& p) {
  v.section("nominal", p.nominal);
  v.field("torque_limit", p.torque_limit, kTorqueLimit);
}

/// The first fields of the laws on the integral surface (18), ISM and STW: the common ones and
/// the surface gains.
template <class V, class P>
void visit_integral_surface(V& v, P& p) {
  visit_nominal_and_limit(v, p);
  v.field("lambda1", p.lambda1, kLambda1);
  v.field("lambda2", p.lambda2, kLambda2);
}

/// The last fields of the laws on the integral surface: the re-initialisation (20) and the
/// acceleration feed-forward of (19).
template <class V, class P>
void visit_surface_reset(V& v, P& p) {
  v.field("reset_threshold", p.reset_threshold, kResetThreshold);
  v.field("reinitialize", p.reinitialize, kReinitialize);
  v.field("acceleration_feedforward", p.acceleration_feedforward, kAccelerationFeedforward);
}

/// State fields the sliding-mode laws share (a State declares no range).
inline constexpr FieldSpec kSlidingVariable{"Nm/s", {}, "last sliding variable w"};
inline constexpr FieldSpec kEquivalentControl{"Nm", {}, "last equivalent control tau_eq"};

}  // namespace seaforce::law_fields

namespace seaforce::law_fields {

/// The control period dt every law and building block is configured with [s].
inline constexpr FieldSpec kControlPeriod{"s", positive(0.1), "control period"};
/// The highest frequency a bandwidth or a resonator may be given [Hz].
inline constexpr double kMaxFrequency = 1.0e3;

}  // namespace seaforce::law_fields
