// Fluid solver throughput: still tank and dam break at about 20k, 80k and 320k particles, with
// 1 and 2 OpenMP threads, at h/dx = 2 (default) and 1.385. One iteration = one step (one force evaluation).
// items_per_second = particle force evaluations per second; pairs_per_second = neighbour pair
// interactions (fluid-fluid + fluid-wall, per gather side) per second; bytes_per_particle;
// evals_per_cpu_s = evaluations per process CPU second (all threads).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <ctime>

#include "floe/fluid/solver.hpp"

using namespace floe::fluid;

namespace {

// n_target particles; still tank: a layer 2 wide per 1 deep; dam break: a column a x 2a in a
// tank 4a long.
FluidConfig make_case(bool dam_break, long n_target) {
  FluidConfig c;
  c.dx = 0.01;
  if (dam_break) {
    const long nx = std::lround(std::sqrt(n_target / 2.0));
    c.water_length = nx * c.dx;
    c.depth = 2 * nx * c.dx;
    c.tank_length = 4 * c.water_length;
    c.tank_height = 1.5 * c.depth;
    c.u_max = std::sqrt(2.0 * 9.81 * c.depth);
    c.delta = 0.1;
  } else {
    const long ny = std::lround(std::sqrt(n_target / 2.0));
    c.depth = ny * c.dx;
    c.water_length = c.tank_length = 2 * ny * c.dx;
    c.tank_height = 1.5 * c.depth;
    c.u_max = std::sqrt(2.0 * 9.81 * c.depth);
    c.delta = 0.1;
  }
  return c;
}

void run(benchmark::State& state, bool dam_break, double h_over_dx = 0.0, bool hex = false) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  FluidConfig cfg = make_case(dam_break, state.range(0));
  if (h_over_dx > 0.0) cfg.h_over_dx = h_over_dx;
  if (hex) cfg.lattice = Lattice::hexagonal;
  FluidSolver s(cfg);
  for (int k = 0; k < 5; ++k) s.step(s.dt_bound());  // warm up (first reorder, caches)
  std::uint64_t pairs = 0;
  timespec c0{}, c1{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
  for (auto _ : state) {
    s.step(s.dt_bound());
    pairs += s.pair_count();
  }
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
  const double cpu = (c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * s.particle_count()));
  state.counters["pairs_per_second"] =
      benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
  state.counters["particles"] = static_cast<double>(s.particle_count());
  // Evaluations per second of CPU time summed over all threads: on a shared machine the
  // per-thread cost, whatever share of the cores the run got (run with
  // OMP_WAIT_POLICY=passive, or spinning at the barriers counts as work).
  state.counters["evals_per_cpu_s"] =
      static_cast<double>(state.iterations()) * static_cast<double>(s.particle_count()) / cpu;
  state.counters["bytes_per_particle"] =
      static_cast<double>(s.memory_bytes()) / static_cast<double>(s.particle_count());
  const auto& t = s.timers();
  const double tot = t.grid + t.walls + t.gradient + t.forces + t.integrate;
  state.counters["frac_grid"] = t.grid / tot;
  state.counters["frac_walls"] = t.walls / tot;
  state.counters["frac_grad_cont"] = t.gradient / tot;
  state.counters["frac_momentum"] = t.forces / tot;
  state.counters["frac_integrate"] = t.integrate / tot;
}

void BM_StillTank(benchmark::State& state) { run(state, false); }
void BM_DamBreak(benchmark::State& state) { run(state, true); }
// h/dx = 1.385 on the square lattice (quiescent, docs/fluid-model.md), comparable to
// DualSPHysics' usual 1.414: the setting of the 3.6 M evaluations/s target.
void BM_StillTank1385(benchmark::State& state) { run(state, false, 1.385); }
void BM_DamBreak1385(benchmark::State& state) { run(state, true, 1.385); }
// Smaller kernels (docs/fluid-model.md, lattice stability): range(2) = 1000 h/dx,
// range(3) = 1 for the triangular start lattice.
void BM_StillTankKernel(benchmark::State& state) {
  run(state, false, static_cast<double>(state.range(2)) / 1000.0, state.range(3) != 0);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {20000L, 80000L, 320000L})
    for (long t : {1L, 2L}) b->Args({n, t});
  b->ArgNames({"particles", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime()
      ->MinTime(1.0);
}

}  // namespace

BENCHMARK(BM_StillTank)->Apply(sizes);
BENCHMARK(BM_DamBreak)->Apply(sizes);
BENCHMARK(BM_StillTank1385)->Apply(sizes);
BENCHMARK(BM_DamBreak1385)->Apply(sizes);
BENCHMARK(BM_StillTankKernel)
    ->Args({80000, 2, 2000, 0})
    ->Args({80000, 2, 1385, 0})
    ->Args({80000, 2, 1300, 1})
    ->ArgNames({"particles", "threads", "h_over_dx_milli", "hexagonal"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);
BENCHMARK_MAIN();
