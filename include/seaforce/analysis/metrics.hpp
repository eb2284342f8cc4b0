#pragma once
/// Performance metrics on sampled runs: tracking error statistics per reference period (Table 4),
/// chattering, step-response figures (Fig. 10), tracking gain and phase, contact peaks (Fig. 14),
/// control effort and divergence detection.
///
/// Signals are std::span<const double> of equal length, sampled at strictly increasing times t
/// [s]. The tracking error is e = tau_s - tau_d [Nm] throughout.
///
/// Windows. Every metric restricts itself to the samples with t in [window.begin, window.end)
/// (the default window is the whole run). The periodic metrics further cut that window into
/// whole reference periods: the effective window [max(begin, t_first), min(end, t_last + dt))
/// (dt = t_last - t_previous, the span of the last sample) is divided into periods [t_p + k/f,
/// t_p + (k+1)/f), t_p its start, and only periods that fit entirely are used; a partial period
/// at the end is dropped. A sample belongs to the period its time falls in, with a tolerance of
/// 1e-9 periods so that t = k/f computed in floating point lands in the period it starts. Align
/// begin with the reference (its start time plus whole periods) to make period k a reference
/// cycle. Per-period values assume uniform sampling (plain sample means).
///
///   PeriodicErrorStatistics s = periodic_error_statistics(t, tau_d, tau_s, 4.0, {1.0, 3.0});
///   // s.periods == 8, s.rms_mean, s.rms_std (sample std, n - 1), s.max_mean, s.max_std

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "seaforce/core/numeric.hpp"

namespace seaforce {

/// [begin, end) [s].
struct TimeWindow {
  double begin = -kInf;  ///< [s]
  double end = kInf;     ///< [s]
  bool operator==(const TimeWindow&) const = default;
};

/// e = tau_s - tau_d, sample by sample.
[[nodiscard]] std::vector<double> tracking_error(std::span<const double> tau_d,
                                                 std::span<const double> tau_s);
/// sqrt(mean x^2) and max |x| of a whole signal (NaN when empty).
[[nodiscard]] double rms(std::span<const double> x);
[[nodiscard]] double max_abs(std::span<const double> x);

/// Whole-window RMS and max |e| [Nm].
struct ErrorSummary {
  double rms = kNaN;      ///< [Nm]
  double max_abs = kNaN;  ///< [Nm]
  double mean = kNaN;     ///< mean e, the offset [Nm]
  std::size_t samples = 0;
};
[[nodiscard]] ErrorSummary error_summary(std::span<const double> t, std::span<const double> tau_d,
                                         std::span<const double> tau_s, TimeWindow window = {});

/// RMS and max |e| over each whole reference period, and their statistics across periods.
struct PeriodicErrorStatistics {
  std::size_t periods = 0;           ///< whole periods in the window
  std::vector<double> period_start;  ///< [s]
  std::vector<double> rms;           ///< per period [Nm]
  std::vector<double> max_abs;       ///< per period [Nm]
  double rms_mean = kNaN;            ///< [Nm]
  double rms_std = kNaN;             ///< sample standard deviation (n - 1); NaN below 2 [Nm]
  double max_mean = kNaN;            ///< [Nm]
  double max_std = kNaN;             ///< [Nm]
};
/// frequency: the reference frequency f [Hz].
[[nodiscard]] PeriodicErrorStatistics periodic_error_statistics(std::span<const double> t,
                                                                std::span<const double> tau_d,
                                                                std::span<const double> tau_s,
                                                                double frequency,
                                                                TimeWindow window = {});

enum class SpectralWindow : std::uint8_t {
  kHann,         ///< less leakage from the dominant low-frequency content (default)
  kRectangular,  ///< exact for signals with a whole number of cycles in the window
};
struct ChatteringSettings {
  double cutoff_frequency = 50.0;  ///< power above this counts as chattering [Hz]
  SpectralWindow taper = SpectralWindow::kHann;
  TimeWindow window;
  bool operator==(const ChatteringSettings&) const = default;
};
/// Chattering of the command tau_m: the power of the linearly detrended signal above a cut-off
/// (periodogram by FFT, zero-padded to a 2-3-5 size, Hann-tapered and rescaled so that a sine's
/// power is preserved), and its total variation per second. Needs uniform sampling (relative
/// jitter of the period below 1e-6), else ConfigError.
struct ChatteringIndex {
  double power_above_cutoff = kNaN;    ///< mean-square power above the cut-off [Nm^2]
  double total_power = kNaN;           ///< mean-square power of the detrended signal [Nm^2]
  double fraction_above = kNaN;        ///< power_above_cutoff / total_power [-]
  double rms_above_cutoff = kNaN;      ///< sqrt(power_above_cutoff) [Nm]
  double total_variation_rate = kNaN;  ///< sum |tau_m[i+1] - tau_m[i]| / duration [Nm/s]
  double sample_rate = kNaN;           ///< [Hz]
  std::size_t samples = 0;
};
[[nodiscard]] ChatteringIndex chattering_index(std::span<const double> t,
                                               std::span<const double> tau_m,
                                               const ChatteringSettings& settings = {});

struct StepMetricsSettings {
  double step_time = 0.0;  ///< the step of tau_d [s]
  double band = 0.05;      ///< reaching band, a fraction of the step amplitude [-]
  double rise_low = 0.1;   ///< rise time from this fraction ... [-]
  double rise_high = 0.9;  ///< ... to this one [-]
  TimeWindow window;       ///< samples considered: must hold samples before and after the step
};
/// Step-response figures. The step goes from tau_d at the last sample before step_time to tau_d
/// at the last sample of the window. Crossing times are linearly interpolated between samples.
/// Without a sample on each side of the step inside the window, or with a zero step, the
/// figures are NaN.
struct StepMetrics {
  double initial = kNaN;    ///< tau_d before the step [Nm]
  double final = kNaN;      ///< tau_d after it [Nm]
  double amplitude = kNaN;  ///< final - initial [Nm]
  /// First time after the step from which |e| <= band |amplitude| holds to the end of the
  /// window, relative to step_time [s]; NaN if the last sample is outside the band.
  double reaching_time = kNaN;
  double rise_time = kNaN;  ///< rise_low to rise_high of the amplitude [s]; NaN if not reached
  double overshoot = kNaN;  ///< max (tau_s - final) / amplitude beyond 1, >= 0 [-]
  double peak_time = kNaN;  ///< time of the largest excursion, relative to step_time [s]
};
[[nodiscard]] StepMetrics step_metrics(std::span<const double> t, std::span<const double> tau_d,
                                       std::span<const double> tau_s,
                                       const StepMetricsSettings& settings);

/// y ~ amplitude sin(2 pi f t + phase) + offset, least squares over the whole periods of the
/// window (as for the periodic metrics); the phase refers to t = 0.
struct SineFit {
  double amplitude = kNaN;     ///< [signal unit], >= 0
  double phase = kNaN;         ///< [rad], (-pi, pi]
  double offset = kNaN;        ///< [signal unit]
  double residual_rms = kNaN;  ///< [signal unit]
  std::size_t periods = 0;
};
[[nodiscard]] SineFit fit_sine(std::span<const double> t, std::span<const double> y,
                               double frequency, TimeWindow window = {});

/// tau_s relative to tau_d at the reference frequency.
struct TrackingResponse {
  double amplitude_ratio = kNaN;  ///< |tau_s| / |tau_d| [-]
  double phase = kNaN;            ///< phase(tau_s) - phase(tau_d), (-pi, pi]; negative = lag [rad]
  SineFit reference;              ///< tau_d's fit
  SineFit response;               ///< tau_s's fit
};
[[nodiscard]] TrackingResponse tracking_response(std::span<const double> t,
                                                 std::span<const double> tau_d,
                                                 std::span<const double> tau_s, double frequency,
                                                 TimeWindow window = {});

/// One impact: a maximal run of samples with |tau_c| > zero_threshold.
struct ContactImpact {
  double start_time = kNaN;  ///< first sample in contact [s]
  double end_time = kNaN;    ///< last sample in contact [s]
  double peak_time = kNaN;   ///< [s]
  double peak = kNaN;        ///< max |tau_c| during the impact [Nm]
};
struct ContactPeaks {
  double peak = 0.0;        ///< max |tau_c| over the window [Nm]; 0 without contact
  double peak_time = kNaN;  ///< [s]
  std::vector<ContactImpact> impacts;
};
/// zero_threshold [Nm]: |tau_c| at or below it counts as no contact (the contact model is
/// exactly 0 when apart, so the default 0 separates impacts by exact zeros).
[[nodiscard]] ContactPeaks contact_peaks(std::span<const double> t,
                                         std::span<const double> tau_contact,
                                         double zero_threshold = 0.0, TimeWindow window = {});

struct ControlEffort {
  double rms = kNaN;      ///< RMS tau_m [Nm]
  double max_abs = kNaN;  ///< max |tau_m| [Nm]
};
[[nodiscard]] ControlEffort control_effort(std::span<const double> t, std::span<const double> tau_m,
                                           TimeWindow window = {});

struct DivergenceSettings {
  double error_bound = 5.0;        ///< |e| beyond this is divergence [Nm]
  double segment_duration = 0.25;  ///< envelope segment length [s]
  double growth_factor = 10.0;     ///< envelope growth that counts as divergence [-]
  double envelope_floor = 1.0e-3;  ///< envelopes below this count as this [Nm]
  int rising_segments = 3;         ///< the envelope must have grown over this many segments [-]
  /// The command's limit: |tau_m| >= (1 - 1e-9) torque_limit is a saturated sample [Nm]. The
  /// saturated-oscillation test is off while it is infinite (the default here); summarize_run's
  /// callers pass the controller's controller.torque_limit.
  double torque_limit = kInf;
  double saturated_fraction = 0.5;  ///< share of saturated samples that counts as "mostly" [-]
  double error_to_reference = 3.0;  ///< error RMS / reference RMS that counts as lost [-]
  double reference_floor = 0.01;    ///< reference RMS below this counts as this [Nm]
  bool operator==(const DivergenceSettings&) const = default;
};
enum class DivergenceReason : std::uint8_t {
  kNone,
  kNonFinite,   ///< NaN or Inf in tau_d, tau_s or tau_m
  kErrorBound,  ///< |e| > error_bound
  /// envelope (max |e| per segment) grew by growth_factor, rising steadily, and stayed there to
  /// the end of the run
  kEnvelopeGrowth,
  /// The command sat at the torque limit for at least saturated_fraction of the run and the
  /// error RMS is at least error_to_reference times max(reference RMS, reference_floor): a loop
  /// that oscillates in saturation has lost the reference even within error_bound.
  kSaturatedOscillation,
};
/// "none", "non_finite", "error_bound", "envelope_growth", "saturated_oscillation".
[[nodiscard]] const char* to_string(DivergenceReason reason) noexcept;

/// Checks the whole run, sample by sample, and reports the first symptom. The envelope test
/// cuts the run into consecutive segments of segment_duration from t_first; segment k diverges
/// when its envelope exceeds growth_factor times max(envelope_floor, the smallest earlier
/// envelope), each of the last rising_segments envelopes exceeded the one before, and the run's
/// last envelope is still above that threshold (a transient that decays, e.g. at the release
/// of a held hand, is not divergence). The
/// saturated-oscillation test judges the whole run; its time is the last sample.
struct DivergenceReport {
  bool diverged = false;
  DivergenceReason reason = DivergenceReason::kNone;
  double time = kNaN;  ///< first detection: the sample, or the end of the segment [s]
  /// final envelope / max(floor, smallest earlier envelope) [-], over the whole run
  double growth_ratio = kNaN;
  std::vector<double> envelope;   ///< max |e| per segment [Nm]
  double saturated_share = kNaN;  ///< share of samples with the command at torque_limit [-]
  /// RMS e / max(RMS tau_d, reference_floor) over the whole run [-]
  double error_to_reference = kNaN;
};
[[nodiscard]] DivergenceReport detect_divergence(std::span<const double> t,
                                                 std::span<const double> tau_d,
                                                 std::span<const double> tau_s,
                                                 std::span<const double> tau_m,
                                                 const DivergenceSettings& settings = {});

/// The signals of one run; tau_contact may be empty.
struct RunSignals {
  std::span<const double> time;         ///< [s]
  std::span<const double> tau_d;        ///< [Nm]
  std::span<const double> tau_s;        ///< [Nm]
  std::span<const double> tau_m;        ///< [Nm]
  std::span<const double> tau_contact;  ///< [Nm], optional
};
struct RunMetricsSettings {
  TimeWindow window;                 ///< for every metric except divergence (whole run)
  double reference_frequency = 4.0;  ///< [Hz]; 0 = not periodic: periodic and tracking skipped
  ChatteringSettings chattering;     ///< its window is replaced by `window`
  DivergenceSettings divergence;
};
struct RunMetrics {
  ErrorSummary error;
  PeriodicErrorStatistics periodic;
  TrackingResponse tracking;
  ChatteringIndex chattering;
  ControlEffort effort;
  ContactPeaks contact;
  DivergenceReport divergence;
};
/// Every metric above that applies to a run.
[[nodiscard]] RunMetrics summarize_run(const RunSignals& signals,
                                       const RunMetricsSettings& settings = {});

}  // namespace seaforce
