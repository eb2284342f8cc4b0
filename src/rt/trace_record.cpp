#include "seaforce/rt/trace_record.hpp"

#include <charconv>
#include <string>
#include <system_error>

namespace seaforce::rt {
namespace {

// Appends values to a fixed line buffer: std::to_chars writes the shortest text that reads back
// to the same double (the simulator's trace.csv does the same), without allocation or locale.
class CsvLine {
 public:
  template <class T>
  void field(T value) noexcept {
    if (end_ != buffer_) put(',');
    const auto [ptr, error] = std::to_chars(end_, buffer_ + sizeof(buffer_), value);
    if (error != std::errc()) {
      overflow_ = true;
      return;
    }
    end_ = ptr;
  }
  void put(char c) noexcept {
    if (end_ == buffer_ + sizeof(buffer_)) {
      overflow_ = true;
      return;
    }
    *end_++ = c;
  }
  bool write(std::FILE* file) noexcept {
    put('\n');
    if (overflow_) return false;
    const auto size = static_cast<std::size_t>(end_ - buffer_);
    return std::fwrite(buffer_, 1, size, file) == size;
  }

 private:
  // 19 fields of at most 24 characters (-2.2250738585072014e-308) and their separators.
  char buffer_[512];
  char* end_ = buffer_;
  bool overflow_ = false;
};

}  // namespace

std::span<const TraceColumn> trace_columns() noexcept {
  static constexpr TraceColumn kColumns[] = {
      {"cycle", "", "control period counter since the start"},
      {"time", "s", "time since the start of the run"},
      {"lateness_ns", "ns", "wake-up minus deadline"},
      {"update_ns", "ns", "controller update() time; -1 when it did not run"},
      {"tau_d", "Nm", "reference torque"},
      {"tau_s", "Nm", "measured spring torque k_nominal (theta_m - theta_h)"},
      {"theta_m", "rad", "motor-side angle"},
      {"theta_h", "rad", "human-side angle"},
      {"omega_m", "rad/s", "motor-side velocity"},
      {"omega_h", "rad/s", "human-side velocity"},
      {"alpha_h", "rad/s^2", "human-side acceleration"},
      {"tau_command", "Nm", "torque sent to the drive"},
      {"w", "Nm/s", "the controller's sliding variable (NaN if none)"},
      {"conditions", "", "FaultSet bits failing this period"},
      {"latched", "", "FaultSet bits latched"},
      {"controller_status", "", "StatusFlag bits"},
      {"state", "", "SupervisorState"},
      {"fresh", "", "1 when this period's sample was accepted"},
      {"parameter_version", "", "which published controller ran"},
  };
  return kColumns;
}

const char* trace_csv_header() noexcept {
  static const std::string header = [] {
    std::string line;
    for (const TraceColumn& c : trace_columns()) {
      if (!line.empty()) line += ',';
      line += c.name;
    }
    return line + "\n";
  }();
  return header.c_str();
}

bool write_csv_row(std::FILE* file, const TraceRecord& r) noexcept {
  CsvLine line;
  line.field(r.cycle);
  line.field(r.time);
  line.field(r.lateness_ns);
  line.field(r.update_ns);
  for (const double value : {r.tau_d, r.tau_s, r.theta_m, r.theta_h, r.omega_m, r.omega_h,
                             r.alpha_h, r.tau_command, r.w}) {
    line.field(value);
  }
  line.field(r.conditions);
  line.field(r.latched);
  line.field(static_cast<unsigned>(r.controller_status));
  line.field(static_cast<unsigned>(r.state));
  line.field(static_cast<unsigned>(r.fresh));
  line.field(r.parameter_version);
  return line.write(file);
}

}  // namespace seaforce::rt
