#pragma once
// Float64 vectors for the pair loops: 4 lanes where the build targets AVX2 (x86-64-v3), else
// 2 lanes (SSE2, the x86-64 baseline). Each lane does exactly the IEEE operations of the
// scalar code (the build sets -ffp-contract=off, so no FMA is formed), and the lanes are summed
// in list order afterwards, so vectorised loops give the same bits as scalar ones, whatever
// the width (docs/fluid-model.md, Performance). GCC/Clang vector extensions; no -ffast-math.
#include <immintrin.h>

#include <cstdint>

namespace floe::fluid::simd {

#if defined(__AVX2__)
inline constexpr int lanes = 4;
#else
inline constexpr int lanes = 2;
#endif

using vd = double __attribute__((vector_size(8 * lanes)));

inline vd bcast(double a) {
  vd v;
  for (int l = 0; l < lanes; ++l) v[l] = a;
  return v;
}
// p[idx[0]], ..., p[idx[lanes - 1]].
inline vd gather(const double* p, const std::uint32_t* idx) {
  vd v;
  for (int l = 0; l < lanes; ++l) v[l] = p[idx[l]];
  return v;
}
#if defined(__AVX2__)
inline vd sqrt(vd a) { return _mm256_sqrt_pd(a); }
#else
inline vd sqrt(vd a) { return _mm_sqrt_pd(a); }
#endif
// c ? a : b per lane (c from a comparison of vd).
template <class M>
inline vd select(M c, vd a, vd b) {
  return c ? a : b;
}

}  // namespace floe::fluid::simd

#include "floe/sph/kernel.hpp"

namespace floe::fluid {

// Branch-free choice, scalar and per lane (pair_terms.hpp uses it for both).
inline double pick(bool c, double a, double b) { return c ? a : b; }
template <class M>
inline simd::vd pick(M c, simd::vd a, simd::vd b) {
  return c ? a : b;
}

namespace simd {

// sph::WendlandC2::gradient_factor per lane (the same operations).
inline vd gradient_factor(const sph::WendlandC2& k, vd r) {
  const double kf = k.alpha() * (-5.0 * k.inv_h() * k.inv_h());
  const vd q = r * k.inv_h();
  const vd t = 1.0 - 0.5 * q;
  return select(q >= bcast(2.0), bcast(0.0), kf * t * t * t);
}

// sph::WendlandC2::value_and_gradient_factor per lane.
inline void value_and_gradient_factor(const sph::WendlandC2& k, vd r, vd& w, vd& f) {
  const double kf = k.alpha() * (-5.0 * k.inv_h() * k.inv_h());
  const vd q = r * k.inv_h();
  const vd t = 1.0 - 0.5 * q;
  const vd t3 = t * t * t;
  const auto out = q >= bcast(2.0);
  w = select(out, bcast(0.0), k.alpha() * t3 * t * (2.0 * q + 1.0));
  f = select(out, bcast(0.0), kf * t3);
}

}  // namespace simd
}  // namespace floe::fluid
