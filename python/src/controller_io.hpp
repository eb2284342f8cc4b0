#pragma once
/// Reading back what a controller written in Python returns, with the checks the C++ side needs.

#include <pybind11/pybind11.h>

#include <string_view>

#include "seaforce/control/controller.hpp"

namespace seaforce::python {

/// The ControllerOutput a Python update() stands for: a seaforce.ControllerOutput, or a motor
/// torque [Nm] as a float or an int (numpy scalars too). Anything else (None, a bool, a str, a
/// tuple, an array) raises TypeError "<method> returned <repr> (<type>): expected a
/// seaforce.ControllerOutput or a torque in Nm (float)"; method is e.g. "MyController.update()".
[[nodiscard]] ControllerOutput controller_output_from_python(pybind11::handle returned,
                                                             std::string_view method);

}  // namespace seaforce::python
