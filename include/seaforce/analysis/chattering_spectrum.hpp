#pragma once
/// chattering_index() (metrics.hpp) with its FFT plan, taper and buffers kept from call to call:
/// for the many runs of a sweep, which would otherwise plan the transform (its twiddle factors)
/// and compute the taper again for every run. Same arithmetic in the same order, so the same
/// results as chattering_index() to the last bit.
///
///   ChatteringSpectrum spectrum;                          // one per thread
///   ChatteringIndex c = spectrum.index(t, tau_m, settings); // allocates on a new size only

#include <memory>
#include <span>

#include "seaforce/analysis/metrics.hpp"

namespace seaforce {

class ChatteringSpectrum {
 public:
  ChatteringSpectrum();
  ChatteringSpectrum(ChatteringSpectrum&&) noexcept;
  ChatteringSpectrum& operator=(ChatteringSpectrum&&) noexcept;
  ~ChatteringSpectrum();

  /// chattering_index(t, tau_m, settings); throws as it does.
  [[nodiscard]] ChatteringIndex index(std::span<const double> t, std::span<const double> tau_m,
                                      const ChatteringSettings& settings);

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace seaforce
