// Prints the pair loops' lane count, then a digest of a fluid run's state bits: a dam break
// (free surface, walls, splashes) of 5,000 particles, 80 steps at the Eq. 15 bound. Built once
// per x86-64 level (tests/fluid/CMakeLists.txt); fluid.same_bits_at_x86_levels compares them.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "floe/fluid/simd.hpp"
#include "floe/fluid/solver.hpp"

namespace {
// FNV-1a over the bytes of each value.
void mix(std::uint64_t& h, const std::vector<double>& v) {
  for (double d : v) {
    unsigned char b[sizeof d];
    std::memcpy(b, &d, sizeof d);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  }
}
}  // namespace

int main() {
  floe::fluid::FluidConfig c;
  c.dx = 0.01;
  c.water_length = 0.5;
  c.depth = 1.0;
  c.tank_length = 2.0;
  c.tank_height = 1.5;
  c.u_max = 4.5;
  c.delta = 0.1;
  floe::fluid::FluidSolver s(c);
  for (int k = 0; k < 80; ++k) s.step(s.dt_bound());
  const auto& p = s.particles();
  std::uint64_t h = 14695981039346656037ull;
  for (const auto* v : {&p.x, &p.y, &p.vx, &p.vy, &p.rho, &p.p, &p.ax, &p.ay}) mix(h, *v);
  std::printf("lanes %d\n", floe::fluid::simd::lanes);
  std::printf("%016llx %zu particles, t = %.17g s\n", static_cast<unsigned long long>(h),
              p.size(), s.time());
  return 0;
}
