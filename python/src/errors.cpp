/// seaforce::ConfigError becomes the Python exception seaforce.ConfigError, a ValueError, with the
/// message unchanged: the same text the CLI prints ("controller.switching_gain = -1 is out of
/// range: allowed [0, 100] Nm").

#include <pybind11/pybind11.h>

#include <cstring>
#include <exception>

#include "bindings.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce::python {

void bind_errors(pybind11::module_& m) {
  static auto& error =
      pybind11::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  // Shown as seaforce.ConfigError in tracebacks, the name users catch it by.
  error.attr("__module__") = "seaforce";
  error.doc() =
      "A rejected configuration: the message names the field (dotted path as in the YAML), the "
      "value and what is allowed, exactly as the CLI prints it. A subclass of ValueError.";
  // A message may quote bytes of a file that is not UTF-8 (a value written in Latin-1): decode
  // them as \xNN escapes, so that the user gets the ConfigError rather than a UnicodeDecodeError
  // raised while building it. Registered after register_exception, so tried before its
  // translator.
  pybind11::register_exception_translator([](std::exception_ptr pending) {
    if (!pending) return;
    try {
      std::rethrow_exception(pending);
    } catch (const ConfigError& e) {
      const char* what = e.what();
      pybind11::object message = pybind11::reinterpret_steal<pybind11::object>(PyUnicode_DecodeUTF8(
          what, static_cast<Py_ssize_t>(std::strlen(what)), "backslashreplace"));
      if (!message) return;  // the decoding raised (out of memory): that error stands
      PyErr_SetObject(error.ptr(), message.ptr());
    }
  });
}

}  // namespace seaforce::python
