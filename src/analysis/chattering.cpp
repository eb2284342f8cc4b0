#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>

#include "seaforce/analysis/chattering_spectrum.hpp"
#include "seaforce/analysis/metrics.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "signal_checks.hpp"

namespace seaforce {

namespace {

// The smallest n' >= n whose only prime factors are 2, 3 and 5: sizes the FFT handles with its
// fast butterflies (a large prime size would cost O(n^2)).
std::size_t fast_size(std::size_t n) {
  for (std::size_t m = std::max<std::size_t>(n, 1);; ++m) {
    std::size_t r = m;
    for (std::size_t p : {2u, 3u, 5u}) {
      while (r % p == 0) r /= p;
    }
    if (r == 1) return m;
  }
}

}  // namespace

struct ChatteringSpectrum::Workspace {
  Eigen::FFT<double> fft;  // keeps the plan (twiddle factors) of each size it has seen
  std::vector<double> windowed;
  std::vector<std::complex<double>> spectrum;
  // The taper of the last length and kind, and the mean of its square.
  std::vector<double> taper;
  SpectralWindow taper_kind = SpectralWindow::kHann;
  double taper_power = 0.0;
};

ChatteringSpectrum::ChatteringSpectrum() : workspace_(std::make_unique<Workspace>()) {}
ChatteringSpectrum::ChatteringSpectrum(ChatteringSpectrum&&) noexcept = default;
ChatteringSpectrum& ChatteringSpectrum::operator=(ChatteringSpectrum&&) noexcept = default;
ChatteringSpectrum::~ChatteringSpectrum() = default;

ChatteringIndex chattering_index(std::span<const double> t, std::span<const double> tau_m,
                                 const ChatteringSettings& settings) {
  return ChatteringSpectrum().index(t, tau_m, settings);
}

ChatteringIndex ChatteringSpectrum::index(std::span<const double> t, std::span<const double> tau_m,
                                          const ChatteringSettings& settings) {
  detail::check_time(t, 1, "chattering_index");
  detail::check_length(t, tau_m, "tau_m", "chattering_index");
  Validator("chattering")
      .positive("cutoff_frequency", settings.cutoff_frequency, 1.0e12, "Hz")
      .throw_if_invalid();
  ChatteringIndex index;
  const detail::IndexRange r = detail::select(t, settings.window);
  const std::size_t n = r.size();
  index.samples = n;
  if (n < 4) return index;

  const std::span<const double> time = t.subspan(r.first, n);
  const std::span<const double> x = tau_m.subspan(r.first, n);
  const double duration = time.back() - time.front();
  const double dt = duration / static_cast<double>(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    if (std::abs((time[i] - time[i - 1]) - dt) > 1.0e-6 * dt) {
      throw ConfigError("chattering_index: t must be uniformly sampled (t[" +
                        std::to_string(r.first + i) + "] - t[" + std::to_string(r.first + i - 1) +
                        "] = " + format_number(time[i] - time[i - 1]) + " s against a mean of " +
                        format_number(dt) + " s)");
    }
  }
  index.sample_rate = 1.0 / dt;

  double variation = 0.0;
  for (std::size_t i = 1; i < n; ++i) variation += std::abs(x[i] - x[i - 1]);
  index.total_variation_rate = variation / duration;

  // Remove the least-squares line so that a drift or an offset does not leak into the spectrum.
  double t_mean = 0.0;
  double x_mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    t_mean += time[i];
    x_mean += x[i];
  }
  t_mean /= static_cast<double>(n);
  x_mean /= static_cast<double>(n);
  double sxy = 0.0;
  double sxx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (time[i] - t_mean) * (x[i] - x_mean);
    sxx += (time[i] - t_mean) * (time[i] - t_mean);
  }
  const double slope = sxy / sxx;

  Workspace& w = *workspace_;
  if (w.taper.size() != n || w.taper_kind != settings.taper) {
    w.taper.resize(n);
    w.taper_kind = settings.taper;
    double taper_power = 0.0;  // mean of the squared taper
    for (std::size_t i = 0; i < n; ++i) {
      const double taper =
          settings.taper == SpectralWindow::kHann
              ? 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(n)))
              : 1.0;
      taper_power += taper * taper;
      w.taper[i] = taper;
    }
    w.taper_power = taper_power / static_cast<double>(n);
  }
  const double taper_power = w.taper_power;

  const std::size_t nfft = fast_size(n);
  w.windowed.assign(nfft, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    w.windowed[i] = w.taper[i] * (x[i] - x_mean - slope * (time[i] - t_mean));
  }

  std::vector<std::complex<double>>& spectrum = w.spectrum;
  w.fft.fwd(spectrum, w.windowed);

  // Parseval: sum_k |X_k|^2 = nfft sum_i x_i^2, so |X_k|^2 / (nfft n) sums to the mean square,
  // and dividing by the taper's mean square undoes its attenuation.
  const double normalisation =
      1.0 / (static_cast<double>(nfft) * static_cast<double>(n) * taper_power);
  double total = 0.0;
  double above = 0.0;
  for (std::size_t k = 0; k < nfft; ++k) {
    const double power = std::norm(spectrum[k]) * normalisation;
    const std::size_t bin = std::min(k, nfft - k);  // |frequency| in bins
    const double frequency =
        static_cast<double>(bin) * index.sample_rate / static_cast<double>(nfft);
    total += power;
    if (frequency > settings.cutoff_frequency) above += power;
  }
  index.total_power = total;
  index.power_above_cutoff = above;
  index.fraction_above = total == 0.0 ? 0.0 : above / total;  // NaN stays NaN
  index.rms_above_cutoff = std::sqrt(above);
  return index;
}

}  // namespace seaforce
