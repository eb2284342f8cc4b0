#pragma once
/// The SEA of Eq. (8) with the effects the prototype adds (ERRATA 12):
///
///   Jm theta_m''        = tau_motor - tau_s - b_m theta_m' - F_c sign(theta_m')
///   (Jl + J) theta_h''  = tau_s - tau_load - b_l theta_h'
///   tau_s               = k (theta_m - theta_h) + d_s (theta_m' - theta_h')
///   tau_load            = K (theta_h - r) + B theta_h' + T          (LinkLoad, one per sub-step)
///
/// Integration of one sub-step of length h:
///  1. The smooth part is linear, x' = A x + B u with u = [tau_motor, K r - T] held, so one
///     step of any one-step method is an affine map x+ = x + D x + G u:
///       kRk4:   classical RK4, which for a linear system is exactly
///               x+ = x + S (A x + B u),  S = h (I + hA/2 + (hA)^2/6 + (hA)^3/24)
///       kExact: zero-order-hold discretisation, D = exp(hA) - I, G = A^-1 (exp(hA) - I) B
///               (from one matrix exponential of the augmented matrix).
///     D and G depend only on the load impedance (K, B, J) and h, so they are cached (4 entries:
///     held, released and in-contact impedances keep theirs) and recomputed only on a change,
///     e.g. during a release ramp. A sub-step then costs one 4x4 matrix-vector product instead
///     of four dependent RK4 stages; the arithmetic is RK4's, in another order.
///  2. Coulomb friction is applied as a velocity impulse of at most F_c h / Jm that opposes the
///     motor velocity and can stop it but never reverse it. Sliding (the impulse does not reach
///     zero velocity): the motor angle is corrected by half the impulse times h, the effect of a
///     friction torque acting over the whole sub-step. Sticking (it would overshoot zero): the
///     velocity is set to 0 and the angle to the trapezoid theta_m0 + h omega_m0 / 2, so a stuck
///     motor does not creep. A motor at rest whose net torque |tau_motor - tau_s| is within F_c
///     stays stuck for the whole sub-step: only the link is integrated, by the same integrator
///     with the motor rows of A and B zeroed (a second cache of maps).
/// kExactEvents treats Coulomb friction as the torque -F_c sign(theta_m') it is, exactly: while
/// the motor slides with sign s, F_c enters the zero-order hold as an input (tau_motor - s F_c),
/// and a sub-step is cut at its events, located on the exact solution of the current phase:
///  - a stop, omega_m(t) = 0: from there the motor sticks if |tau_motor - tau_s| <= F_c, else it
///    slides in the direction of that net torque;
///  - a breakaway of a stuck motor, |tau_motor - tau_s(t)| = F_c (the link moves on while the
///    motor is held, so tau_s changes within the sub-step).
/// An event's instant is the root of a scalar component of z(t) = exp(M t) z0 (M the augmented
/// matrix [[A, B], [0, 0]], z0 = [x, u]), evaluated as the Taylor series of exp(M t) z0 summed to
/// rounding (sub-steps have |M| t well below 1), found by Newton's method kept inside the bracket
/// the phase's end point gives. A phase that does not end in an event uses the cached map. The
/// friction work F_c |delta theta_m| of every sliding phase is counted (friction_work()), so
/// the energy balance closes to rounding. Assumed: at most one event of each kind between the
/// start and the end of a phase (a stop and a restart inside one phase, 83 us, would need a
/// mode far faster than the plant's).
/// Why not a smooth friction law such as F_c tanh(theta_m' / v_s): with Jm = 4.1e-4 kg m^2 and a
/// realistic v_s of 1e-3 rad/s, the term's slope F_c / (v_s Jm) is ~2.4e5 1/s, far beyond RK4's
/// stability limit (about 2.8 / h) at h = 83 us, and softening v_s enough to be stable turns the
/// stiction of the prototype into viscous creep. The impulse is exact for a constant net torque
/// and well posed at any step size.
///
///   SeaPlant plant(parameters);               // validates, throws ConfigError
///   plant.reset({});
///   plant.step(tau_delivered, load, h);       // real-time safe, no allocation
///   double tau_s = plant.spring_torque();

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "seaforce/core/numeric.hpp"
#include "seaforce/model/link_load.hpp"
#include "seaforce/model/plant_integration.hpp"
#include "seaforce/model/sea_parameters.hpp"
#include "seaforce/model/sea_state.hpp"

namespace seaforce {

/// The matrix A of the smooth part x' = A x + B u of a sub-step, x = [theta_m, omega_m, theta_h,
/// omega_h], for a load impedance (its stiffness, damping and inertia). With motor_stuck the
/// motor rows are zero: Coulomb friction holds theta_m and only the link moves. The integrators
/// and the stability check of plant_stability.hpp use this one definition.
using PlantMatrix = std::array<std::array<double, 4>, 4>;
[[nodiscard]] PlantMatrix plant_system_matrix(const SeaParameters& parameters, const LinkLoad& load,
                                              bool motor_stuck) noexcept;

class SeaPlant {
 public:
  explicit SeaPlant(const SeaParameters& parameters,
                    PlantIntegrator integrator = PlantIntegrator::kRk4);

  /// Sets the state; `load` is the load assumed for link_acceleration() until the first step.
  void reset(const SeaState& state, const LinkLoad& load = {}) noexcept;

  /// One sub-step of length h [s] with the motor torque and the load held. The torque is clamped
  /// to motor_torque_limit (NaN gives zero): the drive cannot exceed it whatever the caller asks.
  [[gnu::always_inline]] void step(double motor_torque_delivered, const LinkLoad& load,
                                   double h) noexcept {
    step_clamped(clamp_symmetric(motor_torque_delivered, p_.motor_torque_limit), load, h);
  }
  /// `substeps` step()s of length h with this motor torque, the load of sub-step i being
  /// load_at(i, state()) (called once per sub-step, in order): the same results as the step()
  /// calls, with the torque clamped once for all of them.
  template <class LoadAt>
  [[gnu::always_inline]] void step_substeps(double motor_torque_delivered, int substeps, double h,
                                            LoadAt&& load_at) noexcept {
    const double tau = clamp_symmetric(motor_torque_delivered, p_.motor_torque_limit);
    for (int i = 0; i < substeps; ++i) step_clamped(tau, load_at(i, x_), h);
  }

  [[nodiscard]] const SeaState& state() const noexcept { return x_; }
  [[nodiscard]] const SeaParameters& parameters() const noexcept { return p_; }
  [[nodiscard]] PlantIntegrator integrator() const noexcept { return integrator_; }

  /// True spring torque k (theta_m - theta_h) + d_s (theta_m' - theta_h') [Nm].
  [[nodiscard]] double spring_torque() const noexcept { return spring_torque(x_); }
  /// Link acceleration [rad/s^2] at the current state under the last step's torque and load.
  [[nodiscard]] double link_acceleration() const noexcept {
    return link_acceleration(x_, last_torque_, last_load_,
                             1.0 / (p_.link_inertia + last_load_.inertia));
  }
  /// Energy Coulomb friction has dissipated since reset() [J]: counted by kExactEvents, whose
  /// sliding phases are exact; 0 for the other integrators.
  [[nodiscard]] double friction_work() const noexcept { return friction_work_; }
  /// Kinetic energy of motor and link (with the load inertia), spring energy and the energy of
  /// the load's stiffness [J]. Conserved without friction, damping and input.
  [[nodiscard]] double mechanical_energy(const LinkLoad& load) const noexcept;

 private:
  /// The affine map of one sub-step: x+ = x + D x + G u, u = [tau_motor, K r - T], stored by
  /// column (columns[j][i] = D_ij for j < 4, G_i(j-4) for j >= 4) so that the rows pair up in
  /// vector registers without shuffles.
  struct LinearMap {
    double stiffness = kNaN, damping = kNaN, inertia = kNaN, h = kNaN;  // the key
    /// F_c h / Jm: the most Coulomb friction changes the motor velocity in one sub-step (kept
    /// with the map, as it depends on h alone, rather than recomputed at every sub-step).
    double friction_impulse = 0.0;
    alignas(16) double columns[6][4] = {};
  };

  [[nodiscard]] double spring_torque(const SeaState& x) const noexcept {
    return p_.spring_stiffness * (x.theta_m - x.theta_h) +
           p_.spring_damping * (x.omega_m - x.omega_h);
  }
  /// Right-hand side of Eq. (8) for the link; inv_link = 1 / (Jl + J).
  [[nodiscard]] double link_acceleration(const SeaState& x, double, const LinkLoad& load,
                                         double inv_link) const noexcept {
    return (spring_torque(x) - load.stiffness * (x.theta_h - load.rest_angle) -
            (load.damping + p_.link_viscous_friction) * x.omega_h - load.torque) *
           inv_link;
  }

  // Field by field, not as one block copy: the load was just built in scalar registers, and a
  // block copy through 16-byte moves stalls on store forwarding (a quarter of a sub-step's time
  // under perf).
  void remember_load(const LinkLoad& load) noexcept {
    last_load_.stiffness = load.stiffness;
    last_load_.damping = load.damping;
    last_load_.inertia = load.inertia;
    last_load_.rest_angle = load.rest_angle;
    last_load_.torque = load.torque;
  }

  /// step() with the torque already clamped.
  [[gnu::always_inline]] void step_clamped(double tau, const LinkLoad& load, double h) noexcept {
    last_torque_ = tau;
    remember_load(load);
    if (integrator_ == PlantIntegrator::kExactEvents) {
      step_with_events(tau, load, h);
      return;
    }
    const double theta_m0 = x_.theta_m;
    const double omega_m0 = x_.omega_m;
    if (omega_m0 == 0.0 && p_.motor_friction > 0.0 &&
        std::fabs(tau - spring_torque(x_)) <= p_.motor_friction) {
      step_stuck(load, h);
      return;
    }
    const LinearMap& m = step_linear(tau, load, h);
    apply_coulomb_impulse(theta_m0, omega_m0, h, m.friction_impulse);
  }

  /// kExactEvents: one sub-step cut at its friction events (src/model/sea_plant_events.cpp).
  void step_with_events(double tau, const LinkLoad& load, double h) noexcept;

  /// Returns the map it used.
  const LinearMap& step_linear(double tau, const LinkLoad& load, double h) noexcept {
    const LinearMap& m = cache_.find(*this, load, h, false);
    const double u1 = load.stiffness * load.rest_angle - load.torque;
    const double in[6] = {x_.theta_m, x_.omega_m, x_.theta_h, x_.omega_h, tau, u1};
    // Row i sums its six terms left to right, as x_i + (D_i0 x_0 + ... + G_i1 u_1).
    double out[4];
    for (int i = 0; i < 4; ++i) {
      double increment = m.columns[0][i] * in[0];
      for (int j = 1; j < 6; ++j) increment += m.columns[j][i] * in[j];
      out[i] = in[i] + increment;
    }
    x_.theta_m = out[0];
    x_.omega_m = out[1];
    x_.theta_h = out[2];
    x_.omega_h = out[3];
    return m;
  }

  /// The motor is stuck: only the link moves, by the integrator's map of the stuck system.
  void step_stuck(const LinkLoad& load, double h) noexcept {
    const LinearMap& m = stuck_cache_.find(*this, load, h, true);
    const double u1 = load.stiffness * load.rest_angle - load.torque;
    const double x0 = x_.theta_m, x2 = x_.theta_h, x3 = x_.omega_h;
    const auto increment = [&](int i) {
      return m.columns[0][i] * x0 + m.columns[2][i] * x2 + m.columns[3][i] * x3 +
             m.columns[5][i] * u1;
    };
    x_.theta_h = x2 + increment(2);
    x_.omega_h = x3 + increment(3);
  }

  /// max_change: the map's friction_impulse for this h.
  void apply_coulomb_impulse(double theta_m0, double omega_m0, double h,
                             double max_change) noexcept {
    if (p_.motor_friction <= 0.0) return;
    const double w = x_.omega_m;
    if (w > max_change || w < -max_change) {
      // Sliding: friction acted over the whole sub-step.
      const double removed = w > 0.0 ? max_change : -max_change;
      x_.omega_m = w - removed;
      x_.theta_m -= 0.5 * h * removed;
    } else {
      // Stuck by the end of the sub-step: the velocity went from omega_m0 to 0, so the angle
      // moves by the trapezoid; a motor at rest stays exactly where it is.
      x_.omega_m = 0.0;
      x_.theta_m = theta_m0 + 0.5 * h * omega_m0;
    }
  }

  /// Maps for a few load impedances, recomputed on a miss (no allocation).
  struct MapCache {
    std::array<LinearMap, 4> maps{};
    std::size_t last_hit = 0;
    std::size_t next_slot = 0;

    const LinearMap& find(const SeaPlant& plant, const LinkLoad& load, double h,
                          bool motor_stuck) noexcept {
      const LinearMap& last = maps[last_hit];
      if (same_key(last, load, h)) return last;
      for (std::size_t k = 0; k < maps.size(); ++k) {
        if (same_key(maps[k], load, h)) {
          last_hit = k;
          return maps[k];
        }
      }
      last_hit = next_slot;
      next_slot = (next_slot + 1) % maps.size();
      plant.compute_map(load, h, motor_stuck, maps[last_hit]);
      return maps[last_hit];
    }
  };
  void compute_map(const LinkLoad& load, double h, bool motor_stuck, LinearMap& out) const noexcept;
  /// Bitwise equality of the key, four integer compares (an empty slot's NaN key never matches
  /// a finite load; -0 and +0 only cost a recomputation).
  [[nodiscard]] static bool same_key(const LinearMap& m, const LinkLoad& load, double h) noexcept {
    const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
    return ((bits(m.stiffness) ^ bits(load.stiffness)) | (bits(m.damping) ^ bits(load.damping)) |
            (bits(m.inertia) ^ bits(load.inertia)) | (bits(m.h) ^ bits(h))) == 0;
  }

  SeaParameters p_;
  PlantIntegrator integrator_;
  double inv_motor_inertia_;
  SeaState x_;
  double last_torque_ = 0.0;
  LinkLoad last_load_;
  double friction_work_ = 0.0;
  MapCache cache_;        // the motor moves
  MapCache stuck_cache_;  // the motor is held by friction
};

}  // namespace seaforce
