#pragma once
// Incident and reflected complex amplitudes from two probes (Goda & Suzuki 1976), given each
// probe's first Fourier coefficient at omega: eta(x, t) = Re[(a_i e^{ikx} + a_r e^{-ikx}) e^{-i omega t}].
#include <complex>
#include <utility>

inline std::pair<std::complex<double>, std::complex<double>> split_incident_reflected(
    std::complex<double> z1, std::complex<double> z2, double x1, double x2, double k) {
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> det = std::exp(i * k * (x1 - x2)) - std::exp(-i * k * (x1 - x2));
  return {(z1 * std::exp(-i * k * x2) - z2 * std::exp(-i * k * x1)) / det,
          (z2 * std::exp(i * k * x1) - z1 * std::exp(i * k * x2)) / det};
}
