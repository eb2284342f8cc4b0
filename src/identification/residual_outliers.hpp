#pragma once
// Isolated outliers of a fitted signal's residual: the samples a glitch made (a bad encoder
// reading, a dropped bit), which a least-squares fit would otherwise bend its estimates to
// follow. Internal to identification.cpp.

#include <cstddef>
#include <vector>

namespace seaforce::identification_detail {

/// A residual further than this many robust spreads from the median is an outlier [-].
inline constexpr double kOutlierSpreads = 10.0;
/// At most this many consecutive outlying samples are a glitch; a longer run is model error,
/// which the fit must show rather than hide.
inline constexpr std::size_t kMaxGlitchSamples = 3;

struct OutlierScan {
  std::vector<std::size_t> rows;  ///< the outlying rows, ascending
  double spread = 0.0;            ///< the robust spread used [the signal's unit]
};

/// The robust spread is 1.4826 x the median absolute deviation of predicted - measured, at
/// least the quantisation spread resolution / sqrt(12) and 1e-6 of the measurement's spread
/// (an exact model leaves rounding error only).
[[nodiscard]] OutlierScan residual_outliers(const std::vector<double>& predicted,
                                            const std::vector<double>& measured, double resolution);

}  // namespace seaforce::identification_detail
