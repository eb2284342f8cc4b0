#include "seaforce/analysis/dense_matrix.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <unsupported/Eigen/MatrixFunctions>

#include "eigen_bridge.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

DenseMatrix DenseMatrix::zeros(std::size_t row_count, std::size_t col_count) {
  return DenseMatrix{row_count, col_count, std::vector<double>(row_count * col_count, 0.0)};
}

DenseMatrix DenseMatrix::identity(std::size_t n) {
  DenseMatrix m = zeros(n, n);
  for (std::size_t i = 0; i < n; ++i) m(i, i) = 1.0;
  return m;
}

std::vector<std::complex<double>> eigenvalues(const DenseMatrix& m) {
  detail::check_shape(m, "eigenvalues");
  if (!m.is_square()) throw ConfigError("eigenvalues: the matrix is not square");
  if (m.rows == 0) return {};
  for (double v : m.values) {
    if (!is_finite(v)) throw ConfigError("eigenvalues: the matrix has non-finite entries");
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(detail::to_eigen(m), false);
  if (solver.info() != Eigen::Success)
    throw ConfigError("eigenvalues: the solver did not converge");
  std::vector<std::complex<double>> result(solver.eigenvalues().begin(),
                                           solver.eigenvalues().end());
  std::sort(result.begin(), result.end(), [](auto x, auto y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return result;
}

double spectral_radius(const DenseMatrix& m) {
  double radius = 0.0;
  for (const auto& lambda : eigenvalues(m)) radius = std::max(radius, std::abs(lambda));
  return radius;
}

DenseMatrix matrix_exponential(const DenseMatrix& m) {
  detail::check_shape(m, "matrix_exponential");
  if (!m.is_square()) throw ConfigError("matrix_exponential: the matrix is not square");
  if (m.rows == 0) return m;
  const Eigen::MatrixXd e = detail::to_eigen(m).exp();
  return detail::from_eigen(e);
}

std::vector<double> multiply(const DenseMatrix& m, const std::vector<double>& v) {
  detail::check_shape(m, "multiply");
  if (v.size() != m.cols) throw ConfigError("multiply: the vector does not match the matrix");
  std::vector<double> out(m.rows, 0.0);
  for (std::size_t r = 0; r < m.rows; ++r) {
    for (std::size_t c = 0; c < m.cols; ++c) out[r] += m(r, c) * v[c];
  }
  return out;
}

}  // namespace seaforce
