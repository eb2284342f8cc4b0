#pragma once
/// The Routh-Hurwitz test: are all roots of a real polynomial in the open left half-plane?
///
/// The Routh array is built from the coefficients; the polynomial is Hurwitz (every root has a
/// negative real part) exactly when the first column has no zero and no sign change. The number
/// of sign changes is the number of roots in the open right half-plane. A zero pivot is replaced
/// by a small positive epsilon and a zero row by the derivative of its auxiliary polynomial (the
/// textbook special cases); both mark the result `regular = false` and never count as stable,
/// since they mean roots on (or symmetric about) the imaginary axis or a singular table.
///
///   routh_hurwitz(Polynomial{{1, 6, 11, 6}}).stable;   // (s+1)(s+2)(s+3): true

#include <vector>

#include "seaforce/analysis/polynomial.hpp"

namespace seaforce {

struct RouthHurwitzResult {
  bool stable = false;   ///< every root strictly in the left half-plane
  bool regular = true;   ///< no zero pivot and no zero row occurred
  int sign_changes = 0;  ///< in the first column: right half-plane roots (exact when regular)
  std::vector<double> first_column;  ///< the Routh array's first column, from s^n down to s^0
};

/// Throws ConfigError for the zero polynomial or non-finite coefficients. A non-zero constant
/// has no roots and is stable.
[[nodiscard]] RouthHurwitzResult routh_hurwitz(const Polynomial& p);

/// routh_hurwitz(p).stable.
[[nodiscard]] bool is_hurwitz(const Polynomial& p);

}  // namespace seaforce
