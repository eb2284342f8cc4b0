#include "seaforce/control/controller_config.hpp"

#include "seaforce/core/field_values.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

namespace {
std::vector<std::string> paths_of(const LawParameters& law) {
  std::vector<std::string> paths;
  std::visit(
      [&](const auto& p) {
        for (const FieldValue& f : field_values(p)) paths.push_back(f.path);
      },
      law);
  return paths;
}

std::vector<FieldValue> values_of(const LawParameters& law) {
  return std::visit([](const auto& p) { return field_values(p); }, law);
}
}  // namespace

ControllerConfig::ControllerConfig(ControllerKind kind)
    : kind_(kind), law_(controller_row(kind).preset()) {}

void ControllerConfig::set_kind(ControllerKind kind) {
  if (kind == kind_) return;
  const std::vector<FieldValue> preset = values_of(controller_row(kind_).preset());
  std::vector<FieldValue> changed;
  for (const FieldValue& field : values_of(law_)) {
    bool as_preset = false;
    for (const FieldValue& p : preset) {
      if (p.path == field.path) as_preset = same_value(p.value, field.value);
    }
    if (!as_preset) changed.push_back(field);
  }
  LawParameters next = controller_row(kind).preset();
  std::visit([&](auto& p) { assign_field_values(p, changed); }, next);
  law_ = std::move(next);
  kind_ = kind;
}

std::optional<std::string> ControllerConfig::validate(const std::string& prefix) const {
  if (static_cast<std::size_t>(kind_) >= kControllerRegistry.size()) {
    return prefix + ".kind: unknown controller kind";
  }
  const ControllerRow& row = controller_row(kind_);
  if (law_.index() != row.law || paths_of(law_) != paths_of(row.preset())) {
    return prefix + ".kind = " + std::string(row.name) +
           ": the parameters held are not those of this kind's law (build the config with "
           "ControllerConfig(kind) or set_kind())";
  }
  return std::visit([&prefix](const auto& p) { return p.validate(prefix); }, law_);
}

SurfaceGains resolve_surface_gains(const ControllerConfig& config) {
  const double* lambda1 = find_number(config, "lambda1");
  const double* lambda2 = find_number(config, "lambda2");
  return resolve_surface_gains(lambda1 != nullptr ? *lambda1 : kNaN,
                               lambda2 != nullptr ? *lambda2 : kNaN, config.nominal());
}

}  // namespace seaforce
