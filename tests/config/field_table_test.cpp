#include "seaforce/config/field_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <string_view>

#include "seaforce/control/controller_config.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {
namespace {

// Counts the direct members of an aggregate: the largest N for which T{x1, ..., xN} compiles
// with arguments that convert to anything. Lets the test notice a field added to a shared
// struct but missing from the table.
struct AnyValue {
  template <class T>
  operator T() const;  // declared only: used in unevaluated contexts
};
template <class T, class... Args>
constexpr std::size_t count_members() {
  if constexpr (requires { T{Args{}..., AnyValue{}}; }) {
    return count_members<T, Args..., AnyValue>();
  } else {
    return sizeof...(Args);
  }
}

std::size_t keys_in(std::string_view section) { return section_keys(section).size(); }

TEST(FieldTable, CoversEveryMemberOfEveryScenarioStruct) {
  EXPECT_EQ(keys_in(""), count_members<Scenario>());
  EXPECT_EQ(keys_in("plant"), count_members<SeaParameters>());
  EXPECT_EQ(keys_in("human"), count_members<HumanParameters>());
  EXPECT_EQ(keys_in("contact"), count_members<ContactParameters>());
  EXPECT_EQ(keys_in("sensors"), count_members<SensorParameters>());
  EXPECT_EQ(keys_in("reference"), count_members<ReferenceParameters>());
  EXPECT_EQ(keys_in("controller.nominal"), count_members<NominalModel>());
  EXPECT_EQ(keys_in("controller.resonator"), count_members<ResonatorConfig>());
  EXPECT_EQ(keys_in("sim"), count_members<SimulationParameters>());
}

// The top-level names a visit() declares (sections once).
struct DeclaredNames {
  template <class M>
  void field(std::string_view name, M&, const FieldSpec&) {
    names.emplace(name);
  }
  template <class S>
  void section(std::string_view name, S&) {
    names.emplace(name);
  }
  std::set<std::string> names;
};

// What the presets of a law declare: the fields a file sets (visit()) and those its kinds set
// (visit_preset(), e.g. ISM's boundary).
template <class Law>
std::size_t declared_members() {
  using Parameters = typename Law::Parameters;
  DeclaredNames declared;
  for (const ControllerRow& row : kControllerRegistry) {
    if (row.law != kLawIndex<Law>) continue;
    Parameters p = std::get<Parameters>(row.preset());
    p.visit(declared);
    if constexpr (requires { p.visit_preset(declared); }) p.visit_preset(declared);
  }
  return declared.names.size();
}

template <class Law>
void expect_every_member_declared() {
  EXPECT_EQ(declared_members<Law>(), count_members<typename Law::Parameters>())
      << Law::LawType::kClassName;
}
template <class... Laws>
void expect_every_member_declared(LawList<Laws...>) {
  (expect_every_member_declared<Laws>(), ...);
}

TEST(FieldTable, EveryMemberOfEveryLawIsDeclared) {
  // A member added to a law's Parameters but not to its visit() is neither validated nor
  // settable from a file (nor an attribute in Python).
  expect_every_member_declared(ControllerLaws{});
}

TEST(FieldTable, TopLevelSectionsAreTheScenarioLayout) {
  const std::vector<std::string> expected = {"name",      "description", "plant",
                                             "human",     "contact",     "sensors",
                                             "reference", "controller",  "sim"};
  EXPECT_EQ(section_keys(""), expected);
  const std::vector<std::string> nested = {"nominal", "resonator"};
  for (const std::string& n : nested) {
    EXPECT_NE(std::find(scenario_sections().begin(), scenario_sections().end(), "controller." + n),
              scenario_sections().end())
        << n;
  }
}

TEST(FieldTable, PublicNamesExist) {
  for (const char* path : {"plant.spring_stiffness",
                           "plant.motor_inertia",
                           "plant.link_inertia",
                           "plant.motor_friction",
                           "human.stiffness",
                           "human.damping",
                           "human.inertia",
                           "human.release_time",
                           "reference.kind",
                           "reference.amplitude",
                           "reference.frequency",
                           "controller.kind",
                           "controller.switching_gain",
                           "controller.nominal.spring_stiffness",
                           "controller.nominal.motor_inertia",
                           "controller.nominal.link_inertia",
                           "controller.nominal.torque_constant",
                           "sim.duration",
                           "sim.control_rate",
                           "sim.seed"}) {
    EXPECT_NE(find_field(path), nullptr) << path;
  }
}

TEST(FieldTable, PathsAreUniqueAndSectionsContiguous) {
  std::set<std::string> seen;
  for (const FieldInfo& f : scenario_fields()) EXPECT_TRUE(seen.insert(f.path).second) << f.path;
  // A section's fields are adjacent, so to_yaml() opens each section once.
  const auto& fields = scenario_fields();
  for (const std::string& section : scenario_sections()) {
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (fields[i].path.rfind(section + ".", 0) == 0) at.push_back(i);
    }
    ASSERT_FALSE(at.empty()) << section;
    EXPECT_EQ(at.back() - at.front() + 1, at.size()) << section << " is split";
  }
}

TEST(FieldTable, EveryFieldHasADescriptionAndAllowedValues) {
  for (const FieldInfo& f : scenario_fields()) {
    EXPECT_FALSE(f.description.empty()) << f.path;
    EXPECT_FALSE(f.allowed.empty()) << f.path;
    if (f.type == FieldType::kEnum) {
      EXPECT_GE(f.choices.size(), 2u) << f.path;
    }
  }
}

// Every row's range is the one its declaration states and Scenario::field_error() enforces:
// a value just outside either end is refused with an error about that row (its path, the
// row's range and unit), a value at an allowed end is not refused for that range. Nothing is
// read from a message.
TEST(FieldTable, EveryRowsRangeIsEnforcedAtItsPath) {
  std::size_t ends_checked = 0;
  for (const FieldInfo& f : scenario_fields()) {
    const bool integer = f.type == FieldType::kInteger;
    if (f.type != FieldType::kNumber && f.type != FieldType::kNumberOrAuto && !integer) continue;
    Range shown = f.range;
    shown.automatic = false;
    EXPECT_EQ(f.allowed, to_string(f.range, integer)) << f.path;
    struct End {
      double bound;
      bool open;
      double outward;
    };
    for (const End end :
         {End{f.range.lo, f.range.lo_open, -kInf}, End{f.range.hi, f.range.hi_open, kInf}}) {
      if (!std::isfinite(end.bound)) continue;
      const double step = integer ? std::copysign(1.0, end.outward) : 0.0;
      const double outside =
          end.open ? end.bound
                   : (integer ? end.bound + step : std::nextafter(end.bound, end.outward));
      Scenario s = default_scenario_for(f);
      f.set(s, integer ? std::to_string(static_cast<long long>(outside)) : format_number(outside));
      const std::optional<ValidationError> error = s.field_error();
      ASSERT_TRUE(error.has_value()) << f.path << " = " << outside << " was accepted";
      EXPECT_EQ(error->path, f.path) << error->message();
      EXPECT_EQ(error->allowed, to_string(shown, integer)) << error->message();
      EXPECT_EQ(error->unit, f.unit) << error->message();
      EXPECT_TRUE(error->rule.empty()) << error->message();
      ++ends_checked;
      if (end.open) continue;
      Scenario at_end = default_scenario_for(f);
      f.set(at_end,
            integer ? std::to_string(static_cast<long long>(end.bound)) : format_number(end.bound));
      const std::optional<ValidationError> inside = at_end.field_error();
      // Another field may bound it more tightly (a release time within sim.duration), never
      // the declaration itself.
      if (inside && inside->path == f.path) {
        EXPECT_NE(inside->allowed, to_string(shown, integer)) << inside->message();
      }
    }
  }
  EXPECT_GT(ends_checked, 100u);
  EXPECT_EQ(find_field("plant.spring_stiffness")->allowed, "(0, 1e+06]");
  EXPECT_EQ(find_field("controller.lambda1")->allowed, "(0, 1e+05] or auto");
  EXPECT_EQ(find_field("sim.plant_substeps")->allowed, "[1, 1000]");
}

// The rules a range cannot state name their field too, structured.
TEST(FieldTable, CrossFieldRulesNameTheirField) {
  Scenario s;
  s.sim.duration = 1.0;
  s.human.release_time = 1.4;
  std::optional<ValidationError> error = s.field_error();
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->path, "human.release_time");
  EXPECT_EQ(error->allowed, "[0, 1]");
  EXPECT_EQ(error->message(),
            "human.release_time = 1.4 is out of range: allowed [0, 1] s (sim.duration)");

  Scenario side;
  side.contact.side = 0.0;
  error = side.field_error();
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->path, "contact.side");
  EXPECT_EQ(error->message(), "contact.side = 0 is not allowed: +1 (theta_h > position) or -1");

  Scenario chirp;
  chirp.reference.kind = ReferenceKind::kChirp;
  chirp.reference.start_time = chirp.sim.duration;
  error = chirp.field_error();
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->path, "reference.start_time");
  EXPECT_EQ(error->message(),
            "reference.start_time = 3 leaves no time for the chirp: must be < sim.duration = 3 s");

  // A setting that would do nothing is refused: no counts to read without quantisation.
  Scenario unquantised;
  unquantised.sensors.encoder_resolution_deg = 0.0;
  EXPECT_FALSE(unquantised.field_error().has_value());
  unquantised.sensors.encoder_reading = EncoderReading::kNearest;
  error = unquantised.field_error();
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->message(),
            "sensors.encoder_reading = nearest has no effect with sensors.encoder_resolution_deg "
            "= 0 (no quantisation): leave it at floor");
}

TEST(FieldTable, DefaultScenarioIsValid) { EXPECT_EQ(Scenario{}.validate(), std::nullopt); }

// Whether two texts of the field are one value: get() writes a number in the YAML form
// ("1.0e-04"), which may differ from the text that was set ("1e-04").
bool same_value(const FieldInfo& f, const std::string& a, const std::string& b) {
  const bool number = f.type == FieldType::kNumber || f.type == FieldType::kNumberOrAuto;
  if (!number || a == "auto" || b == "auto") return a == b;
  return std::stod(a) == std::stod(b);
}

// A value of the field other than `current` that its declared range allows, as set() takes it:
// writing back the value a scenario already holds would pass with a set() that does nothing.
std::string another_allowed_value(const FieldInfo& f, const std::string& current) {
  switch (f.type) {
    case FieldType::kNumber:
    case FieldType::kNumberOrAuto: {
      const double x = current == "auto" ? 1.0 : std::stod(current);
      const Range& r = f.range;
      const double middle = std::isfinite(r.lo) && std::isfinite(r.hi) ? 0.5 * (r.lo + r.hi) : 1.0;
      for (const double candidate : {0.5 * x, 2.0 * x, x + 1.0, x - 1.0, middle, r.lo, r.hi}) {
        if (r.contains(candidate) && !same_value(f, format_number(candidate), current)) {
          return format_number(candidate);
        }
      }
      break;
    }
    case FieldType::kInteger: {
      const long long n = std::stoll(current);
      for (const long long candidate : {n + 1, n - 1}) {
        if (f.range.contains(static_cast<double>(candidate))) return std::to_string(candidate);
      }
      break;
    }
    case FieldType::kUnsigned:
      return std::to_string(std::stoull(current) + 1);
    case FieldType::kBoolean:
      return current == "true" ? "false" : "true";
    case FieldType::kEnum:
      for (const std::string& choice : f.choices) {
        if (choice != current) return choice;
      }
      break;
    case FieldType::kString:
      return current + " (edited)";
  }
  ADD_FAILURE() << f.path << " = " << current << ": no other allowed value";
  return current;
}

// Every row's set() stores a new value where its get() reads it, and touches no other field:
// a no-op set(), or one that writes a neighbour, fails here.
TEST(FieldTable, EveryFieldReadsBackWhatItWrites) {
  std::size_t checked = 0;
  for (const FieldInfo& f : scenario_fields()) {
    const Scenario s = default_scenario_for(f);
    const std::string before = f.get(s);
    const std::string written = another_allowed_value(f, before);
    ASSERT_FALSE(same_value(f, written, before)) << f.path << " = " << before;
    Scenario copy = s;
    f.set(copy, written);
    EXPECT_TRUE(same_value(f, f.get(copy), written))
        << f.path << " = " << f.get(copy) << " after writing " << written << " (was " << before
        << ")";
    // The declared range accepts it (a rule of another field may not: a MuJoCo name is an error
    // unless sim.engine = mujoco).
    if (const auto error = copy.field_error(); error && error->rule.empty()) {
      EXPECT_NE(error->path, f.path) << error->message();
    }
    if (f.path == "controller.kind") continue;  // the kind decides which fields exist
    for (const FieldInfo& other : scenario_fields()) {
      if (other.path == f.path || !field_applies(other, s)) continue;
      EXPECT_EQ(other.get(copy), other.get(s)) << "setting " << f.path << " changed " << other.path;
    }
    ++checked;
  }
  EXPECT_EQ(checked + 1, scenario_fields().size());
}

TEST(FieldTable, ControllerNamesMatchTheControlLibrary) {
  const FieldInfo* kind = find_field("controller.kind");
  ASSERT_NE(kind, nullptr);
  for (std::size_t i = 0; i < kind->choices.size(); ++i) {
    EXPECT_EQ(to_string(static_cast<ControllerKind>(i)), kind->choices[i]);
  }
  EXPECT_EQ(to_string(static_cast<ControllerKind>(kind->choices.size())), "unknown");
}

TEST(FieldTable, SetFieldParsesEachType) {
  Scenario s;
  set_field(s, "plant.spring_stiffness", "2.5e0");
  EXPECT_EQ(s.plant.spring_stiffness, 2.5);
  set_field(s, "controller.lambda1", "auto");
  EXPECT_TRUE(std::isnan(*find_number(s.controller, "lambda1")));
  set_field(s, "controller.lambda2", "+1200");
  EXPECT_EQ(*find_number(s.controller, "lambda2"), 1200.0);
  set_field(s, "sim.plant_substeps", "7");
  EXPECT_EQ(s.sim.plant_substeps, 7);
  set_field(s, "sim.seed", "18446744073709551615");
  EXPECT_EQ(s.sim.seed, 18446744073709551615ull);
  set_field(s, "contact.enabled", "True");
  EXPECT_TRUE(s.contact.enabled);
  set_field(s, "reference.kind", "chirp");
  EXPECT_EQ(s.reference.kind, ReferenceKind::kChirp);
  set_field(s, "sim.engine", "mujoco");
  EXPECT_EQ(s.sim.engine, PlantEngineKind::kMujoco);
  set_field(s, "name", "a: b # c");
  EXPECT_EQ(s.name, "a: b # c");
  EXPECT_EQ(get_field(s, "controller.lambda1"), "auto");
  EXPECT_EQ(get_field(s, "contact.enabled"), "true");
  EXPECT_EQ(get_field(s, "sim.engine"), "mujoco");
}

TEST(FieldTable, NumbersRoundTripExactly) {
  Scenario s;
  s.plant.motor_inertia = 0.1 + 0.2;  // not a short decimal
  Scenario t;
  set_field(t, "plant.motor_inertia", get_field(s, "plant.motor_inertia"));
  EXPECT_EQ(t.plant.motor_inertia, s.plant.motor_inertia);
}

TEST(FieldTable, UnknownPathSuggestsTheClosestName) {
  Scenario s;
  try {
    set_field(s, "plant.spring_stifness", "1");
    FAIL() << "accepted an unknown path";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown key 'plant.spring_stifness' (did you mean 'plant.spring_stiffness'?)");
  }
  EXPECT_EQ(unknown_key_message("controler"),
            "unknown key 'controler' (did you mean 'controller'?)");
  EXPECT_EQ(unknown_key_message("plant.switching_gain"),
            "unknown key 'plant.switching_gain' (did you mean 'controller.switching_gain'?)");
  EXPECT_NE(unknown_key_message("sim.zzzzzzzzzz").find("sim has: duration, control_rate"),
            std::string::npos);
}

}  // namespace
}  // namespace seaforce
