#pragma once
/// numpy arrays <-> the std::vector / std::span the library exchanges. Arrays passed in are
/// converted to contiguous float64 (a copy only when they are not already).

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <complex>
#include <span>
#include <string>
#include <vector>

namespace seaforce::python {

using DoubleArray =
    pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

/// A one-dimensional view of a float64 array; throws ValueError naming the argument otherwise.
[[nodiscard]] inline std::span<const double> as_span(const DoubleArray& array, const char* name) {
  if (array.ndim() != 1) {
    throw pybind11::value_error(std::string(name) + " must be one-dimensional, got " +
                                std::to_string(array.ndim()) + " dimensions");
  }
  return {array.data(), static_cast<std::size_t>(array.shape(0))};
}

[[nodiscard]] inline pybind11::array_t<double> to_array(std::span<const double> values) {
  pybind11::array_t<double> out(static_cast<pybind11::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

[[nodiscard]] inline pybind11::array_t<std::complex<double>> to_array(
    const std::vector<std::complex<double>>& values) {
  pybind11::array_t<std::complex<double>> out(static_cast<pybind11::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

}  // namespace seaforce::python
