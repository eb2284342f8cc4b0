#include "seaforce/analysis/state_space.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include "eigen_bridge.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {

void check_dimensions(const DenseMatrix& a, const std::vector<double>& b,
                      const std::vector<double>& c, const char* what) {
  detail::check_shape(a, what);
  if (!a.is_square() || a.rows != b.size() || c.size() != b.size()) {
    throw ConfigError(std::string(what) + ": A must be n x n with B and C of n entries (A is " +
                      std::to_string(a.rows) + " x " + std::to_string(a.cols) + ", B has " +
                      std::to_string(b.size()) + ", C has " + std::to_string(c.size()) + ")");
  }
}

}  // namespace

DiscreteStateSpace discretize_zoh(const StateSpace& model, double sample_time) {
  check_dimensions(model.a, model.b, model.c, "discretize_zoh");
  Validator("discretize_zoh").positive("sample_time", sample_time, 1.0e6, "s").throw_if_invalid();
  const auto n = static_cast<Eigen::Index>(model.order());
  // exp([[A, B], [0, 0]] T) = [[Ad, Bd], [0, 1]].
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 1, n + 1);
  augmented.topLeftCorner(n, n) = detail::to_eigen(model.a);
  for (Eigen::Index i = 0; i < n; ++i) augmented(i, n) = model.b[static_cast<std::size_t>(i)];
  const Eigen::MatrixXd e = (augmented * sample_time).exp();

  DiscreteStateSpace d;
  d.a = detail::from_eigen(e.topLeftCorner(n, n));
  d.b.resize(model.order());
  for (Eigen::Index i = 0; i < n; ++i) d.b[static_cast<std::size_t>(i)] = e(i, n);
  d.c = model.c;
  d.d = model.d;
  d.sample_time = sample_time;
  return d;
}

std::vector<double> simulate(const DiscreteStateSpace& model, std::span<const double> input) {
  check_dimensions(model.a, model.b, model.c, "simulate");
  const std::size_t n = model.order();
  std::vector<double> x(n, 0.0);
  std::vector<double> next(n, 0.0);
  std::vector<double> y;
  y.reserve(input.size());
  for (double u : input) {
    double out = model.d * u;
    for (std::size_t i = 0; i < n; ++i) out += model.c[i] * x[i];
    y.push_back(out);
    for (std::size_t r = 0; r < n; ++r) {
      double acc = model.b[r] * u;
      for (std::size_t k = 0; k < n; ++k) acc += model.a(r, k) * x[k];
      next[r] = acc;
    }
    x.swap(next);
  }
  return y;
}

}  // namespace seaforce
