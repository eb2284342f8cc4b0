#include "seaforce/rt/run_report.hpp"

#include <cstdio>
#include <ostream>

namespace seaforce::rt {

namespace {
std::string row(const char* name, const LatencySummary& s) {
  char line[160];
  std::snprintf(line, sizeof(line), "  %-16s %10.1f %10.1f %10.1f %10.1f %10.1f %10llu\n", name,
                s.mean_us, s.p50_us, s.p99_us, s.p999_us, s.max_us,
                static_cast<unsigned long long>(s.count));
  return line;
}
}  // namespace

void print_report(std::ostream& out, const RunReport& r) {
  out << "seaforce run: " << r.hardware << " backend, controller " << r.controller << ", "
      << r.control_rate << " Hz, " << r.cycles << " cycles of " << r.expected_cycles
      << " expected in " << r.elapsed << " s\n";
  out << "  real-time: SCHED_FIFO "
      << (r.realtime.fifo ? "yes (priority " + std::to_string(r.realtime.priority) + ")"
                          : std::string("no"))
      << ", CPU " << (r.realtime.affinity ? std::to_string(r.realtime.cpu) : std::string("any"))
      << ", memory locked " << (r.realtime.memory_locked ? "yes" : "no") << "\n";
  for (const std::string& w : r.warnings) out << "  warning: " << w << "\n";
  out << "  overruns " << r.overruns << ", skipped periods " << r.skipped_periods
      << ", trace records " << r.trace_records << " (dropped " << r.trace_dropped
      << ", lost to write errors " << r.trace_write_lost << ")"
      << ", parameter updates " << r.parameter_updates << "\n";
  out << "  [us]                   mean        p50        p99      p99.9        max      count\n";
  out << row("wake-up latency", r.wakeup_latency) << row("period jitter", r.period_jitter)
      << row("update()", r.update_time) << row("cycle", r.cycle_time);
  out << "  supervisor: " << to_string(r.final_state) << ", latched " << to_string(r.latched);
  if (r.first_fault) out << " (first " << to_string(*r.first_fault) << ")";
  out << "; samples accepted " << r.supervisor.accepted << ", missing " << r.supervisor.missing
      << ", repeated " << r.supervisor.repeated << ", stale " << r.supervisor.stale << ", late "
      << r.supervisor.late << ", lost " << r.supervisor.lost << ", spikes rejected "
      << r.supervisor.spikes_rejected << "\n";
  if (r.link.sent + r.link.datagrams > 0) {
    out << "  link: sent " << r.link.sent << ", received " << r.link.datagrams << ", accepted "
        << r.link.accepted << ", dropped " << r.link.dropped_total() << " (";
    for (std::size_t i = 1; i < kParseStatusCount; ++i) {
      const auto reason = static_cast<ParseStatus>(i);
      out << (i > 1 ? ", " : "") << to_string(reason) << " " << r.link.dropped_by(reason);
    }
    out << "), foreign " << r.link.foreign << ", lost " << r.link.lost << ", duplicates "
        << r.link.duplicates << ", old " << r.link.old << ", sessions " << r.link.sessions
        << " (handshakes tried " << r.link.handshake_attempts << ")\n";
  }
  if (r.fault_periods > 0) {
    out << "  safe reaction: " << r.fault_periods << " periods in fault, " << r.fault_torque_periods
        << " with torque, max |torque| " << r.fault_max_abs_torque << " Nm\n";
  }
  if (!r.stop.reason.empty()) {
    out << "  stopped: " << r.stop.reason << "; the loop saw it " << r.stop.seen_after_request * 1e6
        << " us after the request and " << r.stop.periods_after_request
        << " periods began after it; zero torque written " << r.stop.zero_torque_after_seen * 1e6
        << " us after the loop saw it\n";
  }
  out << "  tracking while active (" << r.active_cycles << " cycles): RMS error "
      << r.rms_error * 1e3 << " mNm, max " << r.max_abs_error * 1e3 << " mNm\n";
}

}  // namespace seaforce::rt
