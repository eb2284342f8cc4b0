#include "seaforce/analysis/routh_hurwitz.hpp"

#include <algorithm>
#include <cmath>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

namespace {

// An entry of the Routh array is zero when it is below rounding of the products it came from.
constexpr double kRelativeZero = 1.0e-12;
// The textbook epsilon that replaces a zero pivot, relative to the magnitude of its row.
constexpr double kPivotEpsilon = 1.0e-9;

bool row_is_zero(const std::vector<double>& row, const std::vector<double>& scale) {
  for (std::size_t j = 0; j < row.size(); ++j) {
    if (std::abs(row[j]) > kRelativeZero * scale[j]) return false;
  }
  return true;
}

}  // namespace

RouthHurwitzResult routh_hurwitz(const Polynomial& p) {
  for (double c : p.coefficients) {
    if (!is_finite(c)) throw ConfigError("routh_hurwitz: non-finite polynomial coefficient");
  }
  if (p.is_zero()) throw ConfigError("routh_hurwitz: the zero polynomial");
  const std::vector<double> c = trim(p).coefficients;
  const std::size_t n = c.size() - 1;
  RouthHurwitzResult result;
  if (n == 0) {
    result.stable = true;
    result.first_column = {c[0]};
    return result;
  }

  const std::size_t width = n / 2 + 1;
  std::vector<std::vector<double>> rows(n + 1, std::vector<double>(width, 0.0));
  for (std::size_t j = 0; 2 * j <= n; ++j) rows[0][j] = c[2 * j];
  for (std::size_t j = 0; 2 * j + 1 <= n; ++j) rows[1][j] = c[2 * j + 1];

  std::vector<double> scale(width, 0.0);
  for (std::size_t i = 1; i <= n; ++i) {
    std::vector<double>& row = rows[i];
    const std::vector<double>& prev = rows[i - 1];
    if (i >= 2) {
      const std::vector<double>& prev2 = rows[i - 2];
      for (std::size_t j = 0; j + 1 < width; ++j) {
        row[j] = (prev[0] * prev2[j + 1] - prev2[0] * prev[j + 1]) / prev[0];
        scale[j] = std::abs(prev2[j + 1]) + std::abs(prev2[0] * prev[j + 1] / prev[0]);
      }
      scale[width - 1] = 0.0;
    } else {
      std::fill(scale.begin(), scale.end(), 0.0);  // coefficients: zero means exactly zero
    }

    double magnitude = 0.0;
    for (double x : prev) magnitude = std::max(magnitude, std::abs(x));
    if (row_is_zero(row, scale)) {
      // A zero row: the previous row holds the auxiliary polynomial of order m (even or odd
      // powers only), whose roots are symmetric about the origin; continue with its derivative.
      result.regular = false;
      const std::size_t m = n - (i - 1);
      for (std::size_t j = 0; j < width; ++j) {
        row[j] = 2 * j <= m ? prev[j] * static_cast<double>(m - 2 * j) : 0.0;
      }
    }
    if (std::abs(row[0]) <= kRelativeZero * scale[0]) {
      result.regular = false;
      double row_magnitude = magnitude;
      for (double x : row) row_magnitude = std::max(row_magnitude, std::abs(x));
      row[0] = kPivotEpsilon * row_magnitude;
    }
  }

  result.first_column.reserve(n + 1);
  for (const auto& row : rows) result.first_column.push_back(row[0]);
  for (std::size_t i = 1; i <= n; ++i) {
    if ((result.first_column[i] > 0.0) != (result.first_column[i - 1] > 0.0)) {
      ++result.sign_changes;
    }
  }
  result.stable = result.regular && result.sign_changes == 0;
  return result;
}

bool is_hurwitz(const Polynomial& p) { return routh_hurwitz(p).stable; }

}  // namespace seaforce
