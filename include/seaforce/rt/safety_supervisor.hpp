#pragma once
/// The safety supervisor: wraps any controller between the hardware and the actuator.
///
///   sample --check_input()--> held/fresh measurement --controller.update()--> output
///          --check_output()--> limited torque or the safe reaction --> hardware
///
/// Input path: sequence numbers (missing, repeated, stale, jumps), the sample's age (a sample
/// answering a command older than max_feedback_age is not used), drive status, NaN/Inf,
/// encoder unwrapping at 2^bits in both directions and spike rejection (a jump that implies a
/// speed above the velocity limit over the elapsed periods is rejected and the previous angles
/// held), then velocity and spring-deflection limits. Output path: the controller's anomaly (|w|
/// far past its threshold, alarming status flags), NaN/Inf torque, the torque limit and the slew
/// limit (both always enforced; a fault when they stay engaged), bang-bang or growing oscillation,
/// and sustained command power above the loop's bandwidth (limit cycle). Timing: a watchdog on
/// wake-up lateness and on overruns in a row. Each check is a named SafetyFault.
///
/// Lifecycle (docs/realtime.md):
///   disabled --request_enable--> enabling --clean_samples clean, drive enabled--> active
///   enabling, active --any fault--> fault (latched; safe reaction)
///   fault --request_clear, accepted after clean_samples clean--> disabled
///   disabled, enabling, active --request_disable--> disabled
/// Faults seen while disabled do not latch but hold back enabling. Safe reaction: zero torque
/// with the power stage off, or damping -b omega_m capped at reaction_torque_cap for at most
/// reaction_damping_time, then zero torque with the stage off.
///
/// Fresh data only: a command is never computed from a measurement that was not accepted in the
/// same period. While active, a period without a fresh sample commands zero torque (the
/// controller is not run on held data); the damping reaction commands zero torque in a period
/// without a fresh velocity.
///
/// Real-time safe: every call after configure() is noexcept, allocation- and lock-free, and the
/// returned torque is finite and within torque_limit whatever the input.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "seaforce/control/controller.hpp"
#include "seaforce/core/field_spec.hpp"
#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/limit_cycle_detector.hpp"
#include "seaforce/rt/oscillation_detector.hpp"
#include "seaforce/rt/safety_fault.hpp"
#include "seaforce/rt/sequence_tracker.hpp"
#include "seaforce/rt/wrapping_counter.hpp"

namespace seaforce {
struct Scenario;
}

namespace seaforce::rt {

enum class SupervisorState : std::uint8_t { kDisabled, kEnabling, kActive, kFault };
[[nodiscard]] std::string_view to_string(SupervisorState state) noexcept;

enum class SafeReaction : std::uint8_t {
  kZeroTorque,  ///< zero torque, power stage off (safe torque off)
  /// tau = -reaction_damping omega_m, |tau| <= reaction_torque_cap, stage on, only on a fresh
  /// velocity and for at most reaction_damping_time; then as kZeroTorque.
  kDamping,
};
[[nodiscard]] std::string_view to_string(SafeReaction reaction) noexcept;
[[nodiscard]] std::optional<SafeReaction> parse_safe_reaction(std::string_view name) noexcept;
/// For rt/settings.hpp.
[[nodiscard]] bool parse_setting(std::string_view name, SafeReaction& out) noexcept;
[[nodiscard]] constexpr std::string_view setting_choices(SafeReaction) noexcept {
  return "zero_torque, damping";
}

struct SupervisorConfig {
  EncoderSpec encoders;    ///< from the backend (ActuatorInterface::encoders())
  int sequence_bits = 32;  ///< width of the drive's sample counter [bits]

  double torque_limit = 2.0;         ///< |tau| sent to the drive [Nm]
  double slew_limit = 5000.0;        ///< |d tau / dt| [Nm/s]; SM's switching needs ~3200
  double saturation_level = 0.95;    ///< |tau| >= this fraction of torque_limit: saturated [-]
  int saturation_limit = 1500;       ///< saturated this many samples in a row: fault [samples]
  int slew_saturation_limit = 1500;  ///< rate-limited this many in a row: fault [samples]

  // Oscillation (oscillation_detector.hpp): bang-bang saturation or a growing error oscillation.
  int oscillation_window = 600;   ///< [samples] (0.2 s at 3 kHz)
  double oscillation_duty = 0.5;  ///< saturated fraction of the window [-]
  int oscillation_reversals = 4;  ///< sign changes between saturated samples in the window
  int growth_half_cycles = 4;     ///< growing error half-cycles in a row; 0 = off
  double growth_floor = 0.2;      ///< peak |tau_s - tau_d| of a counted half-cycle [Nm]

  // Limit cycle (limit_cycle_detector.hpp): power of the command above the loop's bandwidth.
  double limit_cycle_frequency = 100.0;  ///< high-pass corner [Hz], below half the loop rate
  double limit_cycle_rms = 1.0;          ///< RMS of the command above it that trips [Nm]
  double limit_cycle_time = 0.05;        ///< time constant of the power average [s]

  /// Periods in a row without a sample [samples]. Each commands 0 Nm; 30 (10 ms at 3 kHz, the
  /// drive's max_feedback_lag) keeps loopback runs on a loaded machine from false trips
  /// (bench/missing_limit_availability.sh, docs/realtime.md).
  int missing_limit = 30;
  int repeat_limit = 3;  ///< periods in a row with only old/repeated sequence numbers [samples]
  int stale_limit = 3;   ///< samples in a row whose timestamp does not advance [samples]
  int max_sequence_gap = 30;  ///< samples lost at once [samples]
  /// A sample that answers a command older than this is stale: not used [commands = periods].
  /// supervisor_config_for(): 1 ms of periods (3 at 3 kHz).
  int max_feedback_age = 3;
  int latency_limit = 3;  ///< stale-by-age samples in a row before the fault [samples]

  /// Rejected encoder samples in a row before the fault [samples]. A sample is rejected when its
  /// count change implies a speed above max_motor_velocity / max_link_velocity over the time
  /// since the last accepted sample (4 counts of quantisation allowed).
  int spike_limit = 3;

  double max_motor_velocity = 100.0;  ///< |omega_m| [rad/s]
  double max_link_velocity = 100.0;   ///< |omega_h| [rad/s]
  double max_deflection = 2.9;        ///< |theta_m - theta_h| [rad] (1.5 torque_limit / k)

  double watchdog_timeout = 0.005;  ///< wake-up later than its deadline by this [s]
  int overrun_limit = 10;           ///< overruns in a row [periods]

  double max_sliding_variable = 600.0;  ///< |w| [Nm/s]: 20 times w_th by default
  int anomaly_limit = 150;              ///< |w| beyond that this many samples in a row [samples]
  /// Controller status flags that trip kControllerAnomaly at once.
  std::uint16_t anomaly_flags = kStatusInvalidInput | kStatusNonFiniteOutput | kStatusStateClamped;

  int drive_enable_timeout = 30;  ///< samples for the drive to report enabled [samples]

  SafeReaction reaction = SafeReaction::kDamping;
  double reaction_damping = 0.01;      ///< b of the damping reaction [Nm s/rad]
  double reaction_torque_cap = 0.3;    ///< [Nm], at most torque_limit
  double reaction_damping_time = 0.5;  ///< damping lasts at most this after the trip [s]
  int clean_samples = 300;  ///< clean samples to go active, or to accept a clear [samples]

  /// The first violated constraint, naming "<prefix>.<field>", or nullopt: a field outside its
  /// declared range, then the rules between fields (oscillation_reversals <= oscillation_window,
  /// reaction_torque_cap <= torque_limit).
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "supervisor") const;

  /// The settable fields, declared once (rt/settings.hpp): `realtime.supervisor.KEY` in the
  /// scenario file, `seaforce run --supervisor KEY=VALUE`, the report and docs/realtime.md.
  template <class V>
  void visit(V& v) {
    constexpr double kMaxSamples = 1e8;
    const Range samples = closed(0, kMaxSamples);
    v.field("encoders.counts_per_revolution", encoders.counts_per_revolution,
            {.unit = "counts/rev", .range = positive(1e12), .doc = "encoder resolution"});
    v.field("encoders.counter_bits", encoders.counter_bits,
            {.unit = "bits", .range = closed(8, 32), .doc = "width of the encoder counters"});
    v.field("sequence_bits", sequence_bits,
            {.unit = "bits", .range = closed(8, 32), .doc = "width of the drive's sample counter"});
    v.field("torque_limit", torque_limit,
            {.unit = "Nm", .range = positive(1e3), .doc = "largest torque sent to the drive"});
    v.field(
        "slew_limit", slew_limit,
        {.unit = "Nm/s", .range = positive(1e9), .doc = "largest rate of change of the torque"});
    v.field(
        "saturation_level", saturation_level,
        {.range = closed(0.5, 1.0), .doc = "fraction of torque_limit that counts as saturated"});
    v.field("saturation_limit", saturation_limit,
            {.unit = "samples", .range = samples, .doc = "saturated samples in a row: fault"});
    v.field("slew_saturation_limit", slew_saturation_limit,
            {.unit = "samples", .range = samples, .doc = "rate-limited samples in a row: fault"});
    v.field("oscillation_window", oscillation_window,
            {.unit = "samples",
             .range = closed(1, OscillationDetector::kMaxWindow),
             .doc = "window of the bang-bang oscillation check"});
    v.field("oscillation_duty", oscillation_duty,
            {.range = closed(0.01, 1.0), .doc = "saturated fraction of the window"});
    v.field("oscillation_reversals", oscillation_reversals,
            {.range = closed(1, OscillationDetector::kMaxWindow),
             .doc = "sign changes between saturated samples (at most oscillation_window)"});
    v.field("growth_half_cycles", growth_half_cycles,
            {.range = closed(0, 1000), .doc = "growing error half-cycles in a row; 0 = off"});
    v.field("growth_floor", growth_floor,
            {.unit = "Nm", .range = positive(1e3), .doc = "smallest peak of a counted half-cycle"});
    v.field("limit_cycle_frequency", limit_cycle_frequency,
            {.unit = "Hz",
             .range = positive(1e6),
             .doc = "corner of the limit-cycle high-pass (below half the loop rate)"});
    v.field("limit_cycle_rms", limit_cycle_rms,
            {.unit = "Nm", .range = positive(1e3), .doc = "RMS above that corner that trips"});
    v.field("limit_cycle_time", limit_cycle_time,
            {.unit = "s", .range = positive(10.0), .doc = "averaging time of that RMS"});
    v.field("missing_limit", missing_limit,
            {.unit = "samples", .range = samples, .doc = "periods in a row without a sample"});
    v.field("repeat_limit", repeat_limit,
            {.unit = "samples", .range = samples, .doc = "periods in a row with only old samples"});
    v.field("stale_limit", stale_limit,
            {.unit = "samples", .range = samples, .doc = "samples in a row whose time stands"});
    v.field("max_sequence_gap", max_sequence_gap,
            {.unit = "samples", .range = closed(0, 1 << 20), .doc = "samples lost at once"});
    v.field("max_feedback_age", max_feedback_age,
            {.unit = "periods",
             .range = closed(0, 1 << 20),
             .doc = "oldest command a used sample may answer"});
    v.field("latency_limit", latency_limit,
            {.unit = "samples", .range = samples, .doc = "samples in a row older than that"});
    v.field("spike_limit", spike_limit,
            {.unit = "samples",
             .range = samples,
             .doc = "rejected encoder samples in a row (a step faster than the velocity limits)"});
    v.field("max_motor_velocity", max_motor_velocity,
            {.unit = "rad/s", .range = positive(1e6), .doc = "largest motor speed"});
    v.field("max_link_velocity", max_link_velocity,
            {.unit = "rad/s", .range = positive(1e6), .doc = "largest link speed"});
    v.field("max_deflection", max_deflection,
            {.unit = "rad", .range = positive(1e3), .doc = "largest spring deflection"});
    v.field("watchdog_timeout", watchdog_timeout,
            {.unit = "s", .range = positive(10.0), .doc = "largest wake-up lateness"});
    v.field("overrun_limit", overrun_limit,
            {.unit = "periods", .range = samples, .doc = "overruns in a row"});
    v.field("max_sliding_variable", max_sliding_variable,
            {.unit = "Nm/s", .range = positive(1e12), .doc = "largest sliding variable |w|"});
    v.field("anomaly_limit", anomaly_limit,
            {.unit = "samples", .range = samples, .doc = "samples in a row beyond that |w|"});
    v.field("anomaly_flags", anomaly_flags,
            {.range = closed(0, 65535), .doc = "controller status bits that trip at once"});
    v.field("drive_enable_timeout", drive_enable_timeout,
            {.unit = "samples", .range = samples, .doc = "samples for the drive to enable"});
    v.field("reaction", reaction, {.doc = "safe reaction on a fault", .flag = "reaction"});
    v.field("reaction_damping", reaction_damping,
            {.unit = "Nm s/rad", .range = closed(0.0, 1e3), .doc = "b of the damping reaction"});
    v.field("reaction_torque_cap", reaction_torque_cap,
            {.unit = "Nm",
             .range = closed(0.0, 1e3),
             .doc = "largest damping torque (at most torque_limit)"});
    v.field("reaction_damping_time", reaction_damping_time,
            {.unit = "s", .range = closed(0.0, 60.0), .doc = "longest damping after a trip"});
    v.field("clean_samples", clean_samples,
            {.unit = "samples",
             .range = closed(1, kMaxSamples),
             .doc = "clean samples to go active or to accept a clear"});
  }
};

/// Defaults that follow a scenario: the controller's torque limit, 1.5 times its deflection at
/// the nominal stiffness, w limit at 20 w_th, the growth floor at 0.1 torque_limit, the
/// limit-cycle RMS at 0.5 torque_limit, the feedback age at 1 ms of the loop's periods, and
/// the backend's encoders.
[[nodiscard]] SupervisorConfig supervisor_config_for(const Scenario& scenario,
                                                     const EncoderSpec& encoders);

/// Timing of the current period, from the periodic timer.
struct CycleTiming {
  std::int64_t lateness_ns = 0;  ///< wake-up minus deadline [ns]
  bool overrun = false;          ///< the previous period's work ran past this deadline
};

/// The newest accepted measurement, held when this period's sample is missing or rejected. Only
/// a fresh one reaches the controller or the damping reaction; a held one is for the trace.
struct SupervisedMeasurement {
  double theta_m = 0.0;  ///< [rad]
  double theta_h = 0.0;  ///< [rad]
  double omega_m = 0.0;  ///< [rad/s]
  double omega_h = 0.0;  ///< [rad/s]
  bool fresh = false;    ///< accepted this period
  bool valid = false;    ///< at least one sample accepted since the start
};

struct SupervisedCommand {
  double torque = 0.0;  ///< [Nm], finite, |torque| <= torque_limit
  bool enable = false;  ///< power stage
};

struct SupervisorCounters {
  std::uint64_t cycles = 0;
  std::uint64_t accepted = 0;  ///< samples used
  std::uint64_t missing = 0;   ///< periods without a sample
  std::uint64_t repeated = 0;  ///< samples with an old or repeated sequence number
  std::uint64_t stale = 0;     ///< samples whose timestamp did not advance
  std::uint64_t late = 0;      ///< samples answering a command older than max_feedback_age
  std::uint64_t lost = 0;      ///< sequence numbers skipped
  std::uint64_t spikes_rejected = 0;
  std::uint64_t torque_clamped = 0;
  std::uint64_t slew_limited = 0;
  std::uint64_t fault_trips = 0;  ///< transitions into kFault
  std::uint64_t clears_rejected = 0;
  std::uint64_t condition_cycles[kSafetyFaultCount] = {};  ///< cycles each check was failing
};

class SafetySupervisor {
 public:
  SafetySupervisor() = default;
  /// Validates (ConfigError naming the field) and resets to kDisabled. Not real-time.
  SafetySupervisor(const SupervisorConfig& config, double period) { configure(config, period); }
  void configure(const SupervisorConfig& config, double period);

  /// Back to kDisabled with no history and no latched fault (start of a run).
  void reset() noexcept;

  // ---- lifecycle requests (applied at once; call them at a period boundary) -----------------
  /// disabled -> enabling. False (ignored) in any other state.
  bool request_enable() noexcept;
  /// disabled/enabling/active -> disabled. False in kFault: a fault stays latched until cleared.
  bool request_disable() noexcept;
  /// fault -> disabled, only after clean_samples clean samples. False otherwise.
  bool request_clear() noexcept;

  // ---- the two halves of a period --------------------------------------------------------------
  /// Checks this period's sample (`status` kNoSample when none arrived) and the timing.
  const SupervisedMeasurement& check_input(ReadStatus status, const SensorSample& sample,
                                           const CycleTiming& timing) noexcept;
  /// True when the controller's output will be used this period (state kActive).
  [[nodiscard]] bool controller_active() const noexcept {
    return state_ == SupervisorState::kActive;
  }
  /// True in the first active period after enabling: reset the controller then (bumpless start).
  [[nodiscard]] bool just_activated() const noexcept { return just_activated_; }
  /// Turns the controller's output (ignored unless active) into the command for the drive.
  /// tracking_error = tau_s - tau_d [Nm] feeds the oscillation check (NaN: not known).
  SupervisedCommand check_output(const ControllerOutput& output,
                                 double tracking_error = kNaN) noexcept;

  // ---- observers --------------------------------------------------------------------------------
  [[nodiscard]] SupervisorState state() const noexcept { return state_; }
  [[nodiscard]] FaultSet latched() const noexcept { return latched_; }
  /// The fault that caused the latest trip into kFault.
  [[nodiscard]] std::optional<SafetyFault> first_fault() const noexcept { return first_fault_; }
  /// Checks failing in the current period.
  [[nodiscard]] FaultSet conditions() const noexcept { return conditions_; }
  [[nodiscard]] const SupervisedMeasurement& measurement() const noexcept { return measurement_; }
  [[nodiscard]] const SupervisorCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const SupervisorConfig& config() const noexcept { return config_; }
  /// Clean periods in a row so far.
  [[nodiscard]] std::uint64_t clean_run() const noexcept { return clean_run_; }
  /// The oscillation check's running counts (for tests and diagnostics).
  [[nodiscard]] const OscillationDetector& oscillation() const noexcept { return oscillation_; }
  /// The limit-cycle check's running RMS (for tests and diagnostics).
  [[nodiscard]] const LimitCycleDetector& limit_cycle() const noexcept { return limit_cycle_; }
  /// Periods since the latest trip into kFault (0 in the tripping period).
  [[nodiscard]] std::uint64_t periods_in_fault() const noexcept { return fault_periods_; }

 private:
  void flag(SafetyFault fault) noexcept;
  void latch_conditions() noexcept;
  void accept_sample(const SensorSample& sample) noexcept;
  [[nodiscard]] SupervisedCommand reaction() const noexcept;

  SupervisorConfig config_;
  double period_ = 1.0 / 3000.0;
  double rad_per_count_ = 0.0;
  std::int64_t watchdog_ns_ = 0;

  SupervisorState state_ = SupervisorState::kDisabled;
  FaultSet latched_;
  FaultSet conditions_;
  std::optional<SafetyFault> first_fault_;
  bool just_activated_ = false;

  SequenceTracker sequence_;
  CounterUnwrapper motor_encoder_;
  CounterUnwrapper link_encoder_;
  bool timestamp_primed_ = false;
  std::uint64_t last_timestamp_ns_ = 0;
  std::uint16_t drive_status_ = 0;

  SupervisedMeasurement measurement_;
  std::uint64_t periods_since_accept_ = 0;
  int missing_run_ = 0;
  int repeat_run_ = 0;
  int stale_run_ = 0;
  int spike_run_ = 0;
  int late_run_ = 0;
  int overrun_run_ = 0;
  int not_enabled_run_ = 0;
  int anomaly_run_ = 0;
  int saturation_run_ = 0;
  int slew_run_ = 0;
  OscillationDetector oscillation_;
  LimitCycleDetector limit_cycle_;
  std::uint64_t damping_periods_ = 0;  // reaction_damping_time in periods
  std::uint64_t fault_periods_ = 0;
  std::uint64_t clean_run_ = 0;
  std::uint64_t enabling_clean_ = 0;
  double last_torque_ = 0.0;

  SupervisorCounters counters_;
};

}  // namespace seaforce::rt
