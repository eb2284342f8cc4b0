#pragma once
/// Binds a plain C++ aggregate (parameters, states, analysis results) as a Python class whose
/// attributes are the struct's fields, with a keyword constructor (every field optional, the
/// C++ defaults otherwise), __repr__, __eq__ and to_dict():
///
///   StructBinder<PdLoop>(m, "PdLoop", "...")
///       .field("spring_stiffness", &PdLoop::spring_stiffness, "k [Nm/rad]")
///       .finish();
///   // Python: seaforce.PdLoop(human_inertia=0.01).to_dict()

#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace seaforce::python {

template <class T>
class StructBinder {
 public:
  StructBinder(pybind11::handle scope, const char* name, const char* doc)
      : cls_(scope, name, doc), names_(std::make_shared<std::vector<std::string>>()) {}

  /// A read-write field.
  template <class M>
  StructBinder& field(const char* name, M T::*member, const char* doc) {
    cls_.def_readwrite(name, member, doc);
    names_->push_back(name);
    return *this;
  }
  /// A read-only field (state, results).
  template <class M>
  StructBinder& readonly(const char* name, M T::*member, const char* doc) {
    cls_.def_readonly(name, member, doc);
    names_->push_back(name);
    return *this;
  }

  /// A read-write attribute through a getter and a setter (declared_fields.hpp).
  template <class Getter, class Setter>
  StructBinder& property(const std::string& name, Getter getter, Setter setter,
                         const std::string& doc) {
    cls_.def_property(name.c_str(), getter, setter, doc.c_str());
    names_->push_back(name);
    return *this;
  }

  /// A read-only computed attribute (e.g. a std::vector member returned as a numpy array).
  template <class Getter>
  StructBinder& computed(const std::string& name, Getter getter, const std::string& doc) {
    cls_.def_property_readonly(name.c_str(), getter, doc.c_str());
    names_->push_back(name);
    return *this;
  }

  /// The constructor, __repr__, __eq__ and to_dict, over the fields declared so far.
  pybind11::class_<T>& finish() {
    namespace py = pybind11;
    auto names = names_;
    const std::string type_name = py::str(cls_.attr("__name__")).cast<std::string>();
    cls_.def(py::init([names, type_name](const py::kwargs& kwargs) {
      T value{};
      py::object view = py::cast(&value, py::return_value_policy::reference);
      for (const auto& item : kwargs) {
        const auto key = item.first.cast<std::string>();
        if (std::find(names->begin(), names->end(), key) == names->end()) {
          throw py::type_error(type_name + "() got an unexpected keyword argument '" + key + "'");
        }
        py::setattr(view, item.first, item.second);
      }
      return value;
    }));
    cls_.def(
        "to_dict",
        [names](py::object self) {
          py::dict out;
          for (const std::string& name : *names) {
            py::object value = self.attr(name.c_str());
            out[py::str(name)] = py::hasattr(value, "to_dict") ? value.attr("to_dict")() : value;
          }
          return out;
        },
        "The fields as a dict (nested structs as dicts).");
    cls_.def("__eq__", [names](py::object self, py::object other) {
      if (!py::isinstance(other, py::type::of(self))) return false;
      for (const std::string& name : *names) {
        if (!values_equal(self.attr(name.c_str()), other.attr(name.c_str()))) return false;
      }
      return true;
    });
    cls_.def("__repr__", [names, type_name](py::object self) {
      std::string text = type_name + "(";
      for (std::size_t i = 0; i < names->size(); ++i) {
        if (i > 0) text += ", ";
        text += (*names)[i] + "=" + py::repr(self.attr((*names)[i].c_str())).cast<std::string>();
      }
      return text + ")";
    });
    return cls_;
  }

  [[nodiscard]] pybind11::class_<T>& cls() noexcept { return cls_; }

 private:
  /// Field equality: NaN equals NaN (an unset "auto" gain is the same in both), arrays compare
  /// element-wise, nested structs by their own __eq__.
  static bool values_equal(pybind11::handle a, pybind11::handle b) {
    namespace py = pybind11;
    if (PyFloat_Check(a.ptr()) && PyFloat_Check(b.ptr())) {
      const double x = a.cast<double>();
      const double y = b.cast<double>();
      return x == y || (std::isnan(x) && std::isnan(y));
    }
    const py::module_ numpy = py::module_::import("numpy");
    if (py::isinstance(a, numpy.attr("ndarray")) || py::isinstance(b, numpy.attr("ndarray"))) {
      const py::object same = numpy.attr("array_equal")(a, b, py::arg("equal_nan") = true);
      return PyObject_IsTrue(same.ptr()) == 1;
    }
    return a.equal(b);
  }

  pybind11::class_<T> cls_;
  std::shared_ptr<std::vector<std::string>> names_;
};

}  // namespace seaforce::python
