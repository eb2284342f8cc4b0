#include "seaforce/rt/trace_record.hpp"

#include <charconv>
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

const char* trace_csv_header() noexcept {
  return "cycle,time,lateness_ns,update_ns,tau_d,tau_s,theta_m,theta_h,omega_m,omega_h,alpha_h,"
         "tau_command,w,conditions,latched,controller_status,state,fresh,parameter_version\n";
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
