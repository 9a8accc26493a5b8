#pragma once
// Plane-strain stress state of one ice particle (tension positive, sigma = -p I + s, Eq. 7)
// and its invariants. sigma_zz is kept: p and the invariants use all three normal stresses.
#include <cmath>

namespace floe::ice {

struct Stress {
  double xx = 0.0, yy = 0.0, xy = 0.0, zz = 0.0;
};

// Row-major 2x2 matrix; (xx, xy) is the first row.
struct Mat2 {
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;
};

inline Mat2 operator*(const Mat2& a, const Mat2& b) {
  return {a.xx * b.xx + a.xy * b.yx, a.xx * b.xy + a.xy * b.yy,
          a.yx * b.xx + a.yy * b.yx, a.yx * b.xy + a.yy * b.yy};
}
inline double det(const Mat2& a) { return a.xx * a.yy - a.xy * a.yx; }
// Inverse, or the zero matrix when |det| is below `tiny` (the caller decides what that means).
inline Mat2 inverse(const Mat2& a, double tiny) {
  const double d = det(a);
  if (!(std::abs(d) > tiny)) return {};
  return {a.yy / d, -a.xy / d, -a.yx / d, a.xx / d};
}

// Velocity gradient L_ab = dv_a / dx_b (2D).
using VelocityGradient = Mat2;

// I_1 of (A.6): one third of the trace, i.e. the mean stress (= -p).
inline double mean_stress(const Stress& s) { return (s.xx + s.yy + s.zz) / 3.0; }

// p = -sigma^gg / 3 (Section 2.2.1).
inline double pressure(const Stress& s) { return -mean_stress(s); }

// J_2 = s:s / 2 over the 3x3 deviator (s_xz = s_yz = 0 in plane strain).
inline double j2(const Stress& s) {
  const double m = mean_stress(s);
  const double dx = s.xx - m, dy = s.yy - m, dz = s.zz - m;
  return 0.5 * (dx * dx + dy * dy + dz * dz) + s.xy * s.xy;
}

}  // namespace floe::ice
