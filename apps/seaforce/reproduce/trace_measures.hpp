#pragma once
/// Measures of one trace that the figures need beyond analysis/metrics.hpp: the shared error
/// scale of Figs. 4-9 and the shape of Fig. 10's steps (their reaching time is
/// sim/experiment_measures.hpp's).

#include "seaforce/sim/trace.hpp"

namespace seaforce::reproduce {

/// The first whole reference period that starts at or after t [s]; frequency [Hz].
[[nodiscard]] double next_period_start(double t, double frequency);

/// The largest |tau_s - tau_d| from `begin` on [Nm], skipping non-finite samples.
[[nodiscard]] double error_peak_after(const Trace& trace, double begin);

/// max over t >= step_time of |tau_s,a / a - tau_s,b / b| [-]: zero when the responses to the
/// amplitudes a and b [Nm] have the same shape.
[[nodiscard]] double normalised_difference(const Trace& a, double amplitude_a, const Trace& b,
                                           double amplitude_b, double step_time);

}  // namespace seaforce::reproduce
