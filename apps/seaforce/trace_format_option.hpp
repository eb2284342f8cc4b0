#pragma once
/// --trace-format csv|hdf5 (default csv), shared by the verbs that write simulation traces.

#include <CLI/CLI.hpp>

#include "seaforce/io/trace_writer.hpp"

namespace seaforce::cli {

/// Adds the option; it writes into `format`, which must outlive the parse.
void add_trace_format_option(CLI::App& command, io::TraceFormat& format);

}  // namespace seaforce::cli
