#include "seaforce/rt/sample_fault_injector.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce::rt {

std::string_view to_string(SampleFaultKind kind) noexcept {
  switch (kind) {
    case SampleFaultKind::kDrop:
      return "drop";
    case SampleFaultKind::kRepeat:
      return "repeat";
    case SampleFaultKind::kFreezeTimestamp:
      return "freeze_timestamp";
    case SampleFaultKind::kEncoderSpike:
      return "encoder_spike";
    case SampleFaultKind::kEncoderDrift:
      return "encoder_drift";
    case SampleFaultKind::kNotFinite:
      return "not_finite";
    case SampleFaultKind::kMotorVelocity:
      return "motor_velocity";
    case SampleFaultKind::kLinkVelocity:
      return "link_velocity";
    case SampleFaultKind::kSequenceJump:
      return "sequence_jump";
    case SampleFaultKind::kDriveFault:
      return "drive_fault";
    case SampleFaultKind::kFeedbackDelay:
      return "feedback_delay";
  }
  return "unknown";
}

std::optional<SampleFaultKind> parse_sample_fault_kind(std::string_view name) noexcept {
  for (int i = 0; i <= static_cast<int>(SampleFaultKind::kFeedbackDelay); ++i) {
    const auto kind = static_cast<SampleFaultKind>(i);
    if (to_string(kind) == name) return kind;
  }
  return std::nullopt;
}

namespace {
bool parse_unsigned(std::string_view text, std::uint64_t& out) {
  const auto* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  return !text.empty() && r.ec == std::errc() && r.ptr == end;
}
}  // namespace

SampleFaultEvent parse_sample_fault(const std::string& text, const std::string& field) {
  const auto fail = [&](const std::string& why) -> SampleFaultEvent {
    throw ConfigError(field + " = '" + text + "': " + why +
                      " (expected KIND@START[+LENGTH][=MAGNITUDE], e.g. encoder_spike@3000+5=8000;"
                      " kinds: drop, repeat, freeze_timestamp, encoder_spike, encoder_drift, "
                      "not_finite, motor_velocity, link_velocity, sequence_jump, drive_fault, "
                      "feedback_delay)");
  };
  SampleFaultEvent event;
  std::string_view rest = text;
  const auto at = rest.find('@');
  if (at == std::string_view::npos) return fail("missing '@'");
  const auto kind = parse_sample_fault_kind(rest.substr(0, at));
  if (!kind) return fail("unknown kind");
  event.kind = *kind;
  rest.remove_prefix(at + 1);

  if (const auto eq = rest.find('='); eq != std::string_view::npos) {
    const std::string magnitude(rest.substr(eq + 1));
    char* end = nullptr;
    event.magnitude = std::strtod(magnitude.c_str(), &end);
    if (magnitude.empty() || *end != '\0' || !is_finite(event.magnitude)) {
      return fail("magnitude is not a finite number");
    }
    rest = rest.substr(0, eq);
  }
  if (const auto plus = rest.find('+'); plus != std::string_view::npos) {
    if (!parse_unsigned(rest.substr(plus + 1), event.length) || event.length == 0) {
      return fail("length is not a positive integer");
    }
    rest = rest.substr(0, plus);
  }
  if (!parse_unsigned(rest, event.start)) return fail("start is not a non-negative integer");
  if (event.kind == SampleFaultKind::kFeedbackDelay &&
      (event.magnitude < 1.0 ||
       event.magnitude > static_cast<double>(SampleFaultInjector::kMaxFeedbackDelay) ||
       event.magnitude != std::floor(event.magnitude))) {
    return fail("a feedback_delay needs a whole number of samples in [1, 63] as its magnitude");
  }
  return event;
}

}  // namespace seaforce::rt
