#include "seaforce/control/controller_registry.hpp"

#include <utility>

namespace seaforce {

namespace {
constexpr bool is_known(ControllerKind kind) noexcept {
  return static_cast<std::size_t>(kind) < kControllerRegistry.size();
}

template <std::size_t... I>
bool law_outputs_sliding_variable(std::size_t law, std::index_sequence<I...>) noexcept {
  return ((law == I &&
           std::variant_alternative_t<I, ControllerLaws::Variant>::kOutputsSlidingVariable) ||
          ...);
}
template <std::size_t... I>
bool law_outputs_reference_model_torque(std::size_t law, std::index_sequence<I...>) noexcept {
  return ((law == I &&
           std::variant_alternative_t<I, ControllerLaws::Variant>::kOutputsReferenceModelTorque) ||
          ...);
}
}  // namespace

const ControllerRow& controller_row(ControllerKind kind) noexcept {
  return kControllerRegistry[is_known(kind) ? static_cast<std::size_t>(kind) : 0];
}

std::string_view to_string(ControllerKind kind) noexcept {
  return is_known(kind) ? controller_row(kind).name : "unknown";
}

std::optional<ControllerKind> parse_controller_kind(std::string_view name) noexcept {
  for (const ControllerRow& row : kControllerRegistry) {
    if (row.name == name) return row.kind;
  }
  return std::nullopt;
}

std::string_view describe(ControllerKind kind) noexcept {
  return is_known(kind) ? controller_row(kind).description : "unknown controller kind";
}

bool outputs_sliding_variable(ControllerKind kind) noexcept {
  return is_known(kind) &&
         law_outputs_sliding_variable(controller_row(kind).law,
                                      std::make_index_sequence<ControllerLaws::size>{});
}

bool outputs_reference_model_torque(ControllerKind kind) noexcept {
  return is_known(kind) &&
         law_outputs_reference_model_torque(controller_row(kind).law,
                                            std::make_index_sequence<ControllerLaws::size>{});
}

}  // namespace seaforce
