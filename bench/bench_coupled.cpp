// bench_coupled: the same coupled case (about 83k fluid, 1.9k ice particles) run through the
// services over ipc and in-process, side by side in one benchmark run.
//  BM_CoupledInProcess, BM_CoupledServices: items_per_second = fluid particle-steps per second;
//    bus_fraction = bus_seconds / wall_seconds of the multi-process run (from its summary.json).
//  BM_CoupledServicesOverInProcess: pairs of runs, in-process then services, one after the
//    other (alternating which goes first); counters are medians over 10 pairs, so a noisy shared
//    machine moves both runs of a pair alike: wall_ratio = services / in-process wall_seconds
//    (the target is <= 1.10), wall_ratio_of_totals (the summed walls), bus_fraction (target < 5%),
//    loop_ratio (the macro-step loops only, without the set-up and the services' launch).
//  BM_ConcurrentOverSerial: pairs of multi-process runs, the concurrent schedule against the
//    paper's serial one (alternating order): wall_ratio and loop_ratio (the macro-step loops
//    only) = concurrent / serial, medians over 6 pairs; below 1 is what overlapping the two
//    solvers buys on this machine.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "floe/coordinator/run.hpp"

namespace {

constexpr long kSteps = 200;

double json_number(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\":");
  if (at == std::string::npos) return 0.0;
  return std::stod(text.substr(at + key.size() + 3));
}

struct Measured {
  double wall = 0.0, bus = 0.0, fluid = 0.0, loop = 0.0;
};

// One run of kSteps macro steps; false if it failed.
bool run_once(bool in_process, Measured& m, const std::string& schedule = "serial_frozen_force") {
  const std::filesystem::path out = std::filesystem::temp_directory_path() /
                                    ((in_process ? "bench_coupled_inproc_" : "bench_coupled_services_") + schedule);
  floe::coordinator::RunOptions o;
  o.case_file = std::string(FLOE_SOURCE_DIR) + "/bench/coupled_80k.yaml";
  o.out_dir = out;
  o.in_process = in_process;
  o.stop_after_steps = kSteps;
  o.progress = false;
  o.plots = false;
  o.quiet_summary = true;
  o.overrides = {"run.schedule=" + schedule};
  if (floe::coordinator::run_case(o) != 0) return false;
  std::ifstream in(out / "summary.json");
  std::stringstream ss;
  ss << in.rdbuf();
  m = {json_number(ss.str(), "wall_seconds"), json_number(ss.str(), "bus_seconds"), json_number(ss.str(), "fluid"),
       json_number(ss.str(), "loop_seconds")};
  std::filesystem::remove_all(out);
  return true;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void run_coupled(benchmark::State& state, bool in_process) {
  double wall = 0.0, bus = 0.0, fluid = 0.0;
  for (auto _ : state) {
    Measured m;
    if (!run_once(in_process, m)) {
      state.SkipWithError("the coupled run failed; see its summary.json");
      return;
    }
    wall += m.wall;
    bus += m.bus;
    fluid = m.fluid;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kSteps * fluid));
  state.counters["bus_fraction"] = wall > 0 ? bus / wall : 0.0;
  state.counters["fluid_particles"] = fluid;
}

void BM_CoupledServices(benchmark::State& state) { run_coupled(state, false); }
void BM_CoupledInProcess(benchmark::State& state) { run_coupled(state, true); }

void BM_CoupledServicesOverInProcess(benchmark::State& state) {
  std::vector<double> ratio, loop_ratio, bus_fraction;
  double in_process_total = 0.0, services_total = 0.0;
  bool services_first = false;
  for (auto _ : state) {
    // Alternate which mode of a pair runs first, so a drift of the machine's speed over the
    // benchmark (another tenant, the host's clock) moves both modes alike.
    Measured a, b;
    const bool ok = services_first ? run_once(false, b) && run_once(true, a) : run_once(true, a) && run_once(false, b);
    if (!ok) {
      state.SkipWithError("a coupled run failed; see its summary.json");
      return;
    }
    services_first = !services_first;
    ratio.push_back(b.wall / a.wall);
    loop_ratio.push_back(b.loop / a.loop);
    bus_fraction.push_back(b.bus / b.wall);
    in_process_total += a.wall;
    services_total += b.wall;
  }
  state.counters["wall_ratio"] = median(ratio);
  state.counters["loop_ratio"] = median(loop_ratio);
  state.counters["wall_ratio_of_totals"] = services_total / in_process_total;
  state.counters["wall_ratio_min"] = *std::min_element(ratio.begin(), ratio.end());
  state.counters["wall_ratio_max"] = *std::max_element(ratio.begin(), ratio.end());
  state.counters["bus_fraction"] = median(bus_fraction);
}

void BM_ConcurrentOverSerial(benchmark::State& state) {
  std::vector<double> wall_ratio, loop_ratio;
  bool concurrent_first = false;
  for (auto _ : state) {
    Measured serial, concurrent;
    const bool ok = concurrent_first
                        ? run_once(false, concurrent, "concurrent") && run_once(false, serial)
                        : run_once(false, serial) && run_once(false, concurrent, "concurrent");
    if (!ok) {
      state.SkipWithError("a coupled run failed; see its summary.json");
      return;
    }
    concurrent_first = !concurrent_first;
    wall_ratio.push_back(concurrent.wall / serial.wall);
    loop_ratio.push_back(concurrent.loop / serial.loop);
  }
  state.counters["wall_ratio"] = median(wall_ratio);
  state.counters["loop_ratio"] = median(loop_ratio);
  state.counters["loop_ratio_min"] = *std::min_element(loop_ratio.begin(), loop_ratio.end());
  state.counters["loop_ratio_max"] = *std::max_element(loop_ratio.begin(), loop_ratio.end());
}

}  // namespace

BENCHMARK(BM_CoupledInProcess)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_CoupledServices)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_CoupledServicesOverInProcess)->Unit(benchmark::kSecond)->Iterations(10)->UseRealTime();
BENCHMARK(BM_ConcurrentOverSerial)->Unit(benchmark::kSecond)->Iterations(6)->UseRealTime();

BENCHMARK_MAIN();
