#pragma once
/// Single-input single-output linear state-space models, continuous and discrete, and the exact
/// zero-order-hold discretisation that links them.
///
///   x' = A x + B u,        y = C x + D u                     (StateSpace)
///   x[n+1] = Ad x[n] + Bd u[n],  y[n] = C x[n] + D u[n]      (DiscreteStateSpace)
///
/// with Ad = exp(A T) and Bd = integral_0^T exp(A t) dt B, both read off the exponential of the
/// augmented matrix [[A, B], [0, 0]] T: the discrete model is exact when u is held constant over
/// each period T, as a digital controller's output is.
///
///   DiscreteStateSpace d = discretize_zoh(realize(tf), 1.0 / 3000.0);
///   std::vector<double> y = simulate(d, u);

#include <cstddef>
#include <span>
#include <vector>

#include "seaforce/analysis/dense_matrix.hpp"

namespace seaforce {

struct StateSpace {
  DenseMatrix a;          ///< n x n
  std::vector<double> b;  ///< n
  std::vector<double> c;  ///< n
  double d = 0.0;         ///< direct feed-through

  [[nodiscard]] std::size_t order() const noexcept { return b.size(); }
};

struct DiscreteStateSpace {
  DenseMatrix a;             ///< Ad, n x n
  std::vector<double> b;     ///< Bd, n
  std::vector<double> c;     ///< n
  double d = 0.0;            ///< direct feed-through
  double sample_time = 0.0;  ///< T [s]

  [[nodiscard]] std::size_t order() const noexcept { return b.size(); }
};

/// Exact zero-order-hold discretisation. Throws ConfigError for inconsistent dimensions or a
/// sample time that is not positive and finite.
[[nodiscard]] DiscreteStateSpace discretize_zoh(const StateSpace& model, double sample_time);

/// The response y[n] to u[n], n = 0 .. size-1, from a zero initial state.
[[nodiscard]] std::vector<double> simulate(const DiscreteStateSpace& model,
                                           std::span<const double> input);

}  // namespace seaforce
