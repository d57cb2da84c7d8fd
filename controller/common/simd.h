#pragma once
// Float SIMD lanes with GCC vector extensions: one lane per MPC particle. The lane count follows the
// instruction set (16 with AVX-512, 8 with AVX2, else 4); results do not depend on it beyond float
// rounding. The same cost code also runs on `double` (the scalar reference), so every helper has both.
#include <cmath>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace handover::simd {

#if defined(__AVX512F__)
constexpr int kLanes = 16;
#elif defined(__AVX2__)
constexpr int kLanes = 8;
#else
constexpr int kLanes = 4;
#endif

typedef float vf __attribute__((vector_size(kLanes * sizeof(float))));
typedef int vi __attribute__((vector_size(kLanes * sizeof(int))));
typedef unsigned vu __attribute__((vector_size(kLanes * sizeof(unsigned))));
// For writing single lanes of vf arrays through a pointer (GCC lets may_alias types alias anything).
typedef float lane_float __attribute__((may_alias));

// Broadcast written as `s - vf{}`: filling lanes one by one was seen miscompiled at -O3.
inline vf splat(float s) { return s - vf{}; }

inline vf vmin(vf a, vf b) { return a < b ? a : b; }
inline vf vmax(vf a, vf b) { return a > b ? a : b; }
inline vf vabs(vf a) { return a < 0 ? -a : a; }
// The hardware's own square root and lane test at the lane width: GCC splits a plain lane loop into
// half-width instructions and tests lanes one by one, which cost more than the arithmetic they guard.
inline vf vsqrt(vf a) {
#if defined(__AVX512F__)
  return _mm512_mask_sqrt_ps(a, 0xFFFF, a);  // _mm512_sqrt_ps trips GCC 12 -Wuninitialized
#elif defined(__AVX2__)
  return _mm256_sqrt_ps(a);
#elif defined(__SSE2__)
  return _mm_sqrt_ps(a);
#else
  vf r;
  for (int i = 0; i < kLanes; ++i) r[i] = __builtin_sqrtf(a[i]);
  return r;
#endif
}
inline vf select(vi mask, vf a, vf b) { return mask ? a : b; }
// True if any lane is > 0 (NaN lanes are not).
inline bool anyPositive(vf a) {
#if defined(__AVX512F__)
  return _mm512_cmp_ps_mask(a, _mm512_setzero_ps(), _CMP_GT_OQ) != 0;
#elif defined(__AVX2__)
  return _mm256_movemask_ps(_mm256_cmp_ps(a, _mm256_setzero_ps(), _CMP_GT_OQ)) != 0;
#elif defined(__SSE2__)
  return _mm_movemask_ps(_mm_cmpgt_ps(a, _mm_setzero_ps())) != 0;
#else
  bool any = false;
  for (int i = 0; i < kLanes; ++i) any |= a[i] > 0;
  return any;
#endif
}

// Transposes a kLanes x kLanes block in registers: lane c of m[r] goes to lane r of m[c]. Stage d swaps,
// in every 2d x 2d block, the off-diagonal d x d blocks (one two-source shuffle per row and stage).
inline void transpose(vf (&m)[kLanes]) {
  vi iota;
  for (int k = 0; k < kLanes; ++k) iota[k] = k;  // constant: folded into the shuffle masks
#pragma GCC unroll 4
  for (int d = kLanes / 2; d >= 1; d /= 2) {
    const vi upper = (iota & d) != 0;
    const vi lo_mask = upper ? iota + (kLanes - d) : iota;
    const vi hi_mask = upper ? iota + kLanes : iota + d;
#pragma GCC unroll 16
    for (int i = 0; i < kLanes; ++i)
      if (!(i & d)) {
        const vf a = m[i], b = m[i + d];
        m[i] = __builtin_shuffle(a, b, lo_mask);
        m[i + d] = __builtin_shuffle(a, b, hi_mask);
      }
  }
}

// out[i] = the sum of in[i]'s lanes, i < n, in float: kLanes elements at a time, transposed in registers
// and added as a tree (a lane loop per element is a chain of dependent additions).
inline void sumLanes(const vf* in, int n, float* out) {
  auto chunk = [&](int c) {
    vf m[kLanes];
    for (int l = 0; l < kLanes; ++l) m[l] = in[c + l];
    transpose(m);
    for (int width = kLanes / 2; width >= 1; width /= 2)
      for (int l = 0; l < width; ++l) m[l] = m[l] + m[l + width];
    __builtin_memcpy(out + c, &m[0], sizeof(vf));
  };
  int c = 0;
  for (; c + kLanes <= n; c += kLanes) chunk(c);
  if (c < n && n >= kLanes) chunk(n - kLanes);  // the last elements again, overlapping: same values
  else
    for (; c < n; ++c) {
      float s = 0;
      for (int l = 0; l < kLanes; ++l) s += in[c][l];
      out[c] = s;
    }
}

// sin and cos together: Cody-Waite reduction to [-pi/4, pi/4], then Cephes' minimax polynomials.
inline void sincos(vf x, vf& s, vf& c) {
  const vf t = x * 0.63661977236758134f;  // 2 / pi
  const vi j = __builtin_convertvector(t + (t >= 0 ? splat(0.5f) : splat(-0.5f)), vi);
  const vf fj = __builtin_convertvector(j, vf);
  const vf y = ((x - fj * 1.5703125f) - fj * 4.837512969970703125e-4f) - fj * 7.54978995489188216e-8f;
  const vf z = y * y;
  const vf sp = y + y * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
  const vf cp = 1.0f - 0.5f * z + z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
  // Quadrant j: odd ones swap sin and cos; the signs flip by bit 1 of j (sin) and of j + 1 (cos), applied
  // as an xor on the sign bit (exact, and fewer instructions than compares and blends).
  const vi swap = (j & 1) != 0;
  const vu sin_sign = reinterpret_cast<vu>(j & 2) << 30, cos_sign = reinterpret_cast<vu>((j + 1) & 2) << 30;
  s = reinterpret_cast<vf>(reinterpret_cast<vu>(swap ? cp : sp) ^ sin_sign);
  c = reinterpret_cast<vf>(reinterpret_cast<vu>(swap ? sp : cp) ^ cos_sign);
}

// Scalar twins, for the double-precision reference.
inline double vmin(double a, double b) { return a < b ? a : b; }
inline double vmax(double a, double b) { return a > b ? a : b; }
inline double vabs(double a) { return std::abs(a); }
inline double vsqrt(double a) { return std::sqrt(a); }
inline void sincos(double x, double& s, double& c) {
  s = std::sin(x);
  c = std::cos(x);
}
inline bool anyPositive(double a) { return a > 0; }

}  // namespace handover::simd
