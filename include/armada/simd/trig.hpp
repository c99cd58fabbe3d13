#pragma once
// Lane-wise sine and cosine for joint angles. Accurate to about 2e-7 over |x| < 1e4; joint
// angles stay within a few multiples of pi, where the simple two-step range reduction is exact
// enough for 1e-4 m sphere-centre accuracy on a metre-long arm.
#include "armada/simd/vector.hpp"

namespace armada::simd {

struct SinCos {
  Vf sin, cos;
};

inline SinCos sincos(Vf x) {
  // Reduce to r in [-pi/4, pi/4]: x = k*pi/2 + r (Cody-Waite split of pi/2).
  const Vf k = round(x * Vf(0.636619772367581343f));
  Vf r = fnma(k, Vf(1.5703125f), x);
  r = fnma(k, Vf(4.837512969970703125e-4f), r);
  r = fnma(k, Vf(7.54978995489188216e-8f), r);
  const Vf r2 = r * r;
  // Minimax polynomials on [-pi/4, pi/4] (Cephes single-precision coefficients).
  Vf ps = fma(r2, Vf(-1.9515295891e-4f), Vf(8.3321608736e-3f));
  ps = fma(ps, r2, Vf(-1.6666654611e-1f));
  const Vf s = fma(ps * r2, r, r);
  Vf pc = fma(r2, Vf(2.443315711809948e-5f), Vf(-1.388731625493765e-3f));
  pc = fma(pc, r2, Vf(4.166664568298827e-2f));
  const Vf c = fma(pc * r2, r2, fnma(Vf(0.5f), r2, Vf(1.0f)));
  // Quadrant k mod 4: odd quadrants swap sine and cosine; signs follow the quadrant bits.
  const Mask odd = quadrant_bit(k, 1);
  Vf sin_x = select(odd, c, s);
  Vf cos_x = select(odd, s, c);
  const Mask sin_neg = quadrant_bit(k, 2);
  const Mask cos_neg = quadrant_bit(k + Vf(1.0f), 2);
  sin_x = select(sin_neg, -sin_x, sin_x);
  cos_x = select(cos_neg, -cos_x, cos_x);
  return {sin_x, cos_x};
}

}  // namespace armada::simd
