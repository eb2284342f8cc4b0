#pragma once
/// Private to src/analysis: conversions between the public DenseMatrix and Eigen, and the shared
/// argument checks of the analysis functions.

#include <Eigen/Core>
#include <cmath>
#include <span>
#include <string>
#include <string_view>

#include "seaforce/analysis/dense_matrix.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce::detail {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

inline void check_shape(const DenseMatrix& m, std::string_view what) {
  if (m.values.size() != m.rows * m.cols) {
    throw ConfigError(std::string(what) + ": " + std::to_string(m.values.size()) +
                      " values for a " + std::to_string(m.rows) + " x " + std::to_string(m.cols) +
                      " matrix");
  }
}

inline Eigen::MatrixXd to_eigen(const DenseMatrix& m) {
  check_shape(m, "matrix");
  return Eigen::Map<const RowMajorMatrix>(m.values.data(), static_cast<Eigen::Index>(m.rows),
                                          static_cast<Eigen::Index>(m.cols));
}

inline DenseMatrix from_eigen(const Eigen::MatrixXd& e) {
  DenseMatrix m =
      DenseMatrix::zeros(static_cast<std::size_t>(e.rows()), static_cast<std::size_t>(e.cols()));
  Eigen::Map<RowMajorMatrix>(m.values.data(), e.rows(), e.cols()) = e;
  return m;
}

/// Diagonal similarity by powers of two that equalises the off-diagonal row and column norms of
/// a square matrix (Parlett-Reinsch); returns the scaling d, with the result D^-1 A D. Companion
/// matrices of polynomials whose coefficients span many decades need it to keep accuracy in the
/// eigenvalue solver and the matrix exponential. Powers of two: the scaling itself is exact.
inline Eigen::VectorXd balance(Eigen::MatrixXd& a) {
  const double radix = 2.0;
  const Eigen::Index n = a.rows();
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(n);
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double column = 0.0;
      double row = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        column += std::abs(a(j, i));
        row += std::abs(a(i, j));
      }
      if (column == 0.0 || row == 0.0) continue;
      // Column i times f and row i over f: the norms become column f and row / f.
      double f = 1.0;
      while (column * f < row / f / radix) f *= radix;
      while (column * f > row / f * radix) f /= radix;
      if (column * f + row / f < 0.95 * (column + row)) {
        converged = false;
        a.row(i) /= f;
        a.col(i) *= f;
        scale(i) *= f;
      }
    }
  }
  return scale;
}

}  // namespace seaforce::detail
