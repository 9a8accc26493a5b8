#pragma once
// Regular waves at probes: each probe's first Fourier coefficient at omega over the last three
// periods of a run, and the incident and reflected waves from two probes (Goda & Suzuki 1976).
#include <algorithm>
#include <complex>
#include <utility>
#include <vector>

#include "floe/fluid/solver.hpp"

// Runs the solver to t_end at its own time-step bound and returns, per configured probe, the
// first Fourier coefficient z = (2 / 3T) int eta e^{i omega t} dt over [t_end - 3T, t_end].
inline std::vector<std::complex<double>> first_harmonic_over_last_three_periods(floe::fluid::FluidSolver& s,
                                                                                double omega, double period,
                                                                                double t_end) {
  const double t_measure = t_end - 3.0 * period;
  std::vector<std::complex<double>> z(s.config().probes.size());
  double t_prev = t_measure;
  while (s.time() < t_end) {
    s.step(s.dt_bound());
    if (s.time() < t_measure) continue;
    const double t = std::min(s.time(), t_end);
    const std::complex<double> weight = std::polar(1.0, omega * t) * (2.0 * (t - t_prev) / (3.0 * period));
    const auto eta = s.probe_elevations();
    for (std::size_t p = 0; p < z.size(); ++p) z[p] += eta[p] * weight;
    t_prev = t;
  }
  return z;
}

// Incident and reflected complex amplitudes from two probes, given each probe's first Fourier
// coefficient at omega: eta(x, t) = Re[(a_i e^{ikx} + a_r e^{-ikx}) e^{-i omega t}].
inline std::pair<std::complex<double>, std::complex<double>> split_incident_reflected(
    std::complex<double> z1, std::complex<double> z2, double x1, double x2, double k) {
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> det = std::exp(i * k * (x1 - x2)) - std::exp(-i * k * (x1 - x2));
  return {(z1 * std::exp(-i * k * x2) - z2 * std::exp(-i * k * x1)) / det,
          (z2 * std::exp(i * k * x1) - z1 * std::exp(i * k * x2)) / det};
}
