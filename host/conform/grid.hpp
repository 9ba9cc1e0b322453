// The inputs of a conformance run: cosines (or t = 1 - c for float16) and shininess values, ordinary and hard.
#pragma once

#include <cstddef>
#include <vector>

namespace fcomb::conform {

struct Grid {
  std::vector<float> cosines;    // regular samples first, then the hard ones
  std::vector<float> shininess;  // regular samples first, then the hard ones
  std::size_t hard_cosines_begin = 0;
  std::size_t hard_shininess_begin = 0;
};

// Half the cosines uniform in angle over [0, pi/2], half with t = 1 - c log-spaced over [1e-7, 1] (so even
// n = 10000 has its lobe sampled), plus the hard cosines {-1, -0, +0, smallest denormal, 1 - ulp, 1, 1 + ulp,
// 1.001, NaN, +inf, -inf}. Shininess log-spaced over [1, 10000] plus the hard values {1, 5 - ulp, 5, 31.999, 32,
// 99.999, 100, 256, 257, 1000, 10000}. Throws std::invalid_argument for counts below 2 or grids over 2^26 pairs.
Grid make_grid(std::size_t cosine_count, std::size_t shininess_count);

// The BRDF variants' inputs: (N.L, N.V, N.H, V.H) float 4-tuples, flattened, each computed in double from unit
// vectors N = +z, V and L = reflect(V, H) for a half vector H (so N.H and V.H are consistent with N.L and N.V) and
// then rounded to float. V over 12 polar angles (down to N.V = 1e-5, and N.V at and around kMinBrdfCosine), H over
// 4 azimuths and 40 angles from N (0, then log-spaced 1e-4 .. 1.5 rad, so even n = 10000's lobe is sampled; large
// angles put L below the horizon, N.L <= 0). Then the hard tuples: N = L = V (N.H = 1 exactly, the peak at normal
// incidence), L = V at grazing angles, the mirror peak (N.H = 1) at grazing N.L = N.V, N.L at the kMinBrdfCosine
// floor and its float neighbours, N.L = +0, -0, the smallest denormal, negative, L = -V (no half vector: N.H =
// V.H = 0), and NaN.
std::vector<float> brdf_tuples();

}  // namespace fcomb::conform
