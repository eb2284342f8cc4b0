#pragma once
/// The logging thread: drains the real-time loop's trace ring and writes CSV and/or keeps the
/// records in a RecordedTrace when asked, so that file I/O and allocation never happen on the
/// real-time thread. It polls the ring every millisecond (the ring
/// is sized for many milliseconds of records) and drains it completely before it stops.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>

#include "seaforce/rt/recorded_trace.hpp"
#include "seaforce/rt/spsc_ring.hpp"
#include "seaforce/rt/telemetry_publisher.hpp"
#include "seaforce/rt/trace_record.hpp"

namespace seaforce::rt {

class TraceLogger {
 public:
  /// Opens csv_path (empty: no CSV) and appends every record to `keep` when it is not null
  /// (neither: records are consumed and counted only), and offers each to `telemetry` when it
  /// is not null (after writing it: the trace never waits for the view). Throws
  /// std::runtime_error when the file cannot be created.
  TraceLogger(SpscRing<TraceRecord>& ring, const std::string& csv_path,
              RecordedTrace* keep = nullptr, TelemetryPublisher* telemetry = nullptr);
  ~TraceLogger();
  TraceLogger(const TraceLogger&) = delete;
  TraceLogger& operator=(const TraceLogger&) = delete;

  void start();
  /// Drains what is left, joins the thread and closes the file.
  void finish();

  [[nodiscard]] std::uint64_t records() const noexcept {
    return records_.load(std::memory_order_relaxed);
  }
  /// True when a record could not be written or kept (out of memory): the trace is incomplete.
  [[nodiscard]] bool write_failed() const noexcept {
    return write_failed_.load(std::memory_order_relaxed);
  }
  /// Records taken from the ring that are not in the CSV file: those buffered when a write
  /// failed and every one after it (the file is not written again after a failure).
  [[nodiscard]] std::uint64_t records_lost() const noexcept {
    return lost_.load(std::memory_order_relaxed);
  }
  /// After finish(): why the trace is incomplete ("cannot write <file>: <errno text>", or that
  /// memory ran out); empty when it is whole.
  [[nodiscard]] std::string failure() const;

 private:
  void run() noexcept;
  void drain() noexcept;
  void write_row(const TraceRecord& record) noexcept;
  void fail_file(int error) noexcept;

  SpscRing<TraceRecord>& ring_;
  std::string csv_path_;
  std::FILE* file_ = nullptr;
  bool file_failed_ = false;        // logging thread (then finish()) only
  std::uint64_t unflushed_ = 0;     // records written since the last successful flush
  std::atomic<int> file_error_{0};  // errno of the first failed write
  bool memory_failed_ = false;
  std::atomic<std::uint64_t> lost_{0};
  RecordedTrace* keep_;
  TelemetryPublisher* telemetry_;
  std::thread thread_;
  std::atomic<bool> done_{false};
  std::atomic<std::uint64_t> records_{0};
  std::atomic<bool> write_failed_{false};
};

}  // namespace seaforce::rt
