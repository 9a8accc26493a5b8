#pragma once
// Cell-linked neighbour grid: cells of side equal to the support radius, rebuilt in O(N)
// by a counting sort. Queries visit the 3x3 block of cells around a point.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace floe::sph {

class CellGrid {
 public:
  explicit CellGrid(double cell_size) : cell_(cell_size), inv_cell_(1.0 / cell_size) {}

  double cell_size() const { return cell_; }

  // Bins n points. Points keep their indices; sorted() lists them in cell order.
  void build(std::span<const double> x, std::span<const double> y);

  // Indices of the built points in cell order (row-major cells, stable within a cell):
  // a permutation that solvers use to keep their arrays in cell order.
  std::span<const std::uint32_t> sorted() const { return sorted_; }

  std::size_t size() const { return sorted_.size(); }

  // The slot ranges [begin[r], end[r]) of the (up to three) cell rows of the 3x3 block around
  // p, in the order for_each_near visits them; returns the number of ranges. Slot k holds the
  // point slot_point(k) at (slot_x(k), slot_y(k)). For hot loops that filter by distance
  // without a callback per candidate.
  int rows_near(double px, double py, std::uint32_t (&begin)[3], std::uint32_t (&end)[3]) const {
    if (sorted_.empty()) return 0;
    const long cx = cell_coord(px, x0_);
    const long cy = cell_coord(py, y0_);
    const long ylo = cy > 0 ? cy - 1 : 0, yhi = cy + 1 < ny_ ? cy + 1 : ny_ - 1;
    const long xlo = cx > 0 ? cx - 1 : 0, xhi = cx + 1 < nx_ ? cx + 1 : nx_ - 1;
    if (xlo > xhi || ylo > yhi) return 0;
    int nr = 0;
    for (long jy = ylo; jy <= yhi; ++jy, ++nr) {
      const std::size_t row = static_cast<std::size_t>(jy) * static_cast<std::size_t>(nx_);
      begin[nr] = cell_start_[row + static_cast<std::size_t>(xlo)];
      end[nr] = cell_start_[row + static_cast<std::size_t>(xhi) + 1];
    }
    return nr;
  }
  const std::uint32_t* slot_points() const { return sorted_.data(); }
  const double* slot_x() const { return xs_.data(); }
  const double* slot_y() const { return ys_.data(); }

  // Calls f(j, dx, dy, r2) for every built point j with r2 = |p - x_j|^2 < radius^2,
  // dx = px - x_j, dy = py - y_j. radius must not exceed the cell size.
  template <class F>
  void for_each_near(double px, double py, double radius, F&& f) const {
    if (sorted_.empty()) return;
    const double r2max = radius * radius;
    const long cx = cell_coord(px, x0_);
    const long cy = cell_coord(py, y0_);
    const long ylo = cy > 0 ? cy - 1 : 0, yhi = cy + 1 < ny_ ? cy + 1 : ny_ - 1;
    const long xlo = cx > 0 ? cx - 1 : 0, xhi = cx + 1 < nx_ ? cx + 1 : nx_ - 1;
    if (xlo > xhi || ylo > yhi) return;
    for (long jy = ylo; jy <= yhi; ++jy) {
      const std::size_t row = static_cast<std::size_t>(jy) * static_cast<std::size_t>(nx_);
      const std::uint32_t begin = cell_start_[row + static_cast<std::size_t>(xlo)];
      const std::uint32_t end = cell_start_[row + static_cast<std::size_t>(xhi) + 1];
      for (std::uint32_t k = begin; k < end; ++k) {
        const std::uint32_t j = sorted_[k];
        const double dx = px - xs_[k];
        const double dy = py - ys_[k];
        const double r2 = dx * dx + dy * dy;
        if (r2 < r2max) f(j, dx, dy, r2);
      }
    }
  }

 private:
  long cell_coord(double v, double origin) const {
    return static_cast<long>((v - origin) * inv_cell_);
  }

  double cell_, inv_cell_;
  double x0_ = 0.0, y0_ = 0.0;
  long nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_of_;    // per input point
  std::vector<std::uint32_t> cell_start_; // nx*ny + 1 prefix sums
  std::vector<std::uint32_t> sorted_;     // point indices in cell order
  std::vector<double> xs_, ys_;           // coordinates in cell order, for locality
  std::vector<std::uint32_t> block_count_;  // per-block counts, then scatter cursors
};

// Applies a permutation in place: v_new[k] = v_old[perm[k]]. scratch is reused storage.
template <class T>
void apply_permutation(std::vector<T>& v, std::span<const std::uint32_t> perm,
                       std::vector<T>& scratch) {
  scratch.resize(v.size());
  for (std::size_t k = 0; k < perm.size(); ++k) scratch[k] = v[perm[k]];
  v.swap(scratch);
}

}  // namespace floe::sph
