#pragma once
/// Builds a Scenario from layered sources: the built-in defaults, then YAML files or strings,
/// then `dotted.key=value` overrides, in the order they are given. Remembers which fields were
/// set and where (file and line, or the override), so that
///   - the controller's nominal model follows the plant: each controller.nominal.X that no source
///     set takes the value of plant.X (spring_stiffness, motor_inertia, link_inertia,
///     torque_constant), so a file that changes the plant describes a controller that knows it
///     unless it says otherwise;
///   - a value rejected by Scenario::validate() is reported at the line that set it;
///   - a surface gain left at `auto` that the controller rejects once it is derived from the
///     nominal model is reported with the inputs it was derived from and where they were set.
///
///   ScenarioBuilder b;
///   b.merge_file("configs/fig6_ila.yaml");
///   b.apply_override("controller.kind=ilar");
///   Scenario s = b.build();   // resolves the nominal model, validates, throws ConfigError
///
/// Error messages have the shape
///   configs/x.yaml:12: plant.spring_stiffness = -1 is out of range: allowed (0, 1e+06] Nm/rad
///   --set 'plant.spring_stifness=2': unknown key 'plant.spring_stifness' (did you mean ...?)

#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "seaforce/sim/scenario.hpp"

namespace seaforce {

class ScenarioBuilder {
 public:
  /// Starts from the built-in defaults with no field set.
  ScenarioBuilder() = default;
  /// Starts from base and counts every one of its fields as set (no nominal-model following).
  explicit ScenarioBuilder(const Scenario& base);

  /// Reads a YAML file (a map of sections) on top of the current values.
  void merge_file(const std::filesystem::path& file);
  /// The same for YAML text; source_name stands for the file in messages.
  void merge_yaml(std::string_view yaml, std::string_view source_name);
  /// The same for the content of one section ("controller"): yaml is the map a scenario file
  /// writes under `section:`, and messages give its lines and the fields' full paths.
  void merge_section_yaml(std::string_view section, std::string_view yaml,
                          std::string_view source_name);
  /// "dotted.key=value"; the value is read as a YAML scalar would be.
  void apply_override(std::string_view assignment);
  /// Sets one field from text; origin names the source in messages (e.g. "python").
  void set(std::string_view path, std::string_view value, std::string_view origin);

  /// A value of a section that another layer declares, kept as text with where it was set.
  struct SectionEntry {
    std::string path;    ///< "realtime.supervisor.missing_limit"
    std::string value;   ///< as written
    std::string origin;  ///< "configs/x.yaml:12", "--set '...'"
  };
  /// Accepts the top-level section `name` (e.g. "realtime", whose keys seaforce::rt declares):
  /// its scalars, nested or dotted, in files and --set, are collected in order instead of set,
  /// for that layer to check and apply (section_entries()). Without this call the section is
  /// an unknown key, as any other.
  void accept_section(std::string name);
  /// The entries of the accepted sections, in the order they were read.
  [[nodiscard]] const std::vector<SectionEntry>& section_entries() const noexcept {
    return entries_;
  }

  /// True when a source set this field.
  [[nodiscard]] bool is_set(std::string_view path) const;
  /// Where the field was set ("configs/x.yaml:12", "--set 'k=v'"), or empty.
  [[nodiscard]] std::string origin(std::string_view path) const;

  /// The values as set so far, without the nominal-model rule and without validation.
  [[nodiscard]] const Scenario& current() const noexcept { return scenario_; }
  /// Applies the nominal-model rule, validates (Scenario::validate()) and returns the scenario.
  /// Throws ConfigError prefixed with the origin of the offending field.
  [[nodiscard]] Scenario build() const;
  /// build() without validation, for tools that report problems themselves.
  [[nodiscard]] Scenario resolve() const;

 private:
  /// Configures the controller as a run would (make_controller) and, when it rejects a gain
  /// derived from `auto`, throws ConfigError saying what it was derived from and where those
  /// inputs were set.
  void check_derived_values(const Scenario& resolved) const;
  /// "controller.nominal.motor_inertia = 1e-12 (follows plant.motor_inertia, from --set ...)".
  [[nodiscard]] std::string value_and_origin(const Scenario& resolved, std::string_view path) const;
  /// "configs/x.yaml:12: ", where the field at path (or the plant field a nominal one
  /// follows) was set; the last source read when none set it.
  [[nodiscard]] std::string where_set(const std::string& path) const;
  /// What the message adds on a field no source set: " (controller.nominal.k follows plant.k)"
  /// or " (plant.k is not set: it has its default value 1.04)"; empty for a field set.
  [[nodiscard]] std::string how_set(const Scenario& resolved, const std::string& path) const;
  /// Where the first of these inputs that a source set was set (a nominal field counts as set
  /// where the plant field it follows was), or the last source read.
  [[nodiscard]] std::string input_origin(std::span<const std::string_view> inputs) const;

  Scenario scenario_;
  std::map<std::string, std::string, std::less<>> origins_;  ///< path -> where it was set
  /// True when path lies in a section given to accept_section().
  [[nodiscard]] bool in_accepted_section(std::string_view path) const;

  std::string last_source_ = "the built-in defaults";
  std::vector<std::string> accepted_sections_;
  std::vector<SectionEntry> entries_;
};

}  // namespace seaforce
