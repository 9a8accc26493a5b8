#pragma once
// Per-pair formulas of the dummy-particle interface (paper Sections 4.2-4.4), as plain
// functions of particle data. Notation of docs/physics.md, "Fluid-ice interface": i an ice
// (dummy) particle, f a fluid particle, e = (x_i - x_f)/|x_i - x_f|, s the interface point on
// the segment f -> i.
#include <cmath>

#include "floe/sph/monaghan_viscosity.hpp"

namespace floe::coupling {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

// Lengths dl_is and dl_sf along the segment i-f (Eqs. 34-36), from the midpoint s~ of the
// two ice and two fluid particles nearest the pair's midpoint (Eq. 33).
struct InterfaceSplit {
  double dl_is = 0.0;
  double dl_sf = 0.0;
};

// Eq. 33: x_s~ = (x_i1 + x_i2 + x_f1 + x_f2) / 4.
inline Vec2 four_particle_midpoint(Vec2 i1, Vec2 i2, Vec2 f1, Vec2 f2) {
  return {(i1.x + i2.x + f1.x + f2.x) * 0.25, (i1.y + i2.y + f1.y + f2.y) * 0.25};
}

// Eqs. 34-36: dl_is / dl_sf = dl~_is / dl~_sf and dl_is + dl_sf = dl_if.
inline InterfaceSplit interface_split(Vec2 xi, Vec2 xf, Vec2 s_tilde) {
  const double dl_if = std::hypot(xi.x - xf.x, xi.y - xf.y);
  const double t_is = std::hypot(xi.x - s_tilde.x, xi.y - s_tilde.y);
  const double t_sf = std::hypot(s_tilde.x - xf.x, s_tilde.y - xf.y);
  const double sum = t_is + t_sf;
  if (!(sum > 0.0)) return {0.5 * dl_if, 0.5 * dl_if};
  return {t_is * dl_if / sum, t_sf * dl_if / sum};
}

// The fluid-side weight of Eq. 32 for one fluid neighbour: rho_f e (dl_sf + rho_I/rho_f dl_is).
// Its dot product with (g - a_i), added to p_f, is Eq. 31.
inline Vec2 zhang_pressure_lever(Vec2 xi, Vec2 xf, double rho_f, double rho_ice,
                                 InterfaceSplit split) {
  const double dx = xi.x - xf.x, dy = xi.y - xf.y;
  const double r = std::hypot(dx, dy);
  if (!(r > 0.0)) return {};
  const double len = split.dl_sf + (rho_ice / rho_f) * split.dl_is;
  return {rho_f * dx / r * len, rho_f * dy / r * len};
}

// The fluid-side weight of Adami's Eq. 37 for one fluid neighbour: rho_f (x_i - x_f).
inline Vec2 adami_pressure_lever(Vec2 xi, Vec2 xf, double rho_f) {
  return {rho_f * (xi.x - xf.x), rho_f * (xi.y - xf.y)};
}

// Eq. 20 for one fluid neighbour: v_dum = (1 + d) v_b - d v_f with d = d_bd/d_bf = dl_is/dl_sf
// (capped, docs/physics.md), weighted by W in Eq. 21.
inline double no_slip_ratio(InterfaceSplit split, double cap) {
  if (!(split.dl_sf > 0.0)) return cap;
  const double d = split.dl_is / split.dl_sf;
  return d < cap ? d : cap;
}

// Data of one side of a fluid-dummy pair for the pair force.
struct PairSide {
  Vec2 x, v;          // position; velocity used in the viscous term
  double rho, mass, p;
};

struct PairParams {
  double h;           // smoothing length
  double sound_speed; // cbar of the Monaghan viscosity
  double alpha;       // viscosity coefficient
};

// Eqs. 18b / 19, one pair: force on the fluid particle f from dummy particle i,
//   F_f<-i = -m_f m_i [(p_f + p_i,dum)/(rho_f rho_i) + Pi_fi] grad_f W_fi,
// with grad_f W_fi = gradient_factor(r) (x_f - x_i). The force on the ice is exactly minus this.
template <class Kernel>
inline Vec2 fluid_dummy_pair_force(const PairSide& f, const PairSide& i, const PairParams& pp,
                                   const Kernel& kernel) {
  const double dx = f.x.x - i.x.x, dy = f.x.y - i.x.y;
  const double r2 = dx * dx + dy * dy;
  const double r = std::sqrt(r2);
  const double gw = kernel.gradient_factor(r);
  const double dvx = f.v.x - i.v.x, dvy = f.v.y - i.v.y;
  const double vr = dvx * dx + dvy * dy;
  double pi = 0.0;
  if (vr < 0.0) {  // Monaghan viscosity only for approaching particles (Eq. 10)
    const double mu = sph::monaghan_mu(vr, r2, pp.h, 0.01 * pp.h * pp.h);
    pi = sph::monaghan_pi(mu, 0.5 * (f.rho + i.rho), pp.alpha * pp.sound_speed);
  }
  const double scale = -f.mass * i.mass * ((f.p + i.p) / (f.rho * i.rho) + pi) * gw;
  return {scale * dx, scale * dy};
}

}  // namespace floe::coupling
