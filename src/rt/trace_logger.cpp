#include "seaforce/rt/trace_logger.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <new>
#include <stdexcept>

namespace seaforce::rt {

TraceLogger::TraceLogger(SpscRing<TraceRecord>& ring, const std::string& csv_path,
                         RecordedTrace* keep, TelemetryPublisher* telemetry)
    : ring_(ring), keep_(keep), telemetry_(telemetry) {
  if (csv_path.empty()) return;
  file_ = std::fopen(csv_path.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error("cannot write trace '" + csv_path + "': " + std::strerror(errno));
  }
  if (std::fputs(trace_csv_header(), file_) < 0) write_failed_ = true;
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
    if (std::fclose(file_) != 0) write_failed_ = true;
    file_ = nullptr;
  }
}

void TraceLogger::drain() noexcept {
  while (auto record = ring_.try_pop()) {
    records_.fetch_add(1, std::memory_order_relaxed);
    if (file_ != nullptr && !write_csv_row(file_, *record)) {
      write_failed_.store(true, std::memory_order_relaxed);
    }
    if (keep_ != nullptr) {
      try {
        keep_->append(*record);
      } catch (const std::bad_alloc&) {
        // An incomplete trace is never written as if whole: write_failed() says so, and no
        // further records are kept (the columns would no longer be the same length).
        write_failed_.store(true, std::memory_order_relaxed);
        keep_ = nullptr;
      }
    }
    if (telemetry_ != nullptr) telemetry_->offer(*record);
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
