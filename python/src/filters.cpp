/// The discrete filters the controllers and the sensor models run every period, so that Python
/// can check them against their continuous prototypes (tests/python/test_scipy_crosscheck.py):
/// the first-order lag, the resonator R(s) of Eq. (22), the second-order low-pass and the link
/// acceleration estimator.
///
///   lp = seaforce.FirstOrderFilter.low_pass(300.0, 1.0 / 3000.0)
///   y = lp.filter(u)                     # numpy in, numpy out, from y = 0
///   r = seaforce.Resonator(4.0, 0.9, 1.0 / 3000.0); r.coefficients.a1

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_convert.hpp"
#include "repr.hpp"
#include "seaforce/control/first_order_filter.hpp"
#include "seaforce/control/resonator.hpp"
#include "seaforce/model/second_order_low_pass.hpp"
#include "seaforce/sim/link_acceleration_estimator.hpp"
#include "struct_binder.hpp"

namespace py = pybind11;

namespace seaforce::python {
namespace {

/// Runs `step` over every input sample: y[n] = step(u[n]).
template <class Step>
py::array_t<double> filter_array(const DoubleArray& input, const char* name, Step step) {
  const std::span<const double> u = as_span(input, name);
  std::vector<double> y(u.size());
  for (std::size_t n = 0; n < u.size(); ++n) y[n] = step(u[n]);
  return to_array(y);
}

void bind_first_order(py::module_& m) {
  py::class_<FirstOrderFilter>(m, "FirstOrderFilter",
                               "y[n] = p y[n-1] + q u[n]: y' = -a y + b u discretised with the "
                               "input held over each sample and applied at its end.")
      .def(py::init<>(), "A pass-through (y = u).")
      .def_static("low_pass", &FirstOrderFilter::low_pass, py::arg("cutoff"), py::arg("dt"),
                  "wc / (s + wc), wc = 2 pi cutoff; cutoff [Hz] (0 = pass-through), dt [s].")
      .def_static("leaky_integrator", &FirstOrderFilter::leaky_integrator, py::arg("rolloff"),
                  py::arg("dt"),
                  "1 / (s + wr), wr = 2 pi rolloff; rolloff [Hz] (0 = Euler integrator), dt [s].")
      .def_property_readonly("pole", &FirstOrderFilter::pole, "p [-]")
      .def_property_readonly("input_gain", &FirstOrderFilter::input_gain, "q")
      .def("next", &FirstOrderFilter::next, py::arg("previous"), py::arg("input"))
      .def(
          "filter",
          [](const FirstOrderFilter& f, const DoubleArray& input, double initial) {
            double y = initial;
            return filter_array(input, "input", [&](double u) { return y = f.next(y, u); });
          },
          py::arg("input"), py::arg("initial") = 0.0,
          "The response to an array of inputs, from y[-1] = initial.")
      .def("__repr__", [](const FirstOrderFilter& f) {
        return Repr("FirstOrderFilter")
            .field("pole", f.pole())
            .field("input_gain", f.input_gain())
            .str();
      });
}

void bind_resonator(py::module_& m) {
  StructBinder<Resonator::Coefficients>(
      m, "ResonatorCoefficients", "y[n] = b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]")
      .readonly("b0", &Resonator::Coefficients::b0, "")
      .readonly("b1", &Resonator::Coefficients::b1, "")
      .readonly("b2", &Resonator::Coefficients::b2, "")
      .readonly("a1", &Resonator::Coefficients::a1, "")
      .readonly("a2", &Resonator::Coefficients::a2, "")
      .finish();

  py::class_<Resonator>(m, "Resonator",
                        "R(s) = wr^2 / (s^2 + 2 psi wr s + wr^2) of Eq. (22), discretised by "
                        "the Tustin transform pre-warped at wr.")
      .def(py::init([](double frequency, double damping, double dt) {
             Resonator r;
             r.configure(frequency, damping, dt);
             return r;
           }),
           py::arg("frequency"), py::arg("damping"), py::arg("dt"),
           "frequency wr / 2 pi [Hz], damping psi [-], dt [s]; ConfigError when out of range.")
      .def_property_readonly("coefficients", &Resonator::coefficients)
      .def_property_readonly("natural_frequency", &Resonator::natural_frequency, "wr [rad/s]")
      .def_property_readonly("damping", &Resonator::damping, "psi [-]")
      .def("frequency_response", &Resonator::frequency_response, py::arg("omega"),
           "The discrete response at z = exp(j omega dt); omega [rad/s].")
      .def("continuous_response", &Resonator::continuous_response, py::arg("omega"),
           "R(j omega); omega [rad/s].")
      .def(
          "filter",
          [](const Resonator& r, const DoubleArray& input) {
            Resonator::State state;
            return filter_array(input, "input", [&](double x) { return r.step(state, x); });
          },
          py::arg("input"), "The response to an array of inputs, from rest.");
}

void bind_low_pass(py::module_& m) {
  py::class_<SecondOrderLowPass>(m, "SecondOrderLowPass",
                                 "y'' + 2 zeta wn y' + wn^2 y = wn^2 u, discretised exactly for "
                                 "u held over the interval that ends at each sample.")
      .def(py::init<double, double, double, const std::string&>(), py::arg("natural_frequency"),
           py::arg("damping_ratio"), py::arg("dt"), py::arg("field") = "low_pass",
           "natural_frequency wn [rad/s], damping_ratio zeta [-], dt [s].")
      .def("reset", &SecondOrderLowPass::reset, py::arg("value") = 0.0, "y = value, y' = 0.")
      .def("update", &SecondOrderLowPass::update, py::arg("u"), "One sample; returns y.")
      .def_property_readonly("output", &SecondOrderLowPass::output, "y")
      .def_property_readonly("output_rate", &SecondOrderLowPass::output_rate, "y' [1/s]")
      .def("stationary_covariance", &SecondOrderLowPass::stationary_covariance,
           "[P00, P01, P11] of [y, y'] for a white, unit-variance input held per sample.")
      .def(
          "filter",
          [](SecondOrderLowPass& f, const DoubleArray& input) {
            return filter_array(input, "input", [&](double u) { return f.update(u); });
          },
          py::arg("input"), "update() over an array of inputs, from the current state.");

  py::class_<LinkAccelerationEstimator>(
      m, "LinkAccelerationEstimator",
      "The human acceleration estimate: a backward difference of the link velocity through a "
      "critically damped low-pass at cutoff, wc^2 / (s + wc)^2.")
      .def(py::init<double, double>(), py::arg("cutoff"), py::arg("period"),
           "cutoff [Hz], period T [s].")
      .def("reset", &LinkAccelerationEstimator::reset, py::arg("velocity") = 0.0)
      .def("update", &LinkAccelerationEstimator::update, py::arg("velocity"),
           "One sample of the link velocity [rad/s]; returns the estimate [rad/s^2].")
      .def_property_readonly("acceleration", &LinkAccelerationEstimator::acceleration)
      .def(
          "filter",
          [](LinkAccelerationEstimator& e, const DoubleArray& velocity) {
            return filter_array(velocity, "velocity", [&](double v) { return e.update(v); });
          },
          py::arg("velocity"), "update() over an array of velocities, from the current state.");
}

}  // namespace

void bind_filters(py::module_& m) {
  bind_first_order(m);
  bind_resonator(m);
  bind_low_pass(m);
}

}  // namespace seaforce::python
