#include "seaforce/rt/telemetry_publisher.hpp"

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce::rt {

std::optional<std::string> TelemetryOptions::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.in_range("rate", rate, 1.0, 10000.0, "Hz")
      .in_range_int("capacity", static_cast<long long>(capacity), 2, 65536)
      .in_range("summary_period", summary_period, 1e-3, 10.0, "s");
  return v.error();
}

namespace {
const TelemetryOptions& validated(const TelemetryOptions& options) {
  if (auto error = options.validate()) throw ConfigError(*error);
  return options;
}
}  // namespace

TelemetryPublisher::TelemetryPublisher(const TelemetryOptions& options)
    : options_(validated(options)), ring_(options.capacity) {}

void TelemetryPublisher::publish_link(const LinkCounters& counters) noexcept {
  link_.back() = counters;
  link_.publish();
}

bool TelemetryPublisher::changed(const TraceRecord& r) const noexcept {
  return !first_ &&
         (r.state != last_.state || r.conditions != last_.conditions || r.latched != last_.latched);
}

void TelemetryPublisher::offer(const TraceRecord& record) noexcept {
  ++seen_;
  wakeup_.record(record.lateness_ns);
  const bool change = changed(record);
  // A nanosecond of slack: the period boundaries are sums of doubles, the record times products.
  const bool due = first_ || record.time + 1e-9 >= next_frame_;
  if (!due && !change) {
    last_ = record;
    return;
  }
  if (due) {
    // One frame per period of the stream, in phase; after a gap the next is a period later.
    const double period = 1.0 / options_.rate;
    next_frame_ = first_ ? record.time + period : next_frame_ + period;
    if (next_frame_ <= record.time) next_frame_ = record.time + period;
  }
  if (first_ || record.time >= next_summary_) {
    // The percentiles walk the histogram's buckets: a few times a second is enough for a view.
    wakeup_summary_ = wakeup_.summary();
    next_summary_ = record.time + options_.summary_period;
  }
  first_ = false;
  last_ = record;
  link_.fetch();

  TelemetryFrame frame;
  frame.record = record;
  frame.wakeup = wakeup_summary_;
  frame.link = link_.front();
  frame.link_updates = link_.published();
  frame.records_seen = seen_;
  frame.frames_dropped = dropped_since_;
  frame.change = change;
  frames_.fetch_add(1, std::memory_order_relaxed);
  if (ring_.try_push(frame)) {
    dropped_since_ = 0;
  } else {
    ++dropped_since_;
    dropped_.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace seaforce::rt
