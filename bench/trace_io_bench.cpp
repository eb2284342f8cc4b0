// The cost of writing a simulation's trace: a 60 s run of the paper's closed loop (ILA, 3 kHz,
// 180000 rows) as the bare loop into a preallocated Trace, and as simulate() followed by the
// trace written to a file in CSV and in HDF5, measured in the same run so that the ratios hold
// on a loaded machine. The file goes to $TMPDIR (default /tmp); its size is reported.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "bench_support.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/io/trace_writer.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace {

using seaforce::Scenario;
using seaforce::io::TraceFormat;

Scenario sixty_seconds() {
  Scenario s;  // defaults: Table 1 plant, wood frame held until 1.4 s, 4 Hz 0.2 Nm, ILA
  s.controller.set_kind(seaforce::ControllerKind::kIla);
  s.sim.duration = 60.0;
  return s;
}

void BM_BareLoop60s(benchmark::State& state) {
  const Scenario s = sixty_seconds();
  seaforce::bench::measure_closed_loop(
      state, seaforce::make_controller(s.controller, s.sim.control_period()), s);
}

void simulate_and_write(benchmark::State& state, TraceFormat format) {
  const Scenario s = sixty_seconds();
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("seaforce_trace_io_bench" + std::string(seaforce::io::file_extension(format)));
  const seaforce::io::TraceFileInfo info{seaforce::to_yaml(s)};
  for (auto _ : state) {
    const seaforce::SimulationResult r = seaforce::simulate(s);
    seaforce::io::write_trace(file, r.trace, format, info);
  }
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  std::filesystem::remove(file);
}

void BM_SimulateCsv60s(benchmark::State& state) { simulate_and_write(state, TraceFormat::kCsv); }
void BM_SimulateHdf5_60s(benchmark::State& state) { simulate_and_write(state, TraceFormat::kHdf5); }

BENCHMARK(BM_BareLoop60s)->Unit(benchmark::kMillisecond)->Repetitions(3);
BENCHMARK(BM_SimulateCsv60s)->Unit(benchmark::kMillisecond)->Repetitions(3);
BENCHMARK(BM_SimulateHdf5_60s)->Unit(benchmark::kMillisecond)->Repetitions(3);

}  // namespace
