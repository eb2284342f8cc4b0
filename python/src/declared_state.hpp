#pragma once
/// Read-only Python attributes from a state's visit(): a law's State (and the building blocks'
/// states it nests) declares its fields once, with unit and description, and Python shows them
/// as they are; a nested section is an attribute holding the nested state (by reference).
///
///   StructBinder<Resonator::State> b(m, "ResonatorState", "...");
///   bind_declared_state(b);
///   b.finish();

#include <pybind11/pybind11.h>

#include <string>
#include <string_view>

#include "declared_fields.hpp"
#include "seaforce/core/field_spec.hpp"
#include "struct_binder.hpp"

namespace seaforce::python {

namespace declared_detail {

// A State is one fixed struct (no field depends on a setting), so its members are bound by
// their offset in a default-constructed sample.
template <class T>
class StateBinder {
 public:
  StateBinder(StructBinder<T>& binder, const T& sample) : binder_(binder), sample_(sample) {}

  template <class M>
  void field(std::string_view name, M& member, const FieldSpec& spec) {
    const std::ptrdiff_t at = offset(&member);
    binder_.computed(
        std::string(name),
        [at](const T& self) {
          return *reinterpret_cast<const M*>(reinterpret_cast<const char*>(&self) + at);
        },
        attribute_doc(spec));
  }
  template <class S>
  void section(std::string_view name, S& nested) {
    namespace py = pybind11;
    const std::ptrdiff_t at = offset(&nested);
    binder_.computed(
        std::string(name),
        [at](py::object self) {
          const T& value = self.cast<const T&>();
          const S* member = reinterpret_cast<const S*>(reinterpret_cast<const char*>(&value) + at);
          return py::cast(member, py::return_value_policy::reference_internal, self);
        },
        "nested state");
  }

 private:
  std::ptrdiff_t offset(const void* member) const {
    return static_cast<const char*>(member) - reinterpret_cast<const char*>(&sample_);
  }

  StructBinder<T>& binder_;
  const T& sample_;
};

}  // namespace declared_detail

/// The fields T::visit() declares, as read-only attributes.
template <class T>
void bind_declared_state(StructBinder<T>& binder) {
  T sample{};
  declared_detail::StateBinder<T> visitor(binder, sample);
  sample.visit(visitor);
}

}  // namespace seaforce::python
