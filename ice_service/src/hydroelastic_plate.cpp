#include "floe/ice/hydroelastic_plate.hpp"

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace floe::ice {
namespace {

using C = std::complex<double>;
constexpr double pi = std::numbers::pi;
const C I(0.0, 1.0);

// A root of g in [lo, hi] with g(lo) < 0 < g(hi).
double bisect(const std::function<double(double)>& g, double lo, double hi) {
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// kappa = (n pi - delta) / h, tan(delta) = tan_delta(kappa), delta in (0, pi/2): the n-th root
// of kappa tan(kappa h) = -(...), bisected on the offset (on kappa itself the steep tan loses
// the digits).
double evanescent(int n, double h, const std::function<double(double)>& tan_delta) {
  const double delta = bisect(
      [&](double d) { return std::tan(d) - tan_delta((n * pi - d) / h); }, 0.0, 0.5 * pi - 1e-12);
  return (n * pi - delta) / h;
}

// Travelling root of a dispersion relation rising monotonically on k > 0.
double travelling_root(const std::function<double(double)>& f, double h) {
  double hi = 1.0 / h;
  while (f(hi) < 0.0) hi *= 2.0;
  return bisect(f, 0.0, hi);
}

// The plate-covered dispersion relation f(k) = k tanh(kh) (beta k^4 + c) - K and its slope.
struct PlateDispersion {
  double K, h, beta, c;
  C f(C k) const { return k * std::tanh(k * h) * (beta * std::pow(k, 4) + c) - K; }
  C df(C k) const {
    const C e = std::exp(k.real() >= 0.0 ? -2.0 * k * h : 2.0 * k * h);
    const C sech2 = 4.0 * e / ((1.0 + e) * (1.0 + e));
    const C t = std::tanh(k * h);
    return (t + k * h * sech2) * (beta * std::pow(k, 4) + c) + k * t * 4.0 * beta * std::pow(k, 3);
  }
};

bool newton(const PlateDispersion& d, C& k) {
  for (int it = 0; it < 200; ++it) {
    const C step = d.f(k) / d.df(k);
    if (!std::isfinite(step.real()) || !std::isfinite(step.imag())) return false;
    k -= step;
    if (std::abs(step) < 1e-14 * std::abs(k)) return true;
  }
  return false;
}

// The one root in the open first quadrant. Roots come as +-k and +-conj(k), so each Newton
// result is folded into the first quadrant; the starts spread around the flexural wavenumber
// (c / beta)^(1/4), and exactly one distinct root must come out.
C complex_root(const PlateDispersion& d, double k0) {
  const double scale = std::pow(d.c / d.beta, 0.25);
  std::vector<C> found;
  for (double m : {0.3, 1.0, 3.0})
    for (double a : {0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4}) {
      C k = std::polar(scale * m, a);
      if (!newton(d, k)) continue;
      k = C(std::abs(k.real()), std::abs(k.imag()));
      if (k.imag() <= 1e-6 * std::abs(k) || k.real() <= 1e-6 * std::abs(k) || std::abs(k - k0) <= 1e-6 * k0)
        continue;
      bool known = false;
      for (const C& q : found) known = known || std::abs(k - q) <= 1e-8 * std::abs(q);
      if (!known) found.push_back(k);
    }
  if (found.size() != 1)
    throw std::runtime_error("hydroelastic plate: expected one complex root of the plate dispersion in the first "
                             "quadrant, found " + std::to_string(found.size()));
  return found.front();
}

// int_{-h}^0 cosh(p (z+h)) cosh(q (z+h)) dz / (cosh(ph) cosh(qh)), in decaying exponentials
// (the integrand is even in p and in q, so both are first turned to Re >= 0).
C depth_product(C p, C q, double h) {
  if (p.real() < 0.0) p = -p;
  if (q.real() < 0.0) q = -q;
  const C eP = std::exp(-2.0 * p * h), eQ = std::exp(-2.0 * q * h);
  const C s = p + q, d = p - q;
  const C diff = std::abs(d) * h < 1e-10 ? 2.0 * h * eP : (eQ - eP) / d;
  return ((1.0 - eP * eQ) / s + diff) / ((1.0 + eP) * (1.0 + eQ));
}

}  // namespace

// Phi = Re(phi e^{-i omega t}); open water phi_z = K phi, under the plate
// (beta d_x^4 + 1 - gamma K) phi_z = K phi; w = i phi_z / omega. Unknowns: R_n and T_n (open
// water, n = 0..M), a_m and b_m (plate, m = 0..M+2; a_m decay from x = 0, b_m from x = L).
PlateInWaves plate_in_waves(const FloatingBeam& b, double amplitude, double omega, double h, int modes) {
  const double g = b.gravity, L = b.length, th = b.thickness;
  const double K = omega * omega / g;
  const double EI = b.youngs_modulus / (1.0 - b.poisson_ratio * b.poisson_ratio) * th * th * th / 12.0;
  const double beta = EI / (b.water_density * g), gamma = b.ice_density * th / b.water_density;
  const double c = 1.0 - gamma * K;
  if (c <= 0.0)
    throw std::invalid_argument("hydroelastic plate: the floe is at or past its heave resonance (1 - rho_I th "
                                "omega^2 / (rho_w g) = " + std::to_string(c) + "); expected a lighter floe");
  const int M1 = modes + 1, P = modes + 3;
  std::vector<C> k(M1), kap(P);
  k[0] = travelling_root([&](double q) { return q * std::tanh(q * h) - K; }, h);
  for (int n = 1; n <= modes; ++n) k[n] = I * evanescent(n, h, [&](double q) { return K / q; });
  const PlateDispersion disp{K, h, beta, c};
  const double kp0 = travelling_root([&](double q) { return disp.f(q).real(); }, h);
  const C kc = complex_root(disp, kp0);
  kap[0] = kp0;
  kap[1] = kc;
  kap[2] = -std::conj(kc);
  for (int n = 1; n <= modes; ++n)
    kap[n + 2] = I * evanescent(n, h, [&](double q) { return K / (q * (beta * std::pow(q, 4) + c)); });

  std::vector<C> A(M1), E(P), wt(P);
  Eigen::MatrixXcd B(M1, P);
  for (int n = 0; n < M1; ++n) {
    A[n] = depth_product(k[n], k[n], h);
    for (int m = 0; m < P; ++m) B(n, m) = depth_product(k[n], kap[m], h);
  }
  for (int m = 0; m < P; ++m) {
    E[m] = std::exp(I * kap[m] * L);
    wt[m] = kap[m] * std::tanh(kap[m] * h);  // phi_z of the plate mode at z = 0
  }
  const int iR = 0, iT = M1, ia = 2 * M1, ib = 2 * M1 + P, n_unk = 2 * M1 + 2 * P;
  Eigen::MatrixXcd S = Eigen::MatrixXcd::Zero(n_unk, n_unk);
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n_unk);
  int row = 0;
  for (int n = 0; n < M1; ++n, ++row) {  // phi continuous at x = 0
    S(row, iR + n) = A[n];
    for (int m = 0; m < P; ++m) S(row, ia + m) = -B(n, m), S(row, ib + m) = -B(n, m) * E[m];
    if (n == 0) rhs[row] = -A[0];
  }
  for (int n = 0; n < M1; ++n, ++row) {  // phi_x continuous at x = 0
    S(row, iR + n) = -I * k[n] * A[n];
    for (int m = 0; m < P; ++m)
      S(row, ia + m) = -B(n, m) * I * kap[m], S(row, ib + m) = B(n, m) * I * kap[m] * E[m];
    if (n == 0) rhs[row] = -I * k[0] * A[0];
  }
  for (int n = 0; n < M1; ++n, ++row) {  // phi continuous at x = L
    S(row, iT + n) = A[n];
    for (int m = 0; m < P; ++m) S(row, ia + m) = -B(n, m) * E[m], S(row, ib + m) = -B(n, m);
  }
  for (int n = 0; n < M1; ++n, ++row) {  // phi_x continuous at x = L
    S(row, iT + n) = I * k[n] * A[n];
    for (int m = 0; m < P; ++m)
      S(row, ia + m) = -B(n, m) * I * kap[m] * E[m], S(row, ib + m) = B(n, m) * I * kap[m];
  }
  for (int d : {2, 3}) {  // free edges: no moment (w'' = 0), no shear (w''' = 0)
    for (int m = 0; m < P; ++m) {
      const C up = wt[m] * std::pow(I * kap[m], d), down = wt[m] * std::pow(-I * kap[m], d);
      S(row, ia + m) = up, S(row, ib + m) = down * E[m];
      S(row + 1, ia + m) = up * E[m], S(row + 1, ib + m) = down;
    }
    row += 2;
  }
  const Eigen::VectorXcd x = S.partialPivLu().solve(rhs);

  PlateInWaves out;
  out.reflection = std::abs(x[iR]);
  out.transmission = std::abs(x[iT]);
  const double per_amplitude = amplitude / (omega * omega / g);  // w = i phi_z / omega per (omega / g)
  constexpr int samples = 800;
  for (int s = 0; s <= samples; ++s) {
    const double xs = L * s / samples;
    C w2 = 0.0;
    for (int m = 0; m < P; ++m) {
      const C ik = I * kap[m];  // (i kap)^2 = (-i kap)^2: both modes' curvature factor
      w2 += wt[m] * ik * ik * (x[ia + m] * std::exp(ik * xs) + x[ib + m] * std::exp(-ik * (xs - L)));
    }
    const double stress = 6.0 * EI * std::abs(I * w2) * per_amplitude / (th * th);
    if (stress > out.surface_stress) out.surface_stress = stress, out.x_from_edge = xs;
  }
  return out;
}

}  // namespace floe::ice
