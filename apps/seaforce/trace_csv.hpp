#pragma once
/// A Trace as CSV: a header row with Trace::column_names() (t, tau_d, tau_s, tau_s_meas, tau_m,
/// tau_m_delivered, theta_m, theta_h, omega_m, omega_h, w, tau_r, tau_contact, tau_human,
/// status), then one row per control period. Numbers in shortest round-trip form; a column the
/// trace marks undefined (w for a controller without a sliding variable, tau_r except for the
/// adaptive one) is empty; a non-finite value anywhere else is written `nan`, `inf` or `-inf`,
/// never as an empty cell; status is the integer of StatusFlag bits.

#include <filesystem>
#include <ostream>

#include "seaforce/sim/trace.hpp"

namespace seaforce::cli {

void write_trace_csv(std::ostream& out, const Trace& trace);
/// Throws std::runtime_error naming the file and the reason (errno text) when it cannot be written.
void write_trace_csv(const std::filesystem::path& file, const Trace& trace);

}  // namespace seaforce::cli
