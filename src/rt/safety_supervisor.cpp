#include "seaforce/rt/safety_supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/rt/settings.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce::rt {

std::string_view to_string(SupervisorState state) noexcept {
  switch (state) {
    case SupervisorState::kDisabled:
      return "disabled";
    case SupervisorState::kEnabling:
      return "enabling";
    case SupervisorState::kActive:
      return "active";
    case SupervisorState::kFault:
      return "fault";
  }
  return "unknown";
}

std::string_view to_string(SafeReaction reaction) noexcept {
  switch (reaction) {
    case SafeReaction::kZeroTorque:
      return "zero_torque";
    case SafeReaction::kDamping:
      return "damping";
  }
  return "unknown";
}

std::optional<SafeReaction> parse_safe_reaction(std::string_view name) noexcept {
  if (name == "zero_torque" || name == "zero") return SafeReaction::kZeroTorque;
  if (name == "damping") return SafeReaction::kDamping;
  return std::nullopt;
}

bool parse_setting(std::string_view name, SafeReaction& out) noexcept {
  const std::optional<SafeReaction> r = parse_safe_reaction(name);
  if (r) out = *r;
  return r.has_value();
}

std::optional<std::string> SupervisorConfig::validate(const std::string& prefix) const {
  if (const std::optional<ValidationError> e = check_fields(*this, prefix)) return e->message();
  Validator v(prefix);
  v.in_range_int("oscillation_reversals", oscillation_reversals, 1, oscillation_window)
      .in_range("reaction_torque_cap", reaction_torque_cap, 0.0, torque_limit, "Nm");
  // limit_cycle_frequency against the loop rate is checked by configure(), which knows it.
  return v.error();
}

SupervisorConfig supervisor_config_for(const Scenario& scenario, const EncoderSpec& encoders) {
  SupervisorConfig c;
  c.encoders = encoders;
  c.torque_limit = scenario.controller.torque_limit();
  c.reaction_torque_cap = std::min(c.reaction_torque_cap, c.torque_limit);
  c.growth_floor = 0.1 * c.torque_limit;
  c.limit_cycle_rms = 0.5 * c.torque_limit;
  // A sample may answer a command at most 1 ms old: a tenth of the smallest delay margin of the
  // equivalent loops (10.7 ms, ISM released; docs/analysis.md), and 3 periods at 3 kHz, which
  // leaves a late feedback datagram or two of scheduling jitter.
  constexpr double kMaxFeedbackDelay = 1.0e-3;  // [s]
  const double rate = scenario.sim.control_rate;
  if (is_finite(rate) && rate > 0.0) {
    c.max_feedback_age = static_cast<int>(std::max(1.0, std::floor(kMaxFeedbackDelay * rate)));
  }
  const double k = scenario.controller.nominal().spring_stiffness;
  if (is_finite(k) && k > 0.0) c.max_deflection = 1.5 * c.torque_limit / k;
  // A law without a re-initialisation threshold (SM) keeps the default, 20 times the preset's.
  const double* reset_threshold = find_number(scenario.controller, "reset_threshold");
  if (reset_threshold != nullptr && is_finite(*reset_threshold) && *reset_threshold > 0.0) {
    c.max_sliding_variable = 20.0 * *reset_threshold;
  }
  return c;
}

void SafetySupervisor::configure(const SupervisorConfig& config, double period) {
  if (auto error = config.validate()) throw ConfigError(*error);
  Validator("supervisor").positive("period", period, 1.0, "s").throw_if_invalid();
  Validator("supervisor")
      .in_range("limit_cycle_frequency", config.limit_cycle_frequency, 0.0, 0.45 / period, "Hz")
      .throw_if_invalid();
  config_ = config;
  period_ = period;
  rad_per_count_ = 2.0 * kPi / config.encoders.counts_per_revolution;
  watchdog_ns_ = static_cast<std::int64_t>(std::llround(config.watchdog_timeout * 1e9));
  damping_periods_ =
      static_cast<std::uint64_t>(std::llround(config.reaction_damping_time / period));
  oscillation_.configure({config.torque_limit, config.saturation_level, config.oscillation_window,
                          config.oscillation_duty, config.oscillation_reversals,
                          config.growth_half_cycles, config.growth_floor});
  limit_cycle_.configure(
      {config.limit_cycle_frequency, config.limit_cycle_rms, config.limit_cycle_time}, period);
  reset();
}

void SafetySupervisor::reset() noexcept {
  state_ = SupervisorState::kDisabled;
  latched_.clear();
  conditions_.clear();
  first_fault_.reset();
  just_activated_ = false;
  sequence_ = SequenceTracker(config_.sequence_bits);
  motor_encoder_ = CounterUnwrapper(config_.encoders.counter_bits, config_.encoders.motor_zero);
  link_encoder_ = CounterUnwrapper(config_.encoders.counter_bits, config_.encoders.link_zero);
  timestamp_primed_ = false;
  last_timestamp_ns_ = 0;
  drive_status_ = 0;
  measurement_ = {};
  periods_since_accept_ = 0;
  missing_run_ = repeat_run_ = stale_run_ = spike_run_ = late_run_ = overrun_run_ = 0;
  not_enabled_run_ = anomaly_run_ = saturation_run_ = slew_run_ = 0;
  oscillation_.reset();
  limit_cycle_.reset();
  fault_periods_ = 0;
  clean_run_ = enabling_clean_ = 0;
  last_torque_ = 0.0;
  counters_ = {};
}

bool SafetySupervisor::request_enable() noexcept {
  if (state_ != SupervisorState::kDisabled) return false;
  state_ = SupervisorState::kEnabling;
  enabling_clean_ = 0;
  not_enabled_run_ = 0;
  return true;
}

bool SafetySupervisor::request_disable() noexcept {
  if (state_ == SupervisorState::kFault) return false;
  state_ = SupervisorState::kDisabled;
  return true;
}

bool SafetySupervisor::request_clear() noexcept {
  if (state_ != SupervisorState::kFault ||
      clean_run_ < static_cast<std::uint64_t>(config_.clean_samples)) {
    ++counters_.clears_rejected;
    return false;
  }
  state_ = SupervisorState::kDisabled;
  latched_.clear();
  first_fault_.reset();
  return true;
}

void SafetySupervisor::flag(SafetyFault fault) noexcept {
  if (!conditions_.has(fault)) ++counters_.condition_cycles[static_cast<std::size_t>(fault)];
  conditions_.set(fault);
}

void SafetySupervisor::latch_conditions() noexcept {
  if (conditions_.empty()) return;
  if (state_ == SupervisorState::kEnabling || state_ == SupervisorState::kActive) {
    state_ = SupervisorState::kFault;
    fault_periods_ = 0;
    first_fault_ = conditions_.first();
    ++counters_.fault_trips;
    latched_ |= conditions_;
  } else if (state_ == SupervisorState::kFault) {
    latched_ |= conditions_;
  }
}

void SafetySupervisor::accept_sample(const SensorSample& sample) noexcept {
  drive_status_ = sample.drive_status;
  if ((sample.drive_status & (kFeedbackFault | kFeedbackWatchdog)) != 0) {
    flag(SafetyFault::kDriveFault);
  }

  // A timestamp that does not advance while the sequence does: the drive's acquisition froze.
  if (timestamp_primed_ && sample.timestamp_ns <= last_timestamp_ns_) {
    ++counters_.stale;
    if (++stale_run_ > config_.stale_limit) flag(SafetyFault::kSampleStale);
    return;
  }
  stale_run_ = 0;
  timestamp_primed_ = true;
  last_timestamp_ns_ = sample.timestamp_ns;

  if (!all_finite(sample.motor_velocity, sample.link_velocity, sample.applied_torque)) {
    flag(SafetyFault::kInputNotFinite);
    return;
  }

  // Plausibility of the step: a count change is motion only if it implies a speed within the
  // velocity limit over the time since the last accepted sample (plus a few counts for
  // quantisation). A larger one is a spike or an offset, rejected however long it lasts: the
  // bound grows with the elapsed time, but an offset of any size trips on the spike_limit + 1st
  // rejection in a row before the bound reaches it (at 100 rad/s, 106 counts of 20000 per
  // period). The spring's deflection rate is then within the sum of the two limits.
  constexpr double kQuantisationCounts = 4.0;
  const double elapsed = period_ * static_cast<double>(periods_since_accept_ + 1);
  const double counts_per_rad = 1.0 / rad_per_count_;
  const double motor_bound =
      config_.max_motor_velocity * elapsed * counts_per_rad + kQuantisationCounts;
  const double link_bound =
      config_.max_link_velocity * elapsed * counts_per_rad + kQuantisationCounts;
  const auto motor_step = static_cast<double>(motor_encoder_.peek_difference(sample.motor_counts));
  const auto link_step = static_cast<double>(link_encoder_.peek_difference(sample.link_counts));
  if (std::abs(motor_step) > motor_bound || std::abs(link_step) > link_bound) {
    ++counters_.spikes_rejected;
    if (++spike_run_ > config_.spike_limit) flag(SafetyFault::kEncoderSpike);
    return;
  }
  spike_run_ = 0;
  motor_encoder_.update(sample.motor_counts);
  link_encoder_.update(sample.link_counts);

  measurement_.theta_m = static_cast<double>(motor_encoder_.position()) * rad_per_count_;
  measurement_.theta_h = static_cast<double>(link_encoder_.position()) * rad_per_count_;
  measurement_.omega_m = sample.motor_velocity;
  measurement_.omega_h = sample.link_velocity;
  measurement_.fresh = true;
  measurement_.valid = true;
  ++counters_.accepted;

  if (std::abs(measurement_.omega_m) > config_.max_motor_velocity) {
    flag(SafetyFault::kMotorVelocity);
  }
  if (std::abs(measurement_.omega_h) > config_.max_link_velocity) {
    flag(SafetyFault::kLinkVelocity);
  }
  if (std::abs(measurement_.theta_m - measurement_.theta_h) > config_.max_deflection) {
    flag(SafetyFault::kSpringDeflection);
  }
}

const SupervisedMeasurement& SafetySupervisor::check_input(ReadStatus status,
                                                           const SensorSample& sample,
                                                           const CycleTiming& timing) noexcept {
  conditions_.clear();
  just_activated_ = false;
  measurement_.fresh = false;
  ++counters_.cycles;
  if (state_ == SupervisorState::kFault) ++fault_periods_;

  // Watchdog on the loop itself.
  if (timing.lateness_ns > watchdog_ns_) flag(SafetyFault::kDeadlineMissed);
  overrun_run_ = timing.overrun ? overrun_run_ + 1 : 0;
  if (overrun_run_ > config_.overrun_limit) flag(SafetyFault::kDeadlineMissed);

  if (status == ReadStatus::kNoSample) {
    ++counters_.missing;
    if (++missing_run_ > config_.missing_limit) flag(SafetyFault::kSampleMissing);
  } else {
    missing_run_ = 0;
    const SequenceVerdict verdict = sequence_.observe(sample.sequence);
    if (!carries_new_data(verdict)) {
      ++counters_.repeated;
      if (++repeat_run_ > config_.repeat_limit) flag(SafetyFault::kSampleRepeated);
    } else {
      repeat_run_ = 0;
      if (verdict == SequenceVerdict::kRestart) {
        // The drive restarted: its counters may have been re-zeroed, so start over from it.
        flag(SafetyFault::kSequenceJump);
        motor_encoder_.reset();
        link_encoder_.reset();
        timestamp_primed_ = false;
      } else if (verdict == SequenceVerdict::kGap) {
        counters_.lost += sequence_.last_gap();
        if (sequence_.last_gap() > static_cast<std::uint64_t>(config_.max_sequence_gap)) {
          flag(SafetyFault::kSequenceJump);
        }
      }
      if (sample.command_age > static_cast<std::uint32_t>(config_.max_feedback_age)) {
        // It answers a command too old: the loop it closes has more delay than the controller
        // tolerates. Not used (zero torque this period), like a missing sample.
        ++counters_.late;
        if (++late_run_ > config_.latency_limit) flag(SafetyFault::kFeedbackLatency);
      } else {
        late_run_ = 0;
        accept_sample(sample);
      }
    }
  }
  periods_since_accept_ = measurement_.fresh ? 0 : periods_since_accept_ + 1;

  // A powered drive must say so within drive_enable_timeout samples.
  if (state_ == SupervisorState::kEnabling || state_ == SupervisorState::kActive) {
    not_enabled_run_ = (drive_status_ & kFeedbackEnabled) ? 0 : not_enabled_run_ + 1;
    if (not_enabled_run_ > config_.drive_enable_timeout) flag(SafetyFault::kDriveFault);
  } else {
    not_enabled_run_ = 0;
  }

  clean_run_ = conditions_.empty() ? clean_run_ + 1 : 0;
  latch_conditions();

  if (state_ == SupervisorState::kEnabling) {
    enabling_clean_ = conditions_.empty() ? enabling_clean_ + 1 : 0;
    if (enabling_clean_ >= static_cast<std::uint64_t>(config_.clean_samples) &&
        (drive_status_ & kFeedbackEnabled) != 0 && measurement_.valid) {
      state_ = SupervisorState::kActive;
      just_activated_ = true;
      anomaly_run_ = saturation_run_ = slew_run_ = 0;
      oscillation_.reset();
      limit_cycle_.reset();
    }
  }
  return measurement_;
}

SupervisedCommand SafetySupervisor::reaction() const noexcept {
  if (config_.reaction == SafeReaction::kZeroTorque || fault_periods_ >= damping_periods_) {
    return {0.0, false};
  }
  // A held velocity is not a measurement: damping on it would push with a constant torque for
  // as long as the feedback is gone.
  if (!measurement_.fresh) return {0.0, true};
  const double torque = clamp_symmetric(-config_.reaction_damping * measurement_.omega_m,
                                        config_.reaction_torque_cap);
  return {torque, true};
}

SupervisedCommand SafetySupervisor::check_output(const ControllerOutput& output,
                                                 double tracking_error) noexcept {
  SupervisedCommand command;
  switch (state_) {
    case SupervisorState::kDisabled:
      command = {0.0, false};
      break;
    case SupervisorState::kEnabling:
      command = {0.0, true};
      break;
    case SupervisorState::kActive: {
      if (!measurement_.fresh) {
        // No new sample this period: the output was not computed from a measurement (the loop
        // does not run the controller on held data), so the drive gets zero torque, at once and
        // without the slew limit. The run counters of the output checks are held.
        command = {0.0, true};
        break;
      }
      const FaultSet before = conditions_;
      if ((output.status.flags & config_.anomaly_flags) != 0) {
        flag(SafetyFault::kControllerAnomaly);
      }
      if (is_finite(output.w) && std::abs(output.w) > config_.max_sliding_variable) {
        if (++anomaly_run_ > config_.anomaly_limit) flag(SafetyFault::kControllerAnomaly);
      } else {
        anomaly_run_ = 0;
      }

      double torque = output.tau_m;
      if (!is_finite(torque)) {
        flag(SafetyFault::kOutputNotFinite);
        torque = 0.0;
      }
      if (std::abs(torque) > config_.torque_limit) {
        ++counters_.torque_clamped;
        torque = clamp_symmetric(torque, config_.torque_limit);
      }
      // At the limit, whoever clamped it: a controller that saturates its own output is as
      // saturated as one the supervisor clamps.
      if (std::abs(torque) >= config_.saturation_level * config_.torque_limit) {
        if (++saturation_run_ > config_.saturation_limit) flag(SafetyFault::kTorqueSaturation);
      } else {
        saturation_run_ = 0;
      }
      const double max_step = config_.slew_limit * period_;
      if (std::abs(torque - last_torque_) > max_step) {
        ++counters_.slew_limited;
        torque = last_torque_ + (torque > last_torque_ ? max_step : -max_step);
        if (++slew_run_ > config_.slew_saturation_limit) flag(SafetyFault::kSlewSaturation);
      } else {
        slew_run_ = 0;
      }
      command = {clamp_symmetric(torque, config_.torque_limit), true};
      if (oscillation_.update(command.torque, tracking_error)) flag(SafetyFault::kOscillation);
      if (limit_cycle_.update(command.torque)) flag(SafetyFault::kLimitCycle);
      if (!(conditions_ == before)) {
        clean_run_ = 0;
        latch_conditions();
        command = reaction();
      }
      break;
    }
    case SupervisorState::kFault:
      command = reaction();
      break;
  }
  last_torque_ = command.torque;
  return command;
}

}  // namespace seaforce::rt
