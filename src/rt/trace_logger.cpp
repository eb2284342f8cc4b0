#include "seaforce/rt/trace_logger.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <new>
#include <stdexcept>

namespace seaforce::rt {

TraceLogger::TraceLogger(SpscRing<TraceRecord>& ring, const std::string& csv_path,
                         RecordedTrace* keep, TelemetryPublisher* telemetry)
    : ring_(ring), csv_path_(csv_path), keep_(keep), telemetry_(telemetry) {
  if (csv_path.empty()) return;
  file_ = std::fopen(csv_path.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error(csv_path + ": cannot write the trace: " + std::strerror(errno));
  }
  if (std::fputs(trace_csv_header(), file_) < 0) fail_file(errno);
}

TraceLogger::~TraceLogger() { finish(); }

void TraceLogger::start() {
  thread_ = std::thread([this] { run(); });
}

void TraceLogger::finish() {
  done_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  drain();
  if (file_ != nullptr) {
    // fclose() flushes what is left: a failure there loses the records still buffered.
    errno = 0;
    if (std::fclose(file_) != 0 && !file_failed_) fail_file(errno);
    file_ = nullptr;
  }
}

std::string TraceLogger::failure() const {
  std::string why;
  if (const int error = file_error_.load(std::memory_order_relaxed); error != 0) {
    why = "cannot write " + csv_path_ + ": " + std::strerror(error);
  } else if (file_failed_) {
    why = "cannot write " + csv_path_ + " (no error code)";
  }
  if (memory_failed_) {
    why += std::string(why.empty() ? "" : "; ") + "out of memory keeping the trace";
  }
  return why;
}

void TraceLogger::fail_file(int error) noexcept {
  file_failed_ = true;
  file_error_.store(error, std::memory_order_relaxed);
  lost_.fetch_add(unflushed_, std::memory_order_relaxed);
  unflushed_ = 0;
  write_failed_.store(true, std::memory_order_relaxed);
}

void TraceLogger::write_row(const TraceRecord& record) noexcept {
  if (file_failed_) {
    lost_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  ++unflushed_;
  errno = 0;
  if (!write_csv_row(file_, record)) fail_file(errno);
}

void TraceLogger::drain() noexcept {
  bool wrote = false;
  while (auto record = ring_.try_pop()) {
    records_.fetch_add(1, std::memory_order_relaxed);
    if (file_ != nullptr) {
      write_row(*record);
      wrote = true;
    }
    if (keep_ != nullptr) {
      try {
        keep_->append(*record);
      } catch (const std::bad_alloc&) {
        // An incomplete trace is never written as if whole: write_failed() says so, and no
        // further records are kept (the columns would no longer be the same length).
        memory_failed_ = true;
        write_failed_.store(true, std::memory_order_relaxed);
        keep_ = nullptr;
      }
    }
    if (telemetry_ != nullptr) telemetry_->offer(*record);
  }
  // One flush per drain (every millisecond): a failure is seen within a millisecond, and the
  // records it loses are those written since the last flush that succeeded.
  if (wrote && !file_failed_) {
    errno = 0;
    if (std::fflush(file_) != 0) {
      fail_file(errno);
    } else {
      unflushed_ = 0;
    }
  }
}

void TraceLogger::run() noexcept {
  while (!done_.load(std::memory_order_acquire)) {
    drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  drain();
}

}  // namespace seaforce::rt
