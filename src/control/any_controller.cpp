#include "seaforce/control/any_controller.hpp"

#include <utility>

#include "seaforce/core/config_error.hpp"

namespace seaforce {

namespace {
// The law at the same position in ControllerLaws as its Parameters in LawParameters.
template <std::size_t... I>
AnyController::Law build_law(const LawParameters& parameters, double dt,
                             std::index_sequence<I...>) {
  std::optional<AnyController::Law> law;
  ((parameters.index() == I ? (void)law.emplace(std::in_place_index<I>, std::get<I>(parameters), dt)
                            : (void)0),
   ...);
  return std::move(*law);
}

AnyController::Law build_law(const ControllerConfig& config, double dt) {
  if (auto error = config.validate()) throw ConfigError(*error);
  return build_law(config.law(), dt, std::make_index_sequence<ControllerLaws::size>{});
}
}  // namespace

AnyController::AnyController() : AnyController(ControllerConfig{}, 1.0 / 3000.0) {}

AnyController::AnyController(const ControllerConfig& config, double dt)
    : config_(config), dt_(dt), law_(build_law(config, dt)) {}

void AnyController::configure(const ControllerConfig& config, double dt) {
  Law law = build_law(config, dt);
  law_ = std::move(law);
  config_ = config;
  dt_ = dt;
}

void AnyController::reset() noexcept {
  std::visit([](auto& law) noexcept { law.reset(); }, law_);
}

AnyController::State AnyController::state() const noexcept {
  return std::visit([](const auto& law) noexcept -> State { return law.state(); }, law_);
}

LawImage AnyController::image() const noexcept {
  return visit_law(law_, [](const auto& law) noexcept { return save_image(law); });
}

AnyController make_controller(const ControllerConfig& config, double dt) {
  return AnyController(config, dt);
}

}  // namespace seaforce
