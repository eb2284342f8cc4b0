#pragma once
/// Python attributes from a struct's visit(): every field it declares becomes a read-write
/// attribute with the declared unit and description, a nested section an attribute holding the
/// nested struct (by reference). For a law, the fields of every registry preset of that law
/// (ISM's visit() declares the boundary layer for ILA and the resonator for ILAR only).
///
///   StructBinder<ResonatorConfig> b(m, "ResonatorConfig", "...");
///   bind_declared_fields(b, {ResonatorConfig{}});
///   b.finish();

#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "seaforce/control/controller_registry.hpp"
#include "seaforce/core/field_spec.hpp"
#include "struct_binder.hpp"

namespace seaforce::python {

namespace declared_detail {

inline std::string attribute_doc(const FieldSpec& spec) {
  std::string doc(spec.doc);
  if (!spec.unit.empty()) doc += " [" + std::string(spec.unit) + "]";
  return doc;
}

// Binds the members of one sample by their offset in the struct, so that an attribute reaches
// its member whatever the instance's own visit() would declare.
template <class T>
class OffsetBinder {
 public:
  OffsetBinder(StructBinder<T>& binder, T& sample, std::vector<std::string>& seen)
      : binder_(binder), sample_(sample), seen_(seen) {}

  template <class M>
  void field(std::string_view name, M& member, const FieldSpec& spec) {
    if (!first(name)) return;
    const std::ptrdiff_t at = offset(&member);
    binder_.property(
        std::string(name), [at](const T& self) { return *member_at<const M>(self, at); },
        [at](T& self, const M& value) { *member_at<M>(self, at) = value; }, attribute_doc(spec));
  }
  template <class S>
  void section(std::string_view name, S& nested) {
    if (!first(name)) return;
    namespace py = pybind11;
    const std::ptrdiff_t at = offset(&nested);
    binder_.property(
        std::string(name),
        [at](py::object self) {
          return py::cast(member_at<S>(self.cast<T&>(), at),
                          py::return_value_policy::reference_internal, self);
        },
        [at](T& self, const S& value) { *member_at<S>(self, at) = value; }, "nested parameters");
  }

 private:
  template <class M, class Object>
  static M* member_at(Object& self, std::ptrdiff_t at) {
    using Byte = std::conditional_t<std::is_const_v<Object>, const char, char>;
    return reinterpret_cast<M*>(reinterpret_cast<Byte*>(&self) + at);
  }
  std::ptrdiff_t offset(const void* member) const {
    return static_cast<const char*>(member) - reinterpret_cast<const char*>(&sample_);
  }
  bool first(std::string_view name) {
    if (std::find(seen_.begin(), seen_.end(), name) != seen_.end()) return false;
    seen_.emplace_back(name);
    return true;
  }

  StructBinder<T>& binder_;
  T& sample_;
  std::vector<std::string>& seen_;
};

}  // namespace declared_detail

/// The union of the fields the samples declare, in declaration order.
template <class T>
void bind_declared_fields(StructBinder<T>& binder, std::vector<T> samples) {
  std::vector<std::string> seen;
  for (T& sample : samples) {
    declared_detail::OffsetBinder<T> visitor(binder, sample, seen);
    sample.visit(visitor);
  }
}

/// The presets of every registry row whose law is Law.
template <class Law>
std::vector<typename Law::Parameters> law_presets() {
  std::vector<typename Law::Parameters> presets;
  for (const ControllerRow& row : kControllerRegistry) {
    if (row.law == kLawIndex<Law>) {
      presets.push_back(std::get<typename Law::Parameters>(row.preset()));
    }
  }
  return presets;
}

}  // namespace seaforce::python
