// kExactEvents (model/sea_plant.hpp): a sub-step as a sequence of sliding and stuck phases, each
// integrated exactly for its held input, cut at the friction events.

#include <array>
#include <cmath>
#include <limits>

#include "seaforce/model/sea_plant.hpp"

namespace seaforce {

namespace {

// z = [theta_m, omega_m, theta_h, omega_h, u0, u1]: the state and the held inputs.
using Augmented = std::array<double, 6>;

/// The most Taylor terms of exp(M t) z0; with |M| t < 1 (a sub-step) far fewer are needed.
constexpr int kMaxTerms = 60;
/// The most phases of one sub-step (stop, stick, break away, ...); the last one runs to the
/// sub-step's end without a further cut, a guard against a cycle.
constexpr int kMaxPhases = 16;

/// z(t) = sum_k c_k t^k with c_k = M^k z0 / k!, for t in [0, span], summed to rounding.
class PhaseSolution {
 public:
  PhaseSolution(const PlantMatrix& a, double b_motor, double b_link, const Augmented& z0,
                double span) noexcept {
    // b_motor, b_link: the input columns of Eq. (8), 1/Jm on omega_m and 1/(Jl + J) on omega_h.
    terms_[0] = z0;
    double scale = 0.0;  // the largest |c_k,i| span^k so far
    for (double v : z0) scale = std::fmax(scale, std::fabs(v));
    double power = 1.0;
    count_ = 1;
    for (int k = 1; k < kMaxTerms; ++k) {
      const Augmented& c = terms_[k - 1];
      Augmented next{};
      for (int i = 0; i < 4; ++i) {
        double sum = 0.0;
        for (int j = 0; j < 4; ++j) sum += a[i][j] * c[j];
        next[i] = sum;
      }
      next[1] += b_motor * c[4];
      next[3] += b_link * c[5];
      double largest = 0.0;
      for (double& v : next) {
        v /= k;
        largest = std::fmax(largest, std::fabs(v));
      }
      terms_[k] = next;
      count_ = k + 1;
      power *= span;
      scale = std::fmax(scale, largest * power);
      if (largest * power <= 1.0e-18 * scale) break;
    }
  }

  [[nodiscard]] double component(int i, double t) const noexcept {
    double sum = 0.0;
    for (int k = count_ - 1; k >= 0; --k) sum = sum * t + terms_[k][i];
    return sum;
  }

  /// f(t) = sum_i w_i z_i(t) + offset and f'(t).
  void linear(const std::array<double, 4>& w, double offset, double t, double& f,
              double& slope) const noexcept {
    f = 0.0;
    slope = 0.0;
    for (int k = count_ - 1; k >= 0; --k) {
      const double c =
          w[0] * terms_[k][0] + w[1] * terms_[k][1] + w[2] * terms_[k][2] + w[3] * terms_[k][3];
      slope = slope * t + f;
      f = f * t + c;
    }
    f += offset;
  }

  [[nodiscard]] SeaState state(double t) const noexcept {
    return {component(0, t), component(1, t), component(2, t), component(3, t)};
  }

 private:
  std::array<Augmented, kMaxTerms> terms_;
  int count_ = 0;
};

/// The root of f in [0, span] where f(0) and f(span) differ in sign (or f(span) = 0): Newton's
/// method, falling back to bisection whenever a step would leave the bracket.
double locate_event(const PhaseSolution& z, const std::array<double, 4>& w, double offset,
                    double span) noexcept {
  double f_low = 0.0;
  double slope = 0.0;
  z.linear(w, offset, 0.0, f_low, slope);
  double low = 0.0;
  double high = span;
  double t = span;
  for (int iteration = 0; iteration < 200; ++iteration) {
    double f = 0.0;
    z.linear(w, offset, t, f, slope);
    if (f == 0.0) return t;
    if ((f < 0.0) == (f_low < 0.0)) {
      low = t;
      f_low = f;
    } else {
      high = t;
    }
    if (high - low <= 4.0 * std::numeric_limits<double>::epsilon() * span) break;
    double next = slope != 0.0 ? t - f / slope : low;
    if (!(next > low && next < high)) next = 0.5 * (low + high);
    t = next;
  }
  return high;
}

}  // namespace

void SeaPlant::step_with_events(double tau, const LinkLoad& load, double h) noexcept {
  const double friction = p_.motor_friction;
  if (friction <= 0.0) {
    step_linear(tau, load, h);
    return;
  }
  const double u1 = load.stiffness * load.rest_angle - load.torque;
  const double b_motor = 1.0 / p_.motor_inertia;
  const double b_link = 1.0 / (p_.link_inertia + load.inertia);
  // tau - tau_s of a motor at rest, as a linear function of the state: the torque friction holds.
  const std::array<double, 4> net_weights = {-p_.spring_stiffness, -p_.spring_damping,
                                             p_.spring_stiffness, p_.spring_damping};
  double remaining = h;
  // A phase's series is built only when the phase is cut (rare), and built again rather than
  // kept in a std::optional: the optional's 2.9 kB were zeroed on every sub-step, half the cost
  // of a sub-step without events (perf).
  const auto stuck_phase = [&](const Augmented& z0) {
    return PhaseSolution(plant_system_matrix(p_, load, true), 0.0, b_link, z0, remaining);
  };
  const auto sliding_phase = [&](const Augmented& z0) {
    return PhaseSolution(plant_system_matrix(p_, load, false), b_motor, b_link, z0, remaining);
  };
  for (int phase = 0; remaining > 0.0; ++phase) {
    const bool last_phase = phase + 1 == kMaxPhases;  // no further cut: a guard against a cycle
    double sign;
    if (x_.omega_m == 0.0) {
      const double net = tau - spring_torque(x_);
      if (std::fabs(net) <= friction) {
        // Stuck: the link moves on the stuck system until |tau - tau_s| reaches F_c. A whole
        // sub-step takes the cached map; the series is built only for a cut.
        const SeaState start = x_;
        const Augmented z0{x_.theta_m, 0.0, x_.theta_h, x_.omega_h, tau, u1};
        if (remaining == h) {
          step_stuck(load, h);
        } else {
          const SeaState end = stuck_phase(z0).state(remaining);
          x_.theta_h = end.theta_h;
          x_.omega_h = end.omega_h;
        }
        const double net_end = tau - spring_torque(x_);
        if (std::fabs(net_end) <= friction || last_phase) return;
        x_ = start;
        const PhaseSolution z = stuck_phase(z0);
        sign = net_end > 0.0 ? 1.0 : -1.0;
        const double t = locate_event(z, net_weights, tau - sign * friction, remaining);
        const SeaState at = z.state(t);
        x_.theta_h = at.theta_h;
        x_.omega_h = at.omega_h;
        remaining -= t;
        if (remaining <= 0.0) return;
      } else {
        sign = net > 0.0 ? 1.0 : -1.0;
      }
    } else {
      sign = x_.omega_m > 0.0 ? 1.0 : -1.0;
    }

    // Sliding with this sign: friction is the held torque -sign F_c.
    const double drive = tau - sign * friction;
    const SeaState start = x_;
    const Augmented z0{x_.theta_m, x_.omega_m, x_.theta_h, x_.omega_h, drive, u1};
    if (remaining == h) {
      step_linear(drive, load, h);
    } else {
      x_ = sliding_phase(z0).state(remaining);
    }
    if (sign * x_.omega_m > 0.0 || last_phase) {
      friction_work_ += friction * std::fabs(x_.theta_m - start.theta_m);
      return;
    }
    // The motor stops inside the phase.
    x_ = start;
    const PhaseSolution z = sliding_phase(z0);
    const double t = locate_event(z, {0.0, 1.0, 0.0, 0.0}, 0.0, remaining);
    x_ = z.state(t);
    x_.omega_m = 0.0;
    friction_work_ += friction * std::fabs(x_.theta_m - start.theta_m);
    remaining -= t;
  }
}

}  // namespace seaforce
