#include "seaforce/rt/trace_record.hpp"

#include <cinttypes>

namespace seaforce::rt {

const char* trace_csv_header() noexcept {
  return "cycle,time,lateness_ns,update_ns,tau_d,tau_s,theta_m,theta_h,omega_m,omega_h,alpha_h,"
         "tau_command,w,conditions,latched,controller_status,state,fresh,parameter_version\n";
}

bool write_csv_row(std::FILE* file, const TraceRecord& r) noexcept {
  return std::fprintf(file,
                      "%" PRIu64 ",%.9g,%" PRId64 ",%" PRId64
                      ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%" PRIu32 ",%" PRIu32
                      ",%u,%u,%u,%" PRIu64 "\n",
                      r.cycle, r.time, r.lateness_ns, r.update_ns, r.tau_d, r.tau_s, r.theta_m,
                      r.theta_h, r.omega_m, r.omega_h, r.alpha_h, r.tau_command, r.w, r.conditions,
                      r.latched, static_cast<unsigned>(r.controller_status),
                      static_cast<unsigned>(r.state), static_cast<unsigned>(r.fresh),
                      r.parameter_version) > 0;
}

}  // namespace seaforce::rt
