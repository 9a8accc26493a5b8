#include "floe/sph/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <omp.h>

namespace floe::sph {

void CellGrid::build(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = x.size();
  sorted_.resize(n);
  xs_.resize(n);
  ys_.resize(n);
  cell_of_.resize(n);
  if (n == 0) {
    nx_ = ny_ = 0;
    cell_start_.assign(1, 0);
    return;
  }
  double xmin = x[0], xmax = x[0], ymin = y[0], ymax = y[0];
  // min/max are exact in any order; the parallel loops below produce the same grid as the
  // serial counting sort (each thread counts and scatters its own contiguous block of points,
  // in block order within a cell), so the result is independent of the thread count.
  const bool par = n >= 16384;
#pragma omp parallel for schedule(static) if (par) reduction(min : xmin, ymin) \
    reduction(max : xmax, ymax)
  for (std::size_t i = 1; i < n; ++i) {
    xmin = std::min(xmin, x[i]);
    xmax = std::max(xmax, x[i]);
    ymin = std::min(ymin, y[i]);
    ymax = std::max(ymax, y[i]);
  }
  if (!std::isfinite(xmin + xmax + ymin + ymax))
    throw std::runtime_error("CellGrid::build: non-finite particle coordinate");
  x0_ = xmin;
  y0_ = ymin;
  nx_ = static_cast<long>((xmax - xmin) * inv_cell_) + 1;
  ny_ = static_cast<long>((ymax - ymin) * inv_cell_) + 1;
  if (static_cast<double>(nx_) * static_cast<double>(ny_) > 4.0e8)
    throw std::runtime_error("CellGrid::build: domain spans too many cells (particles far apart)");
  const std::size_t ncell = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  const int nblock = par && ncell <= 4 * n ? std::min(omp_get_max_threads(), 8) : 1;
  // Block b holds points [n b / nblock, n (b + 1) / nblock).
  block_count_.assign(static_cast<std::size_t>(nblock) * (ncell + 1), 0);
  cell_start_.assign(ncell + 1, 0);
#pragma omp parallel for schedule(static, 1) num_threads(nblock) if (nblock > 1)
  for (int blk = 0; blk < nblock; ++blk) {
    std::uint32_t* cnt = block_count_.data() + static_cast<std::size_t>(blk) * (ncell + 1);
    const std::size_t lo = n * blk / nblock, hi = n * (blk + 1) / nblock;
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t c = static_cast<std::size_t>(cell_coord(y[i], y0_)) * nx_ +
                            static_cast<std::size_t>(cell_coord(x[i], x0_));
      cell_of_[i] = static_cast<std::uint32_t>(c);
      ++cnt[c];
    }
  }
  // Cell starts, and each block's first slot within each cell (block order = point order).
  std::uint32_t run = 0;
  for (std::size_t c = 0; c < ncell; ++c) {
    cell_start_[c] = run;
    for (int blk = 0; blk < nblock; ++blk) {
      std::uint32_t& k = block_count_[static_cast<std::size_t>(blk) * (ncell + 1) + c];
      const std::uint32_t m = k;
      k = run;
      run += m;
    }
  }
  cell_start_[ncell] = run;
  // Stable scatter: points keep their relative order within a cell (deterministic).
#pragma omp parallel for schedule(static, 1) num_threads(nblock) if (nblock > 1)
  for (int blk = 0; blk < nblock; ++blk) {
    std::uint32_t* next = block_count_.data() + static_cast<std::size_t>(blk) * (ncell + 1);
    const std::size_t lo = n * blk / nblock, hi = n * (blk + 1) / nblock;
    for (std::size_t i = lo; i < hi; ++i) {
      const std::uint32_t slot = next[cell_of_[i]]++;
      sorted_[slot] = static_cast<std::uint32_t>(i);
      xs_[slot] = x[i];
      ys_[slot] = y[i];
    }
  }
}

}  // namespace floe::sph
