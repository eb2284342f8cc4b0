#pragma once
/// The HDF5 trace writer behind write_trace() (the layout is in docs/traces.md). Internal to
/// seaforce_io, which links HDF5 privately.

#include <filesystem>

#include "seaforce/io/trace_writer.hpp"

namespace seaforce::io::detail {

void write_trace_hdf5(const std::filesystem::path& file, const Trace& trace,
                      const TraceFileInfo& info);

}  // namespace seaforce::io::detail
