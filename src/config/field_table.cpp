#include "seaforce/config/field_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "controller_fields.hpp"
#include "edit_distance.hpp"
#include "scalar_text.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

std::string_view to_string(FieldType type) noexcept {
  switch (type) {
    case FieldType::kNumber:
      return "number";
    case FieldType::kNumberOrAuto:
      return "number or auto";
    case FieldType::kInteger:
      return "integer";
    case FieldType::kUnsigned:
      return "unsigned integer";
    case FieldType::kBoolean:
      return "boolean";
    case FieldType::kEnum:
      return "enum";
    case FieldType::kString:
      return "string";
  }
  return "?";
}

namespace {

using config_detail::format_double;
using config_detail::format_number_or_auto;

// Enum names in declaration order: the enums of the shared headers are dense from 0, so the
// position in this list is the enumerator's value.
const std::vector<std::string> kScheduleNames = {"hold_release", "held", "free"};
const std::vector<std::string> kVoluntaryNames = {"none", "sine", "random"};
const std::vector<std::string> kVelocityEstimatorNames = {"pulse_timing", "finite_difference"};
const std::vector<std::string> kReferenceNames = {"sine", "step", "square", "chirp", "zero"};
const std::vector<std::string> kIntegratorNames = {"rk4", "exact", "exact_events"};
const std::vector<std::string> kEngineNames = {"builtin", "mujoco"};

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The allowed range of a plain numeric field is read from Scenario::validate() (probe_ranges()),
// so that the documentation and the check cannot disagree.
const std::string kFromValidate;

// One row of the table while it is built: the field, and a way to put a value into it that
// every check must reject (NaN, -inf or the lowest integer), to read its range from the message.
struct Entry {
  FieldInfo info;
  std::function<void(Scenario&)> poison;
};

// The builders below take an accessor: a generic lambda `[](auto& s) -> auto& {...}` that yields
// the member for a const and a non-const Scenario alike.
template <class Access>
Entry number(std::string path, Access access, std::string unit, std::string description,
             std::string allowed) {
  FieldInfo f{path, FieldType::kNumber, unit, std::move(description), std::move(allowed), {}, {},
              {}};
  f.get = [access](const Scenario& s) { return format_double(access(s)); };
  f.set = [access, path, unit](Scenario& s, std::string_view text) {
    access(s) = config_detail::parse_number(path, text, unit);
  };
  return {std::move(f), [access](Scenario& s) { access(s) = kNaN; }};
}

template <class Access>
Entry number_or_auto(std::string path, Access access, std::string unit, std::string description,
                     std::string allowed) {
  Entry e = number(path, access, unit, std::move(description), std::move(allowed));
  e.poison = [access](Scenario& s) { access(s) = -kInf; };  // NaN means auto
  FieldInfo& f = e.info;
  f.type = FieldType::kNumberOrAuto;
  f.get = [access](const Scenario& s) { return format_number_or_auto(access(s)); };
  f.set = [access, path, unit](Scenario& s, std::string_view text) {
    access(s) = config_detail::parse_number_or_auto(path, text, unit);
  };
  return e;
}

template <class Access>
Entry integer(std::string path, Access access, std::string unit, std::string description,
              std::string allowed) {
  FieldInfo f{path, FieldType::kInteger, unit, std::move(description), std::move(allowed), {}, {},
              {}};
  f.get = [access](const Scenario& s) { return std::to_string(access(s)); };
  f.set = [access, path](Scenario& s, std::string_view text) {
    using T = std::remove_reference_t<decltype(access(s))>;
    const long long value = config_detail::parse_integer(path, text);
    if (value < std::numeric_limits<T>::min() || value > std::numeric_limits<T>::max()) {
      throw ConfigError(path + " = " + config_detail::quoted(text) +
                        " is too large: expected an integer in [" +
                        std::to_string(std::numeric_limits<T>::min()) + ", " +
                        std::to_string(std::numeric_limits<T>::max()) + "]");
    }
    access(s) = static_cast<T>(value);
  };
  return {std::move(f), [access](Scenario& s) {
            using T = std::remove_reference_t<decltype(access(s))>;
            access(s) = std::numeric_limits<T>::min();
          }};
}

template <class Access>
Entry unsigned_integer(std::string path, Access access, std::string description) {
  FieldInfo f{path, FieldType::kUnsigned, "", std::move(description), "[0, 2^64 - 1]", {}, {}, {}};
  f.get = [access](const Scenario& s) { return std::to_string(access(s)); };
  f.set = [access, path](Scenario& s, std::string_view text) {
    access(s) = config_detail::parse_unsigned(path, text);
  };
  return {std::move(f), {}};
}

template <class Access>
Entry boolean(std::string path, Access access, std::string description) {
  FieldInfo f{path, FieldType::kBoolean, "", std::move(description), "true, false", {}, {}, {}};
  f.get = [access](const Scenario& s) { return std::string(access(s) ? "true" : "false"); };
  f.set = [access, path](Scenario& s, std::string_view text) {
    access(s) = config_detail::parse_boolean(path, text);
  };
  return {std::move(f), {}};
}

template <class Access>
Entry enumeration(std::string path, Access access, const std::vector<std::string>& names,
                  std::string description) {
  FieldInfo f{path, FieldType::kEnum, "", std::move(description), join(names), names, {}, {}};
  f.get = [access, &names](const Scenario& s) {
    const auto index = static_cast<std::size_t>(access(s));
    return index < names.size() ? names[index] : "invalid(" + std::to_string(index) + ")";
  };
  f.set = [access, path, &names](Scenario& s, std::string_view text) {
    using E = std::remove_reference_t<decltype(access(s))>;
    access(s) = static_cast<E>(config_detail::parse_choice(path, text, names));
  };
  return {std::move(f), {}};
}

template <class Access>
Entry free_text(std::string path, Access access, std::string description) {
  FieldInfo f{path, FieldType::kString, "", std::move(description), "any text", {}, {}, {}};
  f.get = [access](const Scenario& s) { return access(s); };
  f.set = [access](Scenario& s, std::string_view value) { access(s) = std::string(value); };
  return {std::move(f), {}};
}

// F(plant.spring_stiffness) expands to the path "plant.spring_stiffness" and its accessor, so
// that a key is the C++ member's name by construction.
#define F(member) \
#member, [](auto& s) -> auto& { return s.member; }

std::vector<Entry> make_entries() {
  std::vector<Entry> t;
  t.push_back(free_text(F(name), "short identifier of the scenario (file names, reports)"));
  t.push_back(free_text(F(description), "one line shown by `seaforce scenarios`"));

  // plant: the true actuator, Eq. (8) and Table 1.
  t.push_back(
      number(F(plant.spring_stiffness), "Nm/rad", "spring stiffness k (Table 1)", kFromValidate));
  t.push_back(number(F(plant.spring_damping), "Nm s/rad", "internal damping d_s of the spring",
                     kFromValidate));
  t.push_back(number(F(plant.torque_constant), "Nm/A", "motor torque constant k_t (Table 1)",
                     kFromValidate));
  t.push_back(
      number(F(plant.motor_inertia), "kg m^2", "motor inertia J_m (Table 1)", kFromValidate));
  t.push_back(number(F(plant.link_inertia), "kg m^2",
                     "link inertia J_l: 0.00025 wood frame, 0.0039 metal support (Table 1)",
                     kFromValidate));
  t.push_back(number(F(plant.motor_friction), "Nm",
                     "motor Coulomb friction (not in Table 1; ERRATA 12)", kFromValidate));
  t.push_back(
      number(F(plant.motor_viscous_friction), "Nm s/rad", "motor viscous friction", kFromValidate));
  t.push_back(number(F(plant.link_viscous_friction), "Nm s/rad",
                     "viscous friction of the link bearing", kFromValidate));
  t.push_back(number(F(plant.motor_torque_limit), "Nm",
                     "saturation of the torque the drive delivers", kFromValidate));

  // human: a time-varying impedance plus active torques.
  t.push_back(enumeration(F(human.schedule), kScheduleNames,
                          "hold_release: held until release_time then released (Figs. 4-9); "
                          "held: the whole run; free: never held"));
  t.push_back(
      number(F(human.stiffness), "Nm/rad", "impedance stiffness K while held", kFromValidate));
  t.push_back(
      number(F(human.damping), "Nm s/rad", "impedance damping B while held", kFromValidate));
  t.push_back(
      number(F(human.inertia), "kg m^2", "inertia J added to the link while held", kFromValidate));
  t.push_back(number(F(human.released_stiffness), "Nm/rad", "stiffness K after the release",
                     kFromValidate));
  t.push_back(
      number(F(human.released_damping), "Nm s/rad", "damping B after the release", kFromValidate));
  t.push_back(
      number(F(human.released_inertia), "kg m^2", "inertia J after the release", kFromValidate));
  t.push_back(number(F(human.release_time), "s",
                     "when the hand lets go (schedule hold_release); at most sim.duration",
                     kFromValidate));
  t.push_back(number(F(human.release_duration), "s",
                     "length of the smooth held-to-released transition; 0 = a step",
                     kFromValidate));
  t.push_back(
      number(F(human.rest_angle), "rad", "equilibrium angle of the impedance", kFromValidate));
  t.push_back(enumeration(F(human.voluntary), kVoluntaryNames,
                          "voluntary torque: none, a sine, or band-limited Gaussian noise"));
  t.push_back(number(F(human.voluntary_amplitude), "Nm",
                     "voluntary torque amplitude (sine) or RMS (random)", kFromValidate));
  t.push_back(number(F(human.voluntary_frequency), "Hz",
                     "voluntary sine frequency, or the noise cut-off", kFromValidate));
  t.push_back(
      number(F(human.tremor_amplitude), "Nm", "physiological tremor amplitude", kFromValidate));
  t.push_back(number(F(human.tremor_frequency), "Hz", "tremor frequency (8-12 Hz physiological)",
                     kFromValidate));
  t.push_back(number(F(human.reflex_stiffness), "Nm/rad",
                     "delayed stretch reflex while held: stiffness; 0 disables", kFromValidate));
  t.push_back(number(F(human.reflex_damping), "Nm s/rad", "stretch reflex damping; 0 disables",
                     kFromValidate));
  t.push_back(number(F(human.reflex_delay), "s", "stretch reflex latency d", kFromValidate));

  // contact: a unilateral spring-damper (the semi-rigid body of Fig. 14).
  t.push_back(boolean(F(contact.enabled), "whether the link can hit the semi-rigid body"));
  t.push_back(number(F(contact.position), "rad", "link angle where contact begins", kFromValidate));
  t.push_back(
      number(F(contact.side), "", "+1: contact for theta_h > position; -1: below", "-1, 1"));
  t.push_back(number(F(contact.stiffness), "Nm/rad", "contact stiffness", kFromValidate));
  t.push_back(number(F(contact.damping), "Nm s/rad", "contact damping", kFromValidate));

  // sensors: the measurement chain (ERRATA 11).
  t.push_back(number(F(sensors.encoder_resolution_deg), "deg",
                     "resolution of both encoders (0.018 on the prototype); 0 = no quantisation",
                     kFromValidate));
  t.push_back(enumeration(F(sensors.velocity_estimator), kVelocityEstimatorNames,
                          "pulse_timing: encoder pulse inter-periods (the prototype); "
                          "finite_difference: low-passed backward difference"));
  t.push_back(number(F(sensors.pulse_timer_resolution), "s",
                     "tick of the edge time stamps; at most one plant sub-step", kFromValidate));
  t.push_back(
      number(F(sensors.pulse_timeout), "s",
             "no encoder edge for this long: the velocity reads zero; at least one control period",
             kFromValidate));
  t.push_back(number(F(sensors.velocity_cutoff), "Hz",
                     "low-pass of the finite-difference velocity; at most half sim.control_rate",
                     kFromValidate));
  t.push_back(number(
      F(sensors.acceleration_cutoff), "Hz",
      "second-order low-pass of the link acceleration estimate; at most half sim.control_rate",
      kFromValidate));
  t.push_back(number(F(sensors.angle_noise), "rad",
                     "standard deviation of white noise on both angles", kFromValidate));
  t.push_back(integer(F(sensors.actuation_delay_samples), "",
                      "the command is applied this many control periods later", kFromValidate));

  // reference: the desired spring torque tau_d(t).
  t.push_back(enumeration(F(reference.kind), kReferenceNames,
                          "shape of tau_d: sine, step, square (repeated steps), chirp (linear "
                          "sweep from frequency to frequency_end), zero"));
  t.push_back(number(F(reference.amplitude), "Nm", "amplitude of tau_d", kFromValidate));
  t.push_back(
      number(F(reference.frequency), "Hz", "frequency (sine, square; chirp start)", kFromValidate));
  t.push_back(number(F(reference.frequency_end), "Hz", "chirp end frequency", kFromValidate));
  t.push_back(number(F(reference.offset), "Nm", "constant added to tau_d", kFromValidate));
  t.push_back(number(F(reference.start_time), "s",
                     "tau_d starts (or steps) at this time; at most sim.duration", kFromValidate));

  // controller: the kind, then the fields of the kinds' laws (controller_fields.cpp).
  for (FieldInfo& f : config_detail::controller_fields()) t.push_back({std::move(f), {}});

  // sim: the simulation settings.
  t.push_back(number(F(sim.duration), "s", "length of the run", kFromValidate));
  t.push_back(
      number(F(sim.control_rate), "Hz", "controller frequency (zero-order hold)", kFromValidate));
  t.push_back(integer(F(sim.plant_substeps), "", "plant integration steps per control period",
                      kFromValidate));
  t.push_back(enumeration(F(sim.integrator), kIntegratorNames,
                          "rk4: classical Runge-Kutta; exact: zero-order-hold exact "
                          "discretisation of the linear part; exact_events: the same with the "
                          "motor's Coulomb friction stops and breakaways located exactly"));
  t.push_back(
      enumeration(F(sim.engine), kEngineNames,
                  "builtin: seaforce's plant; mujoco: a MuJoCo model (when built with it)"));
  t.push_back(
      free_text(F(sim.mujoco_model), "MJCF file for the mujoco engine; empty = the shipped one"));
  t.push_back(free_text(F(sim.mujoco_motor_joint),
                        "MJCF hinge of the rotor (theta_m, takes the motor torque)"));
  t.push_back(free_text(F(sim.mujoco_link_joint), "MJCF hinge whose body is the link (theta_h)"));
  t.push_back(free_text(F(sim.mujoco_spring),
                        "MJCF fixed tendon or hinge whose stiffness is the spring k"));
  t.push_back(free_text(F(sim.mujoco_human_body),
                        "MJCF body carrying the human inertia; empty = the link body"));
  t.push_back(free_text(F(sim.mujoco_obstacle_geom),
                        "MJCF geom of the impact test's obstacle; empty = none"));
  t.push_back(boolean(F(sim.mujoco_use_model_parameters),
                      "true: the MJCF is the truth; false: plant and contact overwrite its "
                      "stiffness, inertias, frictions and contact"));
  t.push_back(unsigned_integer(F(sim.seed), "seeds every random source of the run"));
  return t;
}

#undef F

std::vector<std::string> make_sections(const std::vector<FieldInfo>& fields) {
  std::vector<std::string> sections;
  for (const FieldInfo& f : fields) {
    for (std::size_t dot = f.path.find('.'); dot != std::string::npos;
         dot = f.path.find('.', dot + 1)) {
      std::string section = f.path.substr(0, dot);
      if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
        sections.push_back(std::move(section));
      }
    }
  }
  return sections;
}

std::string_view parent_of(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : path.substr(0, dot);
}

std::string_view leaf_of(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

// The allowed range of one field as Scenario::validate() states it: the poisoned default
// scenario must be rejected with "<path> = <value> is out of range: allowed <range> <unit>".
std::string probe_range(const Entry& entry) {
  Scenario s;
  entry.poison(s);
  const std::optional<std::string> problem = s.validate();
  if (!problem) return "not checked by Scenario::validate()";
  const std::string& message = *problem;
  const std::string_view marker = "is out of range: allowed ";
  const auto at = message.find(marker);
  if (message.rfind(entry.info.path + " = ", 0) != 0 || at == std::string::npos) {
    return "see Scenario::validate()";
  }
  const std::size_t begin = at + marker.size();
  const std::size_t end = message.find_first_of("])", begin + 1);
  if (end == std::string::npos) return "see Scenario::validate()";
  std::string range = message.substr(begin, end - begin + 1);
  if (entry.info.type == FieldType::kNumberOrAuto) range += " or auto";
  return range;
}

std::vector<FieldInfo> make_table() {
  std::vector<FieldInfo> table;
  for (Entry& entry : make_entries()) {
    if (entry.info.allowed.empty() && entry.poison) entry.info.allowed = probe_range(entry);
    table.push_back(std::move(entry.info));
  }
  return table;
}

}  // namespace

std::vector<std::string> section_keys(std::string_view section) {
  const std::string prefix = section.empty() ? "" : std::string(section) + ".";
  std::vector<std::string> keys;
  for (const FieldInfo& f : scenario_fields()) {
    if (f.path.rfind(prefix, 0) != 0) continue;
    const std::string rest = f.path.substr(prefix.size());
    std::string key = rest.substr(0, rest.find('.'));
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(std::move(key));
  }
  return keys;
}

const std::vector<FieldInfo>& scenario_fields() {
  static const std::vector<FieldInfo> table = make_table();
  return table;
}

const std::vector<std::string>& scenario_sections() {
  static const std::vector<std::string> sections = make_sections(scenario_fields());
  return sections;
}

const FieldInfo* find_field(std::string_view path) noexcept {
  for (const FieldInfo& f : scenario_fields()) {
    if (f.path == path) return &f;
  }
  return nullptr;
}

std::string unknown_key_message(std::string_view path) {
  std::string message = "unknown key '" + std::string(path) + "'";
  const std::string_view section = parent_of(path);
  const std::string_view leaf = leaf_of(path);
  const std::string prefix = section.empty() ? "" : std::string(section) + ".";
  const std::vector<std::string> siblings = section_keys(section);

  // 1. A typo of a key of the same section.
  if (const auto near = config_detail::closest_name(leaf, siblings)) {
    return message + " (did you mean '" + prefix + *near + "'?)";
  }
  // 2. A right key in the wrong section ("plant.switching_gain"), or a typo of a whole path.
  std::vector<std::string> paths;
  for (const std::string& s : scenario_sections()) paths.push_back(s);
  for (const FieldInfo& f : scenario_fields()) paths.push_back(f.path);
  for (const std::string& p : paths) {
    if (leaf_of(p) == leaf) return message + " (did you mean '" + p + "'?)";
  }
  if (const auto near = config_detail::closest_name(path, paths)) {
    return message + " (did you mean '" + *near + "'?)";
  }
  // 3. Nothing close: say what the section holds.
  if (siblings.empty()) return message;
  return message + " (" + (section.empty() ? std::string("the top level") : std::string(section)) +
         " has: " + join(siblings) + ")";
}

bool field_applies(const FieldInfo& field, const Scenario& scenario) {
  if (field.kinds.empty()) return true;
  const std::string_view kind = to_string(scenario.controller.kind());
  return std::find(field.kinds.begin(), field.kinds.end(), kind) != field.kinds.end();
}

Scenario default_scenario_for(const FieldInfo& field) {
  Scenario s;
  if (!field_applies(field, s)) {
    s.controller = ControllerConfig(*parse_controller_kind(field.kinds.front()));
  }
  return s;
}

std::string FieldInfo::default_value() const { return get(default_scenario_for(*this)); }

void set_field(Scenario& scenario, std::string_view path, std::string_view value) {
  const FieldInfo* field = find_field(path);
  if (field == nullptr) {
    const bool is_section = std::find(scenario_sections().begin(), scenario_sections().end(),
                                      path) != scenario_sections().end();
    if (is_section) {
      throw ConfigError(std::string("'").append(path) + "' is a section, not a field: set one of " +
                        std::string(path) + "." + join(section_keys(path)));
    }
    throw ConfigError(unknown_key_message(path));
  }
  field->set(scenario, value);
}

std::string get_field(const Scenario& scenario, std::string_view path) {
  const FieldInfo* field = find_field(path);
  if (field == nullptr) throw ConfigError(unknown_key_message(path));
  return field->get(scenario);
}

double get_number_field(const Scenario& scenario, std::string_view path) {
  const std::string text = get_field(scenario, path);
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return kNaN;
}

bool same_fields(const Scenario& a, const Scenario& b) {
  if (a.controller.kind() != b.controller.kind()) return false;
  return std::all_of(scenario_fields().begin(), scenario_fields().end(), [&](const FieldInfo& f) {
    return !field_applies(f, a) || f.get(a) == f.get(b);
  });
}

}  // namespace seaforce
