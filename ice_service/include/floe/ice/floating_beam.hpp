#pragma once
// Linear thin-beam estimate of the bending a regular wave gives a floating floe: a cross-check
// for the SPH floe, not part of it. Euler-Bernoulli, plane strain (E' = E / (1 - nu^2)), free
// ends, on the hydrostatic foundation rho_w g, loaded by the incident wave's pressure
// rho_w g eta(x, t) with eta = a cos(k x - omega t) (Froude-Krylov: no diffraction, radiation
// or added mass), with the floe's own inertia:
//   E' I w'''' + rho_I th w_tt + rho_w g w = rho_w g eta.
// The floe is short or stiff against the wave when it follows the wave's heave and pitch and
// bends little; long or soft when it follows the wave's curvature too.
namespace floe::ice {

struct FloatingBeam {
  double youngs_modulus = 0.0, poisson_ratio = 0.33;  // E [Pa], nu
  double thickness = 0.0, length = 0.0;               // th, L [m]
  double ice_density = 890.0, water_density = 1000.0, gravity = 9.81;
};

struct WaveBending {
  double surface_stress = 0.0;  // amplitude of the largest outer-fibre stress 6 M / th^2 [Pa]
  double x_from_edge = 0.0;     // where, from the up-wave edge [m]
};

// The incident wave: amplitude a = H / 2 [m], wavenumber k [1/m], angular frequency omega [1/s].
WaveBending wave_bending(const FloatingBeam& beam, double amplitude, double k, double omega);

}  // namespace floe::ice
