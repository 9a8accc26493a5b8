#pragma once
// Two-lane float64 vectors (SSE2, part of the x86-64 baseline) for the pair loops: each lane
// does exactly the IEEE operations of the scalar code, and the lanes are summed in list order
// afterwards, so vectorised loops give the same bits as scalar ones (docs/fluid-model.md,
// Performance). GCC/Clang vector extensions; no -ffast-math is involved.
#include <emmintrin.h>

#include <cstdint>

namespace floe::fluid::simd {

using v2d = double __attribute__((vector_size(16)));

inline v2d bcast(double a) { return v2d{a, a}; }
inline v2d load2(const double* p, std::uint32_t a, std::uint32_t b) { return v2d{p[a], p[b]}; }
inline v2d sqrt(v2d a) { return _mm_sqrt_pd(a); }
// c ? a : b per lane (c from a comparison of v2d).
template <class M>
inline v2d select(M c, v2d a, v2d b) {
  return c ? a : b;
}

}  // namespace floe::fluid::simd

#include "floe/sph/kernel.hpp"

namespace floe::fluid {

// Branch-free choice, scalar and two-lane (pair_terms.hpp uses it for both).
inline double pick(bool c, double a, double b) { return c ? a : b; }
template <class M>
inline simd::v2d pick(M c, simd::v2d a, simd::v2d b) {
  return c ? a : b;
}

namespace simd {

// sph::WendlandC2::gradient_factor for two distances (the same operations per lane).
inline v2d gradient_factor(const sph::WendlandC2& k, v2d r) {
  const double kf = k.alpha() * (-5.0 * k.inv_h() * k.inv_h());
  const v2d q = r * k.inv_h();
  const v2d t = 1.0 - 0.5 * q;
  return select(q >= bcast(2.0), bcast(0.0), kf * t * t * t);
}

// sph::WendlandC2::value_and_gradient_factor for two distances.
inline void value_and_gradient_factor(const sph::WendlandC2& k, v2d r, v2d& w, v2d& f) {
  const double kf = k.alpha() * (-5.0 * k.inv_h() * k.inv_h());
  const v2d q = r * k.inv_h();
  const v2d t = 1.0 - 0.5 * q;
  const v2d t3 = t * t * t;
  const auto out = q >= bcast(2.0);
  w = select(out, bcast(0.0), k.alpha() * t3 * t * (2.0 * q + 1.0));
  f = select(out, bcast(0.0), kf * t3);
}

}  // namespace simd
}  // namespace floe::fluid
