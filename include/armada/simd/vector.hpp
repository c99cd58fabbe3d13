#pragma once
// One SIMD register of float lanes, the unit every kernel thinks in. Own intrinsics rather than a
// generic SIMD library: the kernels need only a dozen operations, and owning them keeps compile
// units small and the generated code predictable (see README, "SIMD layer").
#include <immintrin.h>

#include <cstdint>

namespace armada::simd {

#if defined(__AVX512F__)

inline constexpr int kLanes = 16;
using LaneBits = std::uint32_t;

struct Mask {
  __mmask16 m;
};
struct Vf {
  __m512 v;
  Vf() = default;
  Vf(__m512 x) : v(x) {}
  Vf(float x) : v(_mm512_set1_ps(x)) {}
  static Vf load(const float* p) { return _mm512_loadu_ps(p); }
  void store(float* p) const { _mm512_storeu_ps(p, v); }
};
inline Vf operator+(Vf a, Vf b) {
  return _mm512_add_ps(a.v, b.v);
}
inline Vf operator-(Vf a, Vf b) {
  return _mm512_sub_ps(a.v, b.v);
}
inline Vf operator*(Vf a, Vf b) {
  return _mm512_mul_ps(a.v, b.v);
}
inline Vf operator/(Vf a, Vf b) {
  return _mm512_div_ps(a.v, b.v);
}
inline Vf fma(Vf a, Vf b, Vf c) {
  return _mm512_fmadd_ps(a.v, b.v, c.v);
}  // a*b + c
inline Vf fnma(Vf a, Vf b, Vf c) {
  return _mm512_fnmadd_ps(a.v, b.v, c.v);
}  // c - a*b
inline Vf abs(Vf a) {
  return _mm512_abs_ps(a.v);
}
// The zero-masked forms: GCC 12 reports the plain ones' _mm512_undefined_* source operand as
// used uninitialized (-Werror) once they are inlined deep enough.
inline Vf min(Vf a, Vf b) {
  return _mm512_maskz_min_ps(0xFFFF, a.v, b.v);
}
inline Vf max(Vf a, Vf b) {
  return _mm512_maskz_max_ps(0xFFFF, a.v, b.v);
}
inline Vf sqrt(Vf a) {
  return _mm512_maskz_sqrt_ps(0xFFFF, a.v);
}
inline Vf round(Vf a) {
  return _mm512_maskz_roundscale_ps(0xFFFF, a.v, _MM_FROUND_TO_NEAREST_INT);
}
inline Mask operator<=(Vf a, Vf b) {
  return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LE_OQ)};
}
inline Mask operator<(Vf a, Vf b) {
  return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OQ)};
}
inline Mask operator|(Mask a, Mask b) {
  return {static_cast<__mmask16>(a.m | b.m)};
}
inline Mask operator&(Mask a, Mask b) {
  return {static_cast<__mmask16>(a.m & b.m)};
}
inline bool any(Mask a) {
  return a.m != 0;
}
inline LaneBits bits(Mask a) {
  return a.m;
}
inline Mask none_mask() {
  return {0};
}
inline Vf select(Mask m, Vf if_true, Vf if_false) {
  return _mm512_mask_blend_ps(m.m, if_false.v, if_true.v);
}
// Tests bit `bit` of each lane's integer value (the quadrant bits of the trigonometry).
inline Mask quadrant_bit(Vf integral, int bit) {
  __m512i q = _mm512_maskz_cvtps_epi32(0xFFFF, integral.v);
  return {_mm512_test_epi32_mask(q, _mm512_set1_epi32(bit))};
}

#else  // AVX2

inline constexpr int kLanes = 8;
using LaneBits = std::uint32_t;

struct Mask {
  __m256 m;
};
struct Vf {
  __m256 v;
  Vf() = default;
  Vf(__m256 x) : v(x) {}
  Vf(float x) : v(_mm256_set1_ps(x)) {}
  static Vf load(const float* p) { return _mm256_loadu_ps(p); }
  void store(float* p) const { _mm256_storeu_ps(p, v); }
};
inline Vf operator+(Vf a, Vf b) {
  return _mm256_add_ps(a.v, b.v);
}
inline Vf operator-(Vf a, Vf b) {
  return _mm256_sub_ps(a.v, b.v);
}
inline Vf operator*(Vf a, Vf b) {
  return _mm256_mul_ps(a.v, b.v);
}
inline Vf operator/(Vf a, Vf b) {
  return _mm256_div_ps(a.v, b.v);
}
inline Vf fma(Vf a, Vf b, Vf c) {
  return _mm256_fmadd_ps(a.v, b.v, c.v);
}  // a*b + c
inline Vf fnma(Vf a, Vf b, Vf c) {
  return _mm256_fnmadd_ps(a.v, b.v, c.v);
}  // c - a*b
inline Vf min(Vf a, Vf b) {
  return _mm256_min_ps(a.v, b.v);
}
inline Vf max(Vf a, Vf b) {
  return _mm256_max_ps(a.v, b.v);
}
inline Vf abs(Vf a) {
  return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.v);
}
inline Vf sqrt(Vf a) {
  return _mm256_sqrt_ps(a.v);
}
inline Vf round(Vf a) {
  return _mm256_round_ps(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
}
inline Mask operator<=(Vf a, Vf b) {
  return {_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)};
}
inline Mask operator<(Vf a, Vf b) {
  return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)};
}
inline Mask operator|(Mask a, Mask b) {
  return {_mm256_or_ps(a.m, b.m)};
}
inline Mask operator&(Mask a, Mask b) {
  return {_mm256_and_ps(a.m, b.m)};
}
inline bool any(Mask a) {
  return _mm256_movemask_ps(a.m) != 0;
}
inline LaneBits bits(Mask a) {
  return static_cast<LaneBits>(_mm256_movemask_ps(a.m));
}
inline Mask none_mask() {
  return {_mm256_setzero_ps()};
}
inline Vf select(Mask m, Vf if_true, Vf if_false) {
  return _mm256_blendv_ps(if_false.v, if_true.v, m.m);
}
inline Mask quadrant_bit(Vf integral, int bit) {
  __m256i q = _mm256_cvtps_epi32(integral.v);
  __m256i t =
      _mm256_cmpeq_epi32(_mm256_and_si256(q, _mm256_set1_epi32(bit)), _mm256_set1_epi32(bit));
  return {_mm256_castsi256_ps(t)};
}

#endif

inline Vf operator-(Vf a) {
  return Vf(0.0f) - a;
}
inline constexpr LaneBits kAllLanes =
    kLanes == 32 ? ~LaneBits{0} : static_cast<LaneBits>((LaneBits{1} << kLanes) - 1);

}  // namespace armada::simd
