#pragma once
// Total-Lagrangian kinematics of the floe (beyond the paper; docs/ice-model.md, "Formulation").
// The bonds are a fixed reference neighbourhood, so the SFDI least-squares gradient of Eq. 13 can
// be taken on the initial positions X instead of the current ones x. Every such gradient is a
// fixed linear map over the bonds:
//   F_i = sum_j x_ji g_ij^T,   dF_i/dt = sum_j v_ji g_ij^T,   L_i = dF_i/dt F_i^-1,
// with g_ij the weights of the least-squares fit over X_ji (w_ij = W(|X_ji|) / |X_ji|^2):
//   linear fit:    g_ij = w_ij M_i^-1 X_ji,  M_i = sum_j w_ij X_ji X_ji^T  (Eq. 13 on X);
//   quadratic fit: u_ji ~ G X_ji + 1/2 X_ji^T H X_ji fitted with the same weights, g_ij the G
//                  rows of the 5x5 normal equations. Exact for quadratic fields, so the
//                  one-sided neighbourhood of a surface row gets the bending strain of its own
//                  row, not of its neighbourhood's centroid (the linear fit is 8% low there).
// Both reproduce linear fields: sum_j X_ji g_ij^T = I. The energy-conjugate internal force,
// from W = sum_k V0_k psi(F_k) and P = J sigma F^-T, is
//   f_i = sum_j (V0_i P_i g_ij - V0_j P_j g_ji),
// equal and opposite per pair (linear momentum), and sum_j V0 P_i g_ij x_ji^T = V0 J sigma is
// symmetric (angular momentum). Forces live on the reference neighbourhood, so the tensile
// instability of the updated form does not arise and no artificial stress is needed.
#include <cstdint>
#include <span>
#include <vector>

#include "floe/ice/bonds.hpp"
#include "floe/ice/stress.hpp"
#include "floe/sph/kernel.hpp"

namespace floe::ice {

enum class ReferenceFit { quadratic, linear };

class ReferenceConfiguration {
 public:
  // Fit weights over the unbroken bonds. Call again after bonds break. A particle whose
  // neighbours do not determine a quadratic fit (a corner, a short row left by fracture) uses
  // the linear one; where even that is singular it has no deformation gradient of its own.
  void rebuild(const BondList& bonds, std::span<const double> x0, std::span<const double> y0,
               const sph::WendlandC2& kernel, double dx, ReferenceFit fit);

  // g_ij of the k-th unbroken neighbour of i (the order of bonds.neighbours(i)), and the
  // position of i in j's list (so g_ji = gx(j)[reverse(i)[k]]).
  std::span<const double> gx(std::size_t i) const { return slice(gx_, i); }
  std::span<const double> gy(std::size_t i) const { return slice(gy_, i); }
  std::span<const std::uint32_t> reverse(std::size_t i) const {
    return {reverse_.data() + start_[i], reverse_.data() + start_[i + 1]};
  }
  bool spans_plane(std::size_t i) const { return fit_[i] != 0; }
  bool quadratic(std::size_t i) const { return fit_[i] == 2; }

 private:
  std::span<const double> slice(const std::vector<double>& v, std::size_t i) const {
    return {v.data() + start_[i], v.data() + start_[i + 1]};
  }
  std::vector<std::size_t> start_;
  std::vector<double> gx_, gy_;
  std::vector<std::uint32_t> reverse_;
  std::vector<std::uint8_t> fit_;  // 0 none, 1 linear, 2 quadratic
};

}  // namespace floe::ice
