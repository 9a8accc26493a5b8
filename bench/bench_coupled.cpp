// bench_coupled: the same coupled case (about 83k fluid, 1.9k ice particles) run through the
// services over ipc and in-process, side by side in one benchmark run.
//  BM_CoupledInProcess, BM_CoupledServices: items_per_second = fluid particle-steps per second;
//    bus_fraction = bus_seconds / wall_seconds of the multi-process run (from its summary.json).
//  BM_CoupledServicesOverInProcess: pairs of runs, in-process then services, one after the
//    other (alternating which goes first); counters are medians over 10 pairs, so a noisy shared
//    machine moves both runs of a pair alike: wall_ratio = services / in-process wall_seconds
//    (the target is <= 1.10), wall_ratio_of_totals (the summed walls), bus_fraction (target < 5%),
//    loop_ratio (the macro-step loops only, without the set-up and the services' launch),
//    fluid_step_ratio and ice_step_ratio (each solver's own step seconds, services / in-process),
//    in_process_wall_s and services_wall_s (the medians of each mode's wall_seconds).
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

// The number after the first "key": at or after `from` (0 if there is none).
double json_number(const std::string& text, const std::string& key, std::size_t from = 0) {
  const auto at = text.find("\"" + key + "\":", from);
  if (at == std::string::npos) return 0.0;
  return std::stod(text.substr(at + key.size() + 3));
}

struct Measured {
  double wall = 0.0, bus = 0.0, fluid = 0.0, loop = 0.0;
  double fluid_step = 0.0, ice_step = 0.0;  // each solver's own handler seconds (step_seconds)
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
  const std::string text = ss.str();
  const std::size_t steps = text.find("\"step_seconds\":");
  m = {json_number(text, "wall_seconds"), json_number(text, "bus_seconds"), json_number(text, "fluid"),
       json_number(text, "loop_seconds"), json_number(text, "fluid", steps), json_number(text, "ice", steps)};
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

struct Mode {
  bool in_process = false;
  std::string schedule = "serial_frozen_force";
};

// Interleaved pairs (base, other), alternating which runs first, so that a drift of the
// machine's speed over the benchmark (another tenant, the host's clock) moves both alike.
// False (and the state marked) if a run failed.
bool run_pairs(benchmark::State& state, const Mode& base, const Mode& other,
               std::vector<std::pair<Measured, Measured>>& pairs) {
  bool other_first = false;
  for (auto _ : state) {
    Measured a, b;
    const bool ok = other_first ? run_once(other.in_process, b, other.schedule) && run_once(base.in_process, a, base.schedule)
                                : run_once(base.in_process, a, base.schedule) && run_once(other.in_process, b, other.schedule);
    if (!ok) {
      state.SkipWithError("a coupled run failed; see its summary.json");
      return false;
    }
    other_first = !other_first;
    pairs.emplace_back(a, b);
  }
  return true;
}

// name = the median of v; name_min, name_max its range.
void spread(benchmark::State& state, const std::string& name, const std::vector<double>& v) {
  state.counters[name] = median(v);
  state.counters[name + "_min"] = *std::min_element(v.begin(), v.end());
  state.counters[name + "_max"] = *std::max_element(v.begin(), v.end());
}

void BM_CoupledServicesOverInProcess(benchmark::State& state) {
  std::vector<std::pair<Measured, Measured>> pairs;
  if (!run_pairs(state, Mode{true}, Mode{false}, pairs)) return;
  std::vector<double> ratio, loop_ratio, bus_fraction, fluid_step_ratio, ice_step_ratio, in_process_wall, services_wall;
  double in_process_total = 0.0, services_total = 0.0;
  for (const auto& [a, b] : pairs) {
    ratio.push_back(b.wall / a.wall);
    loop_ratio.push_back(b.loop / a.loop);
    bus_fraction.push_back(b.bus / b.wall);
    fluid_step_ratio.push_back(b.fluid_step / a.fluid_step);
    ice_step_ratio.push_back(b.ice_step / a.ice_step);
    in_process_wall.push_back(a.wall);
    services_wall.push_back(b.wall);
    in_process_total += a.wall;
    services_total += b.wall;
  }
  spread(state, "wall_ratio", ratio);
  state.counters["loop_ratio"] = median(loop_ratio);
  state.counters["wall_ratio_of_totals"] = services_total / in_process_total;
  state.counters["bus_fraction"] = median(bus_fraction);
  spread(state, "fluid_step_ratio", fluid_step_ratio);
  spread(state, "ice_step_ratio", ice_step_ratio);
  state.counters["in_process_wall_s"] = median(in_process_wall);
  state.counters["services_wall_s"] = median(services_wall);
}

void BM_ConcurrentOverSerial(benchmark::State& state) {
  std::vector<std::pair<Measured, Measured>> pairs;
  if (!run_pairs(state, Mode{false}, Mode{false, "concurrent"}, pairs)) return;
  std::vector<double> wall_ratio, loop_ratio;
  for (const auto& [serial, concurrent] : pairs) {
    wall_ratio.push_back(concurrent.wall / serial.wall);
    loop_ratio.push_back(concurrent.loop / serial.loop);
  }
  state.counters["wall_ratio"] = median(wall_ratio);
  spread(state, "loop_ratio", loop_ratio);
}

}  // namespace

BENCHMARK(BM_CoupledInProcess)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_CoupledServices)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_CoupledServicesOverInProcess)->Unit(benchmark::kSecond)->Iterations(10)->UseRealTime();
BENCHMARK(BM_ConcurrentOverSerial)->Unit(benchmark::kSecond)->Iterations(6)->UseRealTime();

BENCHMARK_MAIN();
