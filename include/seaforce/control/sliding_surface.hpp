#pragma once
/// Standard sliding surface, Eq. (12) (Eq. (3) for n = 2):
///   w = e' + lambda e,   e = tau_s - tau_d.
/// Sliding on w = 0 gives the first-order error dynamics e' = -lambda e, reached only after a
/// reaching phase whose duration depends on the disturbance (Section 5, Fig. 10).

namespace seaforce {

class SlidingSurface {
 public:
  SlidingSurface() = default;
  /// lambda [rad/s], > 0 (validated by the owning controller).
  explicit SlidingSurface(double lambda) noexcept : lambda_(lambda) {}

  /// w [Nm/s] from e [Nm] and e' [Nm/s].
  [[nodiscard]] double evaluate(double e, double e_dot) const noexcept {
    return e_dot + lambda_ * e;
  }
  [[nodiscard]] double lambda() const noexcept { return lambda_; }

  /// The configured numbers, for law_image.hpp (a target restores them instead of configuring).
  template <class V>
  void visit_configuration(V& v) {
    v.field("lambda", lambda_, {"rad/s", {}, "lambda of Eq. (12)"});
  }

 private:
  double lambda_ = 1.0;
};

}  // namespace seaforce
