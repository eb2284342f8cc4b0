/// seaforce::ConfigError becomes the Python exception seaforce.ConfigError, a ValueError, with the
/// message unchanged: the same text the CLI prints ("controller.switching_gain = -1 is out of
/// range: allowed [0, 100] Nm").

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce::python {

void bind_errors(pybind11::module_& m) {
  auto& error = pybind11::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  // Shown as seaforce.ConfigError in tracebacks, the name users catch it by.
  error.attr("__module__") = "seaforce";
  error.doc() =
      "A rejected configuration: the message names the field (dotted path as in the YAML), the "
      "value and what is allowed, exactly as the CLI prints it. A subclass of ValueError.";
}

}  // namespace seaforce::python
