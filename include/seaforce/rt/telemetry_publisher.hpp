#pragma once
/// The live telemetry of a run, made by the logging thread and never by the real-time loop:
/// TraceLogger hands it every trace record it drains, and it keeps one in every 1/rate seconds
/// of run time (and every record where the supervisor's state, conditions or latched faults
/// change, so that no fault is decimated away), with the wake-up latency of the records seen so
/// far and the newest link counters. Frames go to one viewer thread through a lossy SPSC ring: a
/// viewer that is slow or absent only loses frames (counted), it never holds up the logging
/// thread, and the loop never sees it at all.
///
///   loop thread      publish_link(hardware.link_counters())  every few periods (a triple
///                    buffer: a copy, no allocation, no wait)
///   logging thread   offer(record)                            each drained record
///   viewer thread    while (auto f = telemetry.try_pop()) ...
///
///   TelemetryPublisher telemetry({.rate = 200.0});
///   RunnerOptions options;  options.telemetry = &telemetry;

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/latency_histogram.hpp"
#include "seaforce/rt/spsc_ring.hpp"
#include "seaforce/rt/trace_record.hpp"
#include "seaforce/rt/triple_buffer.hpp"

namespace seaforce::rt {

struct TelemetryOptions {
  double rate = 200.0;          ///< frames per second of run time [Hz], 1..10000
  std::size_t capacity = 512;   ///< frames the ring to the viewer holds [frames], 2..65536
  double summary_period = 0.1;  ///< how often the latency percentiles are recomputed [s]

  /// The first value out of range, naming "<prefix>.<field>".
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "telemetry") const;
};

/// One frame of the stream: a trace record and the run's live figures at its time.
struct TelemetryFrame {
  TraceRecord record;
  LatencySummary wakeup;             ///< wake-up latency of the traced periods so far
  LinkCounters link;                 ///< the newest counters the loop published
  std::uint64_t link_updates = 0;    ///< publications of link counters so far (0: none yet)
  std::uint64_t records_seen = 0;    ///< trace records offered so far
  std::uint64_t frames_dropped = 0;  ///< frames lost before this one because the ring was full
  bool change = false;  ///< the state, conditions or latched faults changed at this record
};

class TelemetryPublisher {
 public:
  /// Validates (ConfigError naming the field) and allocates the ring. Not real-time.
  explicit TelemetryPublisher(const TelemetryOptions& options = {});
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  /// Loop thread: the newest link counters (a copy into the back slot and a publish).
  void publish_link(const LinkCounters& counters) noexcept;
  /// Logging thread: one drained trace record. Never blocks or allocates.
  void offer(const TraceRecord& record) noexcept;
  /// Viewer thread: the oldest frame not taken yet.
  [[nodiscard]] std::optional<TelemetryFrame> try_pop() noexcept { return ring_.try_pop(); }

  [[nodiscard]] const TelemetryOptions& options() const noexcept { return options_; }
  /// Frames made so far and frames lost to a full ring (any thread).
  [[nodiscard]] std::uint64_t frames() const noexcept { return frames_.load(); }
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_.load(); }

 private:
  [[nodiscard]] bool changed(const TraceRecord& record) const noexcept;

  TelemetryOptions options_;
  SpscRing<TelemetryFrame> ring_;
  TripleBuffer<LinkCounters> link_;
  // Logging thread only.
  LatencyHistogram wakeup_;
  LatencySummary wakeup_summary_;
  double next_summary_ = 0.0;
  double next_frame_ = 0.0;
  bool first_ = true;
  TraceRecord last_;
  std::uint64_t seen_ = 0;
  std::uint64_t dropped_since_ = 0;
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace seaforce::rt
