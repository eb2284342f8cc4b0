#pragma once
/// A small dense real matrix, row-major, exchanged by the analysis functions.
///
/// It exists so that the public analysis headers stay free of Eigen (compile times, and a plain
/// type that the Python bindings can copy): every computation converts to Eigen inside the .cpp
/// files. Not for the real-time path: it allocates.
///
///   DenseMatrix a = DenseMatrix::zeros(2, 2);
///   a(0, 1) = 1.0;
///   double rho = spectral_radius(a);

#include <complex>
#include <cstddef>
#include <vector>

namespace seaforce {

struct DenseMatrix {
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<double> values;  ///< rows * cols entries, row after row

  [[nodiscard]] static DenseMatrix zeros(std::size_t row_count, std::size_t col_count);
  [[nodiscard]] static DenseMatrix identity(std::size_t n);

  [[nodiscard]] double& operator()(std::size_t row, std::size_t col) {
    return values[row * cols + col];
  }
  [[nodiscard]] double operator()(std::size_t row, std::size_t col) const {
    return values[row * cols + col];
  }
  [[nodiscard]] bool is_square() const noexcept { return rows == cols; }
};

/// Eigenvalues of a square matrix (Eigen::EigenSolver), sorted by real part, then imaginary part.
/// Throws ConfigError if the matrix is not square or its size does not match its values.
[[nodiscard]] std::vector<std::complex<double>> eigenvalues(const DenseMatrix& m);

/// max |eigenvalue|: below one for a stable discrete-time state matrix.
[[nodiscard]] double spectral_radius(const DenseMatrix& m);

/// exp(m) by scaling and squaring with Pade approximants (Eigen's MatrixFunctions module).
[[nodiscard]] DenseMatrix matrix_exponential(const DenseMatrix& m);

/// m * v for a vector of cols entries.
[[nodiscard]] std::vector<double> multiply(const DenseMatrix& m, const std::vector<double>& v);

}  // namespace seaforce
