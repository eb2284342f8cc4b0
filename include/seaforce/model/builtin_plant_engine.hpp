#pragma once
/// seaforce's own physics: the SeaPlant of Eq. (8) plus the unilateral contact, behind the
/// PlantEngine interface.

#include "seaforce/model/human_parameters.hpp"
#include "seaforce/model/plant_engine.hpp"
#include "seaforce/model/plant_integration.hpp"
#include "seaforce/model/sea_parameters.hpp"
#include "seaforce/model/sea_plant.hpp"
#include "seaforce/model/unilateral_contact.hpp"

namespace seaforce {

class BuiltinPlantEngine final : public PlantEngine {
 public:
  /// Validates both parameter sets (ConfigError).
  BuiltinPlantEngine(const SeaParameters& plant, const ContactParameters& contact,
                     PlantIntegrator integrator = PlantIntegrator::kRk4);

  void reset(const SeaState& state, const LinkLoad& initial_load) noexcept override;
  void advance(double motor_torque, double t_start, double period, int substeps,
               LinkLoadSource& load) noexcept override {
    advance_with(motor_torque, t_start, period, substeps, load);
  }

  /// advance() for any type with `LinkLoad load(double t, const SeaState&) noexcept`: a caller
  /// that knows its concrete load type (SimulatedSea) gets the whole period inlined, with no
  /// virtual call per sub-step.
  template <class Load>
  void advance_with(double motor_torque, double t_start, double period, int substeps,
                    Load& load) noexcept {
    const int n = substeps > 0 ? substeps : 1;
    const double h = period / n;
    LinkLoad human = human_load_;
    plant_.step_substeps(motor_torque, n, h, [&](int i, const SeaState& s) noexcept {
      human = load.load(t_start + i * h, s);
      return contact_.enabled() ? combine(human, contact_.load(s)) : human;
    });
    human_load_ = human;
  }

  [[nodiscard]] const SeaState& state() const noexcept override { return plant_.state(); }
  [[nodiscard]] double spring_torque() const noexcept override { return plant_.spring_torque(); }
  [[nodiscard]] double contact_torque() const noexcept override {
    return contact_.torque(plant_.state());
  }
  /// tau_human = tau_load of the human's part, with its inertia's reaction J theta_h''.
  [[nodiscard]] double human_torque() const noexcept override {
    const SeaState& s = plant_.state();
    return human_load_.torque_at(s.theta_h, s.omega_h) +
           human_load_.inertia * plant_.link_acceleration();
  }
  [[nodiscard]] double link_acceleration() const noexcept override {
    return plant_.link_acceleration();
  }

  [[nodiscard]] const SeaPlant& plant() const noexcept { return plant_; }
  [[nodiscard]] const UnilateralContact& contact() const noexcept { return contact_; }
  /// The human's load of the last sub-step.
  [[nodiscard]] const LinkLoad& human_load() const noexcept { return human_load_; }

 private:
  SeaPlant plant_;
  UnilateralContact contact_;
  LinkLoad human_load_;
};

}  // namespace seaforce
