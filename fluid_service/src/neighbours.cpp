// Cell grids over fluid and wall particles, fixed-capacity neighbour lists (gather style:
// each fluid particle lists its own neighbours), and the periodic cell-order reordering.
// The renormalised density gradient (density_gradient.hpp) is accumulated in the same pass.
//
// Performance (docs/fluid-model.md): the candidates of the 3x3 cell block are filtered without
// a branch (each candidate is written to the row, the row length advances only for a hit), and
// the gradient is summed in a second loop over the hits, in the same order as before, so the
// results are bit-identical to a callback per candidate.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "floe/fluid/density_gradient.hpp"
#include "floe/fluid/simd.hpp"
#include "floe/fluid/solver.hpp"

namespace floe::fluid {

void FluidSolver::build_grids() {
  fluid_grid_.build(fp_.x, fp_.y);
  // The walls move only with the piston (set_piston): the same positions give the same grid.
  if (!wall_grid_built_ || !(piston_.x == wall_grid_piston_x_)) {
    wall_grid_.build(wp_.x, wp_.y);
    wall_grid_built_ = true;
    wall_grid_piston_x_ = piston_.x;
  }
}

void FluidSolver::reorder() {
  fluid_grid_.build(fp_.x, fp_.y);
  const auto s = fluid_grid_.sorted();
  std::vector<std::uint32_t> perm(s.begin(), s.end());
  fp_.permute(perm, scratch_, id_scratch_);
}

namespace {
// Appends the points of slots [b, e) within r2max of (px, py) to row[c...] (point index plus
// offset); returns the new count. simd::lanes candidates per comparison, and no branch per
// candidate: each one is written, the count advances only for a hit. A range that could
// overflow the row goes the clamped way (writes past cap - 1 land on the last slot; the
// caller reports the overflow).
inline std::uint32_t filter_range(const std::uint32_t* pt, const double* xs, const double* ys,
                                  std::uint32_t b, std::uint32_t e, double px, double py,
                                  double r2max, std::uint32_t offset, std::uint32_t* row,
                                  std::uint32_t c, std::uint32_t cap) {
  using simd::vd, simd::bcast;
  constexpr int L = simd::lanes;
  if (c + (e - b) <= cap) {
    const vd bpx = bcast(px), bpy = bcast(py), br2 = bcast(r2max);
    std::uint32_t k = b;
    for (; k + L <= e; k += L) {
      vd cx, cy;
      std::memcpy(&cx, xs + k, sizeof cx);
      std::memcpy(&cy, ys + k, sizeof cy);
      const vd dx = bpx - cx, dy = bpy - cy;
      const auto hit = dx * dx + dy * dy < br2;  // lanes: -1 for a hit, 0 otherwise
      for (int l = 0; l < L; ++l) {
        row[c] = pt[k + l] + offset;
        c -= static_cast<std::uint32_t>(hit[l]);
      }
    }
    for (; k < e; ++k) {
      const double dx = px - xs[k], dy = py - ys[k];
      row[c] = pt[k] + offset;
      c += static_cast<std::uint32_t>(dx * dx + dy * dy < r2max);
    }
    return c;
  }
  for (std::uint32_t k = b; k < e; ++k) {
    const double dx = px - xs[k], dy = py - ys[k];
    row[c < cap ? c : cap - 1] = pt[k] + offset;
    c += static_cast<std::uint32_t>(dx * dx + dy * dy < r2max);
  }
  return c;
}

// Appends the grid points within r2max of (px, py), in for_each_near's order, skipping the
// slot `self_slot` (the particle itself; ~0u: none).
inline std::uint32_t gather_hits(const sph::CellGrid& g, double px, double py, double r2max,
                                 std::uint32_t self_slot, std::uint32_t offset,
                                 std::uint32_t* row, std::uint32_t c, std::uint32_t cap) {
  std::uint32_t b[3], e[3];
  const int nr = g.rows_near(px, py, b, e);
  const std::uint32_t* pt = g.slot_points();
  const double* xs = g.slot_x();
  const double* ys = g.slot_y();
  for (int r = 0; r < nr; ++r) {
    if (self_slot >= b[r] && self_slot < e[r]) {
      c = filter_range(pt, xs, ys, b[r], self_slot, px, py, r2max, offset, row, c, cap);
      c = filter_range(pt, xs, ys, self_slot + 1, e[r], px, py, r2max, offset, row, c, cap);
    } else {
      c = filter_range(pt, xs, ys, b[r], e[r], px, py, r2max, offset, row, c, cap);
    }
  }
  return c;
}
}  // namespace

void FluidSolver::compute_neighbours() {
  const std::size_t n = fp_.size();
  if (nbr_.capacity == 0) {
    // Support 2h holds about pi (2h/dx)^2 particles on the lattice; leave room for
    // compression and for the fluid+wall total near corners.
    const double per = std::numbers::pi * std::pow(2.0 * cfg_.h_over_dx, 2.0);
    nbr_.capacity = static_cast<std::uint32_t>(std::ceil(1.8 * per)) + 8;
  }
  nbr_.n_fluid = static_cast<std::uint32_t>(n);
  nbr_.count.resize(n);
  nbr_.fluid_count.resize(n);
  nbr_.index.resize(n * nbr_.capacity);
  vol_.resize(n);
  const double radius = kernel_.support();
  const double r2max = radius * radius;
  const std::uint32_t cap = nbr_.capacity;
  const std::uint32_t nf = static_cast<std::uint32_t>(n);
  const double* x = fp_.x.data();
  const double* y = fp_.y.data();
  const double* rho = fp_.rho.data();
  const double* m = fp_.mass.data();
  double* vol = vol_.data();
  slot_of_.resize(n);
  std::uint32_t* slot = slot_of_.data();  // grid slot of each fluid particle
  const std::uint32_t* pts = fluid_grid_.slot_points();
  long overflow = -1;
  std::uint64_t pairs = 0;
  using simd::vd, simd::bcast, simd::gather;
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      vol[i] = m[i] / rho[i];
      slot[pts[i]] = static_cast<std::uint32_t>(i);  // pts: grid slot -> particle
    }
#pragma omp for schedule(dynamic, 256) reduction(max : overflow) reduction(+ : pairs)
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t* row = nbr_.index.data() + i * cap;
      const double px = x[i], py = y[i], ri = rho[i];
      const std::uint32_t cf =
          gather_hits(fluid_grid_, px, py, r2max, slot[i], 0, row, 0, cap);
      const std::uint32_t kf = std::min(cf, cap);
      DensityGradient grad;
      std::uint32_t k = 0;
      // simd::lanes pairs per operation, accumulated in list order (DensityGradient::add).
      for (; k + simd::lanes <= kf; k += simd::lanes) {
        const std::uint32_t* jj = row + k;
        const vd dx = bcast(px) - gather(x, jj), dy = bcast(py) - gather(y, jj);
        const vd f = simd::gradient_factor(kernel_, simd::sqrt(dx * dx + dy * dy));
        const vd vl = gather(vol, jj);
        const vd s = -f * vl;
        const vd txx = s * dx * dx, txy = s * dx * dy, tyy = s * dy * dy;
        const vd d = (gather(rho, jj) - bcast(ri)) * vl * f;
        const vd tgx = d * dx, tgy = d * dy;
        for (int l = 0; l < simd::lanes; ++l) {
          grad.mxx += txx[l];
          grad.mxy += txy[l];
          grad.myy += tyy[l];
          grad.gx += tgx[l];
          grad.gy += tgy[l];
        }
      }
      for (; k < kf; ++k) {
        const std::uint32_t j = row[k];
        const double dx = px - x[j], dy = py - y[j];
        const double f = kernel_.gradient_factor(std::sqrt(dx * dx + dy * dy));
        grad.add(dx, dy, f, vol[j], rho[j] - ri);
      }
      grad.finish(fp_.grx[i], fp_.gry[i]);
      const std::uint32_t c =
          gather_hits(wall_grid_, px, py, r2max, 0xffffffffu, nf, row, cf, cap);
      nbr_.fluid_count[i] = kf;
      nbr_.count[i] = std::min(c, cap);
      pairs += c;
      if (c > cap) overflow = std::max(overflow, static_cast<long>(i));
    }
  }
  pairs_ = pairs;
  if (overflow >= 0) {
    const auto i = static_cast<std::size_t>(overflow);
    throw NumericalFailure("fluid: step " + std::to_string(step_) + ": particle id " +
                               std::to_string(fp_.id[i]) + " at (" + std::to_string(fp_.x[i]) +
                               ", " + std::to_string(fp_.y[i]) + ") has more than " +
                               std::to_string(cap) + " neighbours (particles clumped)",
                           step_, fp_.id[i], fp_.x[i], fp_.y[i]);
  }
}

}  // namespace floe::fluid
