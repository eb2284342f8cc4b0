/// The performance metrics on numpy arrays: per-period error statistics (Table 4), chattering,
/// step figures (Fig. 10), tracking gain and phase, contact peaks (Fig. 14), effort, divergence.
/// Time windows are a seaforce.TimeWindow or a (begin, end) pair [s].
///
///   stats = seaforce.periodic_error_statistics(r["t"], r["tau_d"], r["tau_s"], 4.0, (1.0, 3.0))
///   stats.rms_mean, stats.rms            # [Nm], per-period array

#include "seaforce/analysis/metrics.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "bindings.hpp"
#include "numpy_convert.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "struct_binder.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

// A window from Python must be one: NaN ends or begin after end select nothing, and the metric
// would be NaN or 0 without saying why. (Windows the library derives itself may be empty.)
const TimeWindow& checked(const TimeWindow& window) {
  const std::string text =
      "the time window [" + format_number(window.begin) + ", " + format_number(window.end) + ") s";
  if (std::isnan(window.begin) || std::isnan(window.end)) {
    throw ConfigError(text +
                      " is not a number: begin and end are times [s], or -inf and inf "
                      "for an open end");
  }
  if (window.begin > window.end) {
    throw ConfigError(text + " is reversed: begin must not be after end");
  }
  return window;
}

TimeWindow window_from_sequence(const py::sequence& pair) {
  if (py::len(pair) != 2) {
    throw py::value_error("a time window is (begin, end) [s], got " +
                          py::repr(pair).cast<std::string>());
  }
  // Not checked here: this is also the implicit conversion of a (begin, end) tuple, where an
  // error would read as "incompatible function arguments". The functions check.
  return TimeWindow{pair[0].cast<double>(), pair[1].cast<double>()};
}

void bind_settings_and_results(py::module_& m) {
  StructBinder<TimeWindow>(m, "TimeWindow", "[begin, end) [s]; the default is the whole run.")
      .field("begin", &TimeWindow::begin, "[s]")
      .field("end", &TimeWindow::end, "[s]")
      .finish()
      .def(py::init([](double begin, double end) {
             return TimeWindow{begin, end};
           }),
           py::arg("begin"), py::arg("end"))
      .def(py::init(&window_from_sequence), py::arg("pair"));
  py::implicitly_convertible<py::tuple, TimeWindow>();
  py::implicitly_convertible<py::list, TimeWindow>();

  StructBinder<ErrorSummary>(m, "ErrorSummary", "Whole-window error of e = tau_s - tau_d.")
      .readonly("rms", &ErrorSummary::rms, "[Nm]")
      .readonly("max_abs", &ErrorSummary::max_abs, "[Nm]")
      .readonly("mean", &ErrorSummary::mean, "[Nm]")
      .readonly("samples", &ErrorSummary::samples, "")
      .finish();
  using P = PeriodicErrorStatistics;
  StructBinder<P>(m, "PeriodicErrorStatistics", "RMS and max |e| per whole reference period.")
      .readonly("periods", &P::periods, "whole periods in the window")
      .computed(
          "period_start", [](const P& p) { return to_array(p.period_start); }, "[s]")
      .computed(
          "rms", [](const P& p) { return to_array(p.rms); }, "per period [Nm]")
      .computed(
          "max_abs", [](const P& p) { return to_array(p.max_abs); }, "per period [Nm]")
      .readonly("rms_mean", &P::rms_mean, "[Nm]")
      .readonly("rms_std", &P::rms_std, "sample std (n - 1) [Nm]")
      .readonly("max_mean", &P::max_mean, "[Nm]")
      .readonly("max_std", &P::max_std, "[Nm]")
      .finish();

  py::enum_<SpectralWindow>(m, "SpectralWindow")
      .value("HANN", SpectralWindow::kHann)
      .value("RECTANGULAR", SpectralWindow::kRectangular);
  StructBinder<ChatteringSettings>(m, "ChatteringSettings", "Chattering index settings.")
      .field("cutoff_frequency", &ChatteringSettings::cutoff_frequency, "[Hz]")
      .field("taper", &ChatteringSettings::taper, "")
      .field("window", &ChatteringSettings::window, "")
      .finish();
  StructBinder<ChatteringIndex>(m, "ChatteringIndex", "Power of tau_m above a cut-off.")
      .readonly("power_above_cutoff", &ChatteringIndex::power_above_cutoff, "[Nm^2]")
      .readonly("total_power", &ChatteringIndex::total_power, "[Nm^2]")
      .readonly("fraction_above", &ChatteringIndex::fraction_above, "[-]")
      .readonly("rms_above_cutoff", &ChatteringIndex::rms_above_cutoff, "[Nm]")
      .readonly("total_variation_rate", &ChatteringIndex::total_variation_rate, "[Nm/s]")
      .readonly("sample_rate", &ChatteringIndex::sample_rate, "[Hz]")
      .readonly("samples", &ChatteringIndex::samples, "")
      .finish();

  StructBinder<StepMetricsSettings>(m, "StepMetricsSettings", "Step-response settings.")
      .field("step_time", &StepMetricsSettings::step_time, "[s]")
      .field("band", &StepMetricsSettings::band, "fraction of the amplitude [-]")
      .field("rise_low", &StepMetricsSettings::rise_low, "[-]")
      .field("rise_high", &StepMetricsSettings::rise_high, "[-]")
      .field("window", &StepMetricsSettings::window, "")
      .finish();
  StructBinder<StepMetrics>(m, "StepMetrics", "Step-response figures.")
      .readonly("initial", &StepMetrics::initial, "[Nm]")
      .readonly("final", &StepMetrics::final, "[Nm]")
      .readonly("amplitude", &StepMetrics::amplitude, "[Nm]")
      .readonly("reaching_time", &StepMetrics::reaching_time, "[s] after the step")
      .readonly("rise_time", &StepMetrics::rise_time, "[s]")
      .readonly("overshoot", &StepMetrics::overshoot, "[-]")
      .readonly("peak_time", &StepMetrics::peak_time, "[s] after the step")
      .finish();

  StructBinder<SineFit>(m, "SineFit", "amplitude sin(2 pi f t + phase) + offset.")
      .readonly("amplitude", &SineFit::amplitude, "")
      .readonly("phase", &SineFit::phase, "[rad]")
      .readonly("offset", &SineFit::offset, "")
      .readonly("residual_rms", &SineFit::residual_rms, "")
      .readonly("periods", &SineFit::periods, "")
      .finish();
  StructBinder<TrackingResponse>(m, "TrackingResponse", "tau_s against tau_d at f.")
      .readonly("amplitude_ratio", &TrackingResponse::amplitude_ratio, "[-]")
      .readonly("phase", &TrackingResponse::phase, "[rad], negative = lag")
      .readonly("reference", &TrackingResponse::reference, "")
      .readonly("response", &TrackingResponse::response, "")
      .finish();

  StructBinder<ContactImpact>(m, "ContactImpact", "One impact.")
      .readonly("start_time", &ContactImpact::start_time, "[s]")
      .readonly("end_time", &ContactImpact::end_time, "[s]")
      .readonly("peak_time", &ContactImpact::peak_time, "[s]")
      .readonly("peak", &ContactImpact::peak, "[Nm]")
      .finish();
  StructBinder<ContactPeaks>(m, "ContactPeaks", "Contact torque peaks.")
      .readonly("peak", &ContactPeaks::peak, "[Nm]")
      .readonly("peak_time", &ContactPeaks::peak_time, "[s]")
      .readonly("impacts", &ContactPeaks::impacts, "")
      .finish();
  StructBinder<ControlEffort>(m, "ControlEffort", "RMS and max |tau_m|.")
      .readonly("rms", &ControlEffort::rms, "[Nm]")
      .readonly("max_abs", &ControlEffort::max_abs, "[Nm]")
      .finish();

  StructBinder<DivergenceSettings>(m, "DivergenceSettings", "Divergence detection settings.")
      .field("error_bound", &DivergenceSettings::error_bound, "[Nm]")
      .field("segment_duration", &DivergenceSettings::segment_duration, "[s]")
      .field("growth_factor", &DivergenceSettings::growth_factor, "[-]")
      .field("envelope_floor", &DivergenceSettings::envelope_floor, "[Nm]")
      .field("rising_segments", &DivergenceSettings::rising_segments, "[-]")
      .field("torque_limit", &DivergenceSettings::torque_limit,
             "[Nm]; inf: no saturated-oscillation test")
      .field("saturated_fraction", &DivergenceSettings::saturated_fraction, "[-]")
      .field("error_to_reference", &DivergenceSettings::error_to_reference, "[-]")
      .field("reference_floor", &DivergenceSettings::reference_floor, "[Nm]")
      .finish();
  py::enum_<DivergenceReason>(m, "DivergenceReason")
      .value("NONE", DivergenceReason::kNone)
      .value("NON_FINITE", DivergenceReason::kNonFinite)
      .value("ERROR_BOUND", DivergenceReason::kErrorBound)
      .value("ENVELOPE_GROWTH", DivergenceReason::kEnvelopeGrowth)
      .value("SATURATED_OSCILLATION", DivergenceReason::kSaturatedOscillation);
  using D = DivergenceReport;
  StructBinder<D>(m, "DivergenceReport", "The first symptom of divergence, if any.")
      .readonly("diverged", &D::diverged, "")
      .readonly("reason", &D::reason, "")
      .readonly("time", &D::time, "[s]")
      .readonly("growth_ratio", &D::growth_ratio, "[-]")
      .readonly("saturated_share", &D::saturated_share, "[-]")
      .readonly("error_to_reference", &D::error_to_reference, "[-]")
      .computed(
          "envelope", [](const D& d) { return to_array(d.envelope); }, "[Nm] per segment")
      .finish();

  StructBinder<RunMetricsSettings>(m, "RunMetricsSettings", "summarize_run settings.")
      .field("window", &RunMetricsSettings::window, "")
      .field("reference_frequency", &RunMetricsSettings::reference_frequency,
             "[Hz]; 0 = not periodic")
      .field("chattering", &RunMetricsSettings::chattering, "")
      .field("divergence", &RunMetricsSettings::divergence, "")
      .finish();
  StructBinder<RunMetrics>(m, "RunMetrics", "Every metric of one run.")
      .readonly("error", &RunMetrics::error, "")
      .readonly("periodic", &RunMetrics::periodic, "")
      .readonly("tracking", &RunMetrics::tracking, "")
      .readonly("chattering", &RunMetrics::chattering, "")
      .readonly("effort", &RunMetrics::effort, "")
      .readonly("contact", &RunMetrics::contact, "")
      .readonly("divergence", &RunMetrics::divergence, "")
      .finish();
}

}  // namespace

void bind_metrics(py::module_& m) {
  bind_settings_and_results(m);

  m.def(
      "tracking_error",
      [](const DoubleArray& tau_d, const DoubleArray& tau_s) {
        return to_array(tracking_error(as_span(tau_d, "tau_d"), as_span(tau_s, "tau_s")));
      },
      py::arg("tau_d"), py::arg("tau_s"), "e = tau_s - tau_d [Nm].");
  m.def(
      "rms", [](const DoubleArray& x) { return rms(as_span(x, "x")); }, py::arg("x"),
      "sqrt(mean x^2); NaN when empty.");
  m.def(
      "max_abs", [](const DoubleArray& x) { return max_abs(as_span(x, "x")); }, py::arg("x"),
      "max |x|; NaN when empty.");
  m.def(
      "error_summary",
      [](const DoubleArray& t, const DoubleArray& tau_d, const DoubleArray& tau_s,
         const TimeWindow& window) {
        return error_summary(as_span(t, "t"), as_span(tau_d, "tau_d"), as_span(tau_s, "tau_s"),
                             checked(window));
      },
      py::arg("t"), py::arg("tau_d"), py::arg("tau_s"), py::arg("window") = TimeWindow{});
  m.def(
      "periodic_error_statistics",
      [](const DoubleArray& t, const DoubleArray& tau_d, const DoubleArray& tau_s, double frequency,
         const TimeWindow& window) {
        return periodic_error_statistics(as_span(t, "t"), as_span(tau_d, "tau_d"),
                                         as_span(tau_s, "tau_s"), frequency, checked(window));
      },
      py::arg("t"), py::arg("tau_d"), py::arg("tau_s"), py::arg("frequency"),
      py::arg("window") = TimeWindow{},
      "RMS and max |e| over each whole period of the reference frequency [Hz] (Table 4).");
  m.def(
      "chattering_index",
      [](const DoubleArray& t, const DoubleArray& tau_m, const ChatteringSettings& settings) {
        checked(settings.window);
        return chattering_index(as_span(t, "t"), as_span(tau_m, "tau_m"), settings);
      },
      py::arg("t"), py::arg("tau_m"), py::arg("settings") = ChatteringSettings{});
  m.def(
      "step_metrics",
      [](const DoubleArray& t, const DoubleArray& tau_d, const DoubleArray& tau_s,
         const StepMetricsSettings& settings) {
        checked(settings.window);
        return step_metrics(as_span(t, "t"), as_span(tau_d, "tau_d"), as_span(tau_s, "tau_s"),
                            settings);
      },
      py::arg("t"), py::arg("tau_d"), py::arg("tau_s"), py::arg("settings"));
  m.def(
      "fit_sine",
      [](const DoubleArray& t, const DoubleArray& y, double frequency, const TimeWindow& window) {
        return fit_sine(as_span(t, "t"), as_span(y, "y"), frequency, checked(window));
      },
      py::arg("t"), py::arg("y"), py::arg("frequency"), py::arg("window") = TimeWindow{});
  m.def(
      "tracking_response",
      [](const DoubleArray& t, const DoubleArray& tau_d, const DoubleArray& tau_s, double frequency,
         const TimeWindow& window) {
        return tracking_response(as_span(t, "t"), as_span(tau_d, "tau_d"), as_span(tau_s, "tau_s"),
                                 frequency, checked(window));
      },
      py::arg("t"), py::arg("tau_d"), py::arg("tau_s"), py::arg("frequency"),
      py::arg("window") = TimeWindow{});
  m.def(
      "contact_peaks",
      [](const DoubleArray& t, const DoubleArray& tau_contact, double zero_threshold,
         const TimeWindow& window) {
        return contact_peaks(as_span(t, "t"), as_span(tau_contact, "tau_contact"), zero_threshold,
                             checked(window));
      },
      py::arg("t"), py::arg("tau_contact"), py::arg("zero_threshold") = 0.0,
      py::arg("window") = TimeWindow{});
  m.def(
      "control_effort",
      [](const DoubleArray& t, const DoubleArray& tau_m, const TimeWindow& window) {
        return control_effort(as_span(t, "t"), as_span(tau_m, "tau_m"), checked(window));
      },
      py::arg("t"), py::arg("tau_m"), py::arg("window") = TimeWindow{});
  m.def(
      "detect_divergence",
      [](const DoubleArray& t, const DoubleArray& tau_d, const DoubleArray& tau_s,
         const DoubleArray& tau_m, const DivergenceSettings& settings) {
        return detect_divergence(as_span(t, "t"), as_span(tau_d, "tau_d"), as_span(tau_s, "tau_s"),
                                 as_span(tau_m, "tau_m"), settings);
      },
      py::arg("t"), py::arg("tau_d"), py::arg("tau_s"), py::arg("tau_m"),
      py::arg("settings") = DivergenceSettings{});
  m.def(
      "summarize_run",
      [](const DoubleArray& t, const DoubleArray& tau_d, const DoubleArray& tau_s,
         const DoubleArray& tau_m, std::optional<DoubleArray> tau_contact,
         const RunMetricsSettings& settings) {
        RunSignals signals{as_span(t, "t"),
                           as_span(tau_d, "tau_d"),
                           as_span(tau_s, "tau_s"),
                           as_span(tau_m, "tau_m"),
                           {}};
        if (tau_contact) signals.tau_contact = as_span(*tau_contact, "tau_contact");
        return summarize_run(signals, settings);
      },
      py::arg("t"), py::arg("tau_d"), py::arg("tau_s"), py::arg("tau_m"),
      py::arg("tau_contact") = py::none(), py::arg("settings") = RunMetricsSettings{},
      "Every metric that applies to a run.");
}

}  // namespace seaforce::python
