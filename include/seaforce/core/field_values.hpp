#pragma once
/// The fields a struct declares in its visit(), addressed by dotted path ("resonator.gain"):
/// read one, find one to assign, or copy the values of every field two structs share.
///
///   if (double* gain = find_number(parameters, "switching_gain")) *gain = 0.2;
///   std::vector<FieldValue> values = field_values(parameters);

#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/field_spec.hpp"

namespace seaforce {

/// One declared number or flag: its dotted path, its value and its declaration.
struct FieldValue {
  std::string path;
  std::variant<double, bool> value;
  FieldSpec spec;
};

namespace field_detail {
/// Walks the declared fields with their dotted paths and calls on(path, member, spec).
template <class On>
class PathWalker {
 public:
  explicit PathWalker(On& on) : on_(on) {}
  template <class T>
  void field(std::string_view name, T& member, const FieldSpec& spec) {
    on_(path(name), member, spec);
  }
  template <class T>
  void section(std::string_view name, T& nested) {
    const std::string outer = prefix_;
    prefix_ = path(name);
    nested.visit(*this);
    prefix_ = outer;
  }

 private:
  [[nodiscard]] std::string path(std::string_view name) const {
    return prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name);
  }
  On& on_;
  std::string prefix_;
};

template <class T, class On>
void walk(T& object, On on) {
  PathWalker<On> walker(on);
  object.visit(walker);
}
}  // namespace field_detail

/// Calls on(path, member, spec) for every field object declares, in declaration order, with
/// its dotted path below object ("resonator.gain"). A const object's walk must only read.
template <class T, class On>
void walk_fields(T& object, On on) {
  using Object = std::remove_const_t<T>;
  field_detail::walk(const_cast<Object&>(object), on);  // NOLINT: visit() serves setters too
}

/// The member of type Member declared at path, or nullptr.
template <class Member, class T>
[[nodiscard]] Member* find_member(T& object, std::string_view path) {
  Member* found = nullptr;
  field_detail::walk(object, [&](const std::string& p, auto& member, const FieldSpec&) {
    if constexpr (std::is_same_v<std::remove_reference_t<decltype(member)>, Member>) {
      if (p == path) found = &member;
    }
  });
  return found;
}

namespace field_detail {
template <class Member, class T>
Member* find(T& object, std::string_view path) {
  return find_member<Member>(object, path);
}
}  // namespace field_detail

/// Every declared number and flag of object, in declaration order.
template <class T>
[[nodiscard]] std::vector<FieldValue> field_values(const T& object) {
  std::vector<FieldValue> values;
  walk_fields(object, [&](const std::string& path, auto& member, const FieldSpec& spec) {
    using Member = std::remove_reference_t<decltype(member)>;
    if constexpr (std::is_same_v<Member, double> || std::is_same_v<Member, bool>) {
      values.push_back({path, member, spec});
    }
  });
  return values;
}

/// The number declared at path, or nullptr when object declares no number there.
template <class T>
[[nodiscard]] double* find_number(T& object, std::string_view path) {
  return field_detail::find<double>(object, path);
}
template <class T>
[[nodiscard]] const double* find_number(const T& object, std::string_view path) {
  return field_detail::find<double>(const_cast<T&>(object), path);  // NOLINT: only read
}

/// The boolean declared at path, or nullptr.
template <class T>
[[nodiscard]] bool* find_flag(T& object, std::string_view path) {
  return field_detail::find<bool>(object, path);
}
template <class T>
[[nodiscard]] const bool* find_flag(const T& object, std::string_view path) {
  return field_detail::find<bool>(const_cast<T&>(object), path);  // NOLINT: only read
}

/// Assigns every value whose path object declares with the same type; the others are ignored.
template <class T>
void assign_field_values(T& object, const std::vector<FieldValue>& values) {
  field_detail::walk(object, [&](const std::string& path, auto& member, const FieldSpec&) {
    using Member = std::remove_reference_t<decltype(member)>;
    if constexpr (std::is_same_v<Member, double> || std::is_same_v<Member, bool>) {
      for (const FieldValue& v : values) {
        if (v.path != path) continue;
        if (const Member* value = std::get_if<Member>(&v.value)) member = *value;
      }
    }
  });
}

/// The same value in the sense of the field table: NaN (`auto`) equals NaN.
[[nodiscard]] inline bool same_value(const std::variant<double, bool>& a,
                                     const std::variant<double, bool>& b) noexcept {
  if (a.index() != b.index()) return false;
  if (const double* x = std::get_if<double>(&a)) {
    const double y = std::get<double>(b);
    return *x == y || (*x != *x && y != y);
  }
  return std::get<bool>(a) == std::get<bool>(b);
}

}  // namespace seaforce
