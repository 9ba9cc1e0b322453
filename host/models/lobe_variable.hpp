// The scaled lobe variable u = n (1 - c) that every stable model form is written in.
// Near the highlight c -> 1 the cubics' c-form coefficients grow like n^2 and cancel; in u they are O(1).
#pragma once

#include <algorithm>
#include <cmath>

namespace fcomb {

// Clamps c = cos(angle) to [0, 1]: c <= 0 (and NaN) is outside the lobe, c slightly above 1 comes from
// unnormalised vectors. Returns 0 for NaN so that no NaN reaches a result.
inline double clamp_cosine(double c) {
  if (!(c > 0.0)) return 0.0;
  return std::min(c, 1.0);
}

// u = n (1 - c) for c already clamped to [0, 1]; 0 at the highlight's peak, n at grazing.
inline double lobe_u(double c, double n) { return n * (1.0 - c); }

// Inverse of lobe_u, as an angle: gamma = acos(1 - u/n) = 2 asin(sqrt(u / 2n)), stable for small u.
inline double angle_from_u(double u, double n) { return 2.0 * std::asin(std::sqrt(u / (2.0 * n))); }

// u at the angle where c^n falls to `level` (0 < level < 1): n (1 - level^(1/n)), via expm1 for large n.
inline double u_at_level(double level, double n) { return -n * std::expm1(std::log(level) / n); }

}  // namespace fcomb
