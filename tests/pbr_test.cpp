// The physically based models the paper surveys (Cook-Torrance with Beckmann, Löw et al.'s ABC) and the shininess
// to roughness mappings: normalisation, ranges, symmetry, NaN-free grazing angles, the shape match to c^n.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "models/cook_torrance.hpp"
#include "models/domain.hpp"
#include "models/low_abc.hpp"
#include "models/roughness_mapping.hpp"

namespace fcomb {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 2 pi integral over theta_h in [0, pi/2] of D(cos) cos sin, composite Simpson in theta (the lobe of n = 10000 is
// ~0.014 rad wide; the step is 4e-6 rad).
template <class D>
double hemisphere_integral(D d) {
  constexpr int kN = 400000;
  const double h = (kPi / 2.0) / kN;
  double sum = 0.0;
  for (int i = 0; i <= kN; ++i) {
    const double t = i * h;
    const double w = (i == 0 || i == kN) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * d(std::cos(t)) * std::cos(t) * std::sin(t);
  }
  return 2.0 * kPi * sum * h / 3.0;
}

Vec3 random_unit(std::mt19937_64& rng, bool upper) {
  std::normal_distribution<double> g;
  Vec3 v{g(rng), g(rng), g(rng)};
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  v = {v.x / len, v.y / len, v.z / len};
  if (upper && v.z < 0.0) v.z = -v.z;
  return v;
}

TEST(Pbr, BeckmannIntegratesToOne) {
  for (double n : {1.0, 2.0, 10.0, 80.0, 1000.0, 10000.0}) {
    const double a2 = beckmann_alpha2_from_shininess(n);
    EXPECT_NEAR(hemisphere_integral([&](double c) { return d_beckmann(c, a2); }), 1.0, 1e-3) << "n = " << n;
  }
}

TEST(Pbr, AbcIsNormalised) {
  for (AbcArgument arg : {AbcArgument::squared, AbcArgument::linear}) {
    for (double c : {0.5, 1.0, 2.0, 4.0, 16.0}) {
      for (double n : {1.0, 10.0, 80.0, 1000.0, 10000.0}) {
        const AbcParams p = low_abc_from_shininess(n, c, kDefaultF0, arg);
        EXPECT_NEAR(hemisphere_integral([&](double x) { return s_abc(x, p); }), 1.0, 1e-3)
            << "C = " << c << " n = " << n << " linear = " << (arg == AbcArgument::linear);
      }
    }
  }
  // The closed form and the quadrature agree where they meet (B = 0.05) and above.
  for (double c : {0.5, 1.0, 2.0, 3.0}) {
    const double closed = abc_normalization(0.05, c);
    const double below = abc_normalization(0.05 * (1.0 - 1e-12), c);
    EXPECT_NEAR(closed / below, 1.0, 1e-9) << "C = " << c;
  }
}

TEST(Pbr, FresnelSchlick) {
  for (double f0 : {0.0, 0.02, 0.04, 0.5, 1.0}) {
    EXPECT_DOUBLE_EQ(f_schlick(1.0, f0), f0);
    EXPECT_DOUBLE_EQ(f_schlick(0.0, f0), 1.0);
    EXPECT_DOUBLE_EQ(f_schlick(-0.5, f0), 1.0);  // clamped
    EXPECT_DOUBLE_EQ(f_schlick(kNaN, f0), 1.0);
    double prev = 1.0;
    for (int i = 0; i <= 100; ++i) {
      const double f = f_schlick(i / 100.0, f0);
      EXPECT_LE(f, prev + 1e-15);
      EXPECT_GE(f, f0);
      prev = f;
    }
  }
  EXPECT_THROW(f_schlick(1.0, -0.1), DomainError);
  EXPECT_THROW(f_schlick(1.0, kNaN), DomainError);
}

TEST(Pbr, GeometryInUnitRangeAndSymmetric) {
  std::mt19937_64 rng(7);
  const Vec3 N{0, 0, 1};
  for (int i = 0; i < 200000; ++i) {
    const Vec3 L = random_unit(rng, true), V = random_unit(rng, true);
    const BrdfCosines k = brdf_cosines(N, L, V);
    const double g = g_cook_torrance(k.n_dot_h, k.n_dot_v, k.n_dot_l, k.v_dot_h);
    ASSERT_TRUE(g >= 0.0 && g <= 1.0) << g;
    ASSERT_EQ(g, g_cook_torrance(k.n_dot_h, k.n_dot_l, k.n_dot_v, k.v_dot_h));
  }
  EXPECT_EQ(g_cook_torrance(1.0, 1.0, 1.0, 1.0), 1.0);
  EXPECT_EQ(g_cook_torrance(1.0, 0.0, 1.0, 1.0), 0.0);
  EXPECT_EQ(g_cook_torrance(kNaN, kNaN, kNaN, kNaN), 0.0);
}

TEST(Pbr, BrdfsAreSymmetricAndVectorAndCosineFormsAgree) {
  std::mt19937_64 rng(11);
  const Vec3 N{0, 0, 1};
  const CookTorranceParams ct = cook_torrance_from_shininess(80.0);
  const AbcParams abc = low_abc_from_shininess(80.0);
  for (int i = 0; i < 100000; ++i) {
    const Vec3 L = random_unit(rng, true), V = random_unit(rng, true);
    const double a = cook_torrance(N, L, V, ct), b = cook_torrance(N, V, L, ct);
    ASSERT_NEAR(a, b, 1e-12 * std::max(1.0, a));
    ASSERT_EQ(a, cook_torrance(brdf_cosines(N, L, V), ct));
    const double c = low_abc(N, L, V, abc), d = low_abc(N, V, L, abc);
    ASSERT_NEAR(c, d, 1e-12 * std::max(1.0, c));
    ASSERT_TRUE(std::isfinite(a) && a >= 0.0 && std::isfinite(c) && c >= 0.0);
  }
  // Unnormalised inputs are normalised.
  const Vec3 L{0.3, 0.2, 0.9}, V{-0.1, 0.4, 0.8};
  EXPECT_NEAR(cook_torrance({0, 0, 5}, {3 * L.x, 3 * L.y, 3 * L.z}, {7 * V.x, 7 * V.y, 7 * V.z}, ct),
              cook_torrance(N, L, V, ct), 1e-12 * cook_torrance(N, L, V, ct));
}

TEST(Pbr, GrazingAndDegenerateInputsAreFinite) {
  const CookTorranceParams ct = cook_torrance_from_shininess(80.0);
  const AbcParams abc = low_abc_from_shininess(80.0);
  const double tiny[] = {0.0, -0.0, 1e-300, 1e-12, 1e-6, 1e-4, 1e-3, -1e-6, -0.5, kNaN, 1.0 + 1e-9};
  for (double nl : tiny) {
    for (double nv : tiny) {
      for (double nh : {0.0, 1e-6, 0.5, 0.999, 1.0, kNaN}) {
        for (double vh : {0.0, 1e-6, 0.5, 1.0, kNaN}) {
          const BrdfCosines k{nl, nv, nh, vh};
          const double a = cook_torrance(k, ct), b = low_abc(k, abc);
          ASSERT_TRUE(std::isfinite(a) && a >= 0.0) << nl << " " << nv << " " << nh << " " << vh << ": " << a;
          ASSERT_TRUE(std::isfinite(b) && b >= 0.0) << nl << " " << nv << " " << nh << " " << vh << ": " << b;
          if (!(nl > 0.0)) {
            ASSERT_EQ(a, 0.0);
          }
        }
      }
    }
  }
  // Real geometry at grazing: f * (N.L) stays bounded as N.L or N.V -> 0 (G cancels the 1/cosines).
  const Vec3 N{0, 0, 1};
  for (double e : {1e-2, 1e-4, 1e-6, 1e-9, 0.0}) {
    const Vec3 L{std::sqrt(1 - e * e), 0, e}, V{-std::sqrt(1 - e * e), 0, e};  // mirror pair at grazing
    const double f = cook_torrance(N, L, V, ct) * e;
    EXPECT_TRUE(std::isfinite(f) && f >= 0.0) << e;
    EXPECT_TRUE(std::isfinite(low_abc(N, L, V, abc)));
  }
  EXPECT_EQ(cook_torrance(N, {0, 0, 1}, {0, 0, -1}, ct), 0.0);  // L = -V: no half vector
  EXPECT_EQ(cook_torrance(N, {0, 0, 0}, {0, 0, 1}, ct), 0.0);   // zero vector
  EXPECT_EQ(d_beckmann(1e-200, beckmann_alpha2_from_shininess(1.0)), 0.0);
  EXPECT_EQ(d_beckmann(kNaN, 0.1), 0.0);
  EXPECT_THROW(d_beckmann(0.5, 0.0), DomainError);
  EXPECT_THROW(d_beckmann(0.5, kNaN), DomainError);
  EXPECT_THROW(s_abc(0.5, AbcParams{1.0, -1.0, 2.0}), DomainError);
  EXPECT_THROW(low_abc_from_shininess(0.5), DomainError);
  EXPECT_THROW(beckmann_alpha2_from_shininess(kNaN), DomainError);
}

TEST(Pbr, PaperPrintedCookTorranceDiffersByNdotVOverPi) {
  const CookTorranceParams ct = cook_torrance_from_shininess(40.0);
  for (double nv : {0.2, 0.5, 0.9}) {
    const BrdfCosines k{0.7, nv, 0.98, 0.8};
    EXPECT_NEAR(cook_torrance_paper_printed(k, ct), cook_torrance(k, ct) * nv / kPi, 1e-12);
  }
}

// Directional albedo of Cook-Torrance with F = 1 (F0 = 1): at most 1 (G only removes energy), close to 1 for a
// narrow lobe seen head on.
TEST(Pbr, CookTorranceConservesEnergy) {
  const Vec3 N{0, 0, 1};
  for (double n : {10.0, 80.0}) {
    const CookTorranceParams p = cook_torrance_from_shininess(n, 1.0);
    for (double view_deg : {0.0, 45.0, 75.0}) {
      const double tv = view_deg * kPi / 180.0;
      const Vec3 V{std::sin(tv), 0, std::cos(tv)};
      constexpr int kT = 3000, kP = 600;
      double sum = 0.0;
      for (int i = 0; i < kT; ++i) {
        const double t = (i + 0.5) * (kPi / 2) / kT;
        for (int j = 0; j < kP; ++j) {
          const double ph = (j + 0.5) * 2 * kPi / kP;
          const Vec3 L{std::sin(t) * std::cos(ph), std::sin(t) * std::sin(ph), std::cos(t)};
          sum += cook_torrance(N, L, V, p) * std::cos(t) * std::sin(t);
        }
      }
      const double albedo = sum * (kPi / 2 / kT) * (2 * kPi / kP);
      EXPECT_LE(albedo, 1.0 + 2e-3) << "n = " << n << " view " << view_deg;
      if (view_deg == 0.0) {
        EXPECT_GT(albedo, 0.9) << "n = " << n;
      }
      std::printf("cook_torrance albedo (F = 1) n = %g, view %g deg: %.4f\n", n, view_deg, albedo);
    }
  }
}

TEST(Pbr, BeckmannMappingMatchesBlinnPhong) {
  for (double n : {1.0, 7.0, 80.0, 10000.0}) {
    EXPECT_NEAR(shininess_from_beckmann_alpha2(beckmann_alpha2_from_shininess(n)), n, 1e-9 * n);
    // Normalised Blinn-Phong peak (n + 2) / (2 pi) equals Beckmann's D(1).
    EXPECT_NEAR(d_beckmann(1.0, beckmann_alpha2_from_shininess(n)), (n + 2) / (2 * kPi), 1e-12 * n);
  }
  // Shape: relative error at the half-width point ~ 0.906 / n for large n (the expansion in
  // roughness_mapping.hpp), max abs error shrinking like 1/n.
  for (double n : {100.0, 1000.0, 10000.0}) {
    const LobeMatch m = beckmann_lobe_match(n);
    EXPECT_NEAR(m.rel_at_half * n, 2 * std::log(2.0) - std::log(2.0) * std::log(2.0), 0.02) << n;
  }
  EXPECT_LT(beckmann_lobe_match(80.0).max_abs, 0.01);
  EXPECT_LT(beckmann_lobe_match(1000.0).max_abs, 0.001);
  EXPECT_LT(beckmann_lobe_match(10.0).max_abs, 0.05);
}

TEST(Pbr, AbcMappingPinsTheHalfWidth) {
  for (AbcArgument arg : {AbcArgument::squared, AbcArgument::linear}) {
    for (double c : {1.0, 2.0, 8.0}) {
      for (double n : {1.0, 10.0, 80.0, 10000.0}) {
        const LobeMatch m = abc_lobe_match(n, c, arg);
        EXPECT_NEAR(m.half_width_ratio, 1.0, 1e-6) << c << " " << n;
        EXPECT_NEAR(m.rel_at_half, 0.0, 1e-9) << c << " " << n;
      }
    }
  }
  // Squared (Löw's smooth form): large C tends to exp(-n x) = the spherical Gaussian, which matches c^n ever
  // better; C = 2 (GGX-like tail) stays within 0.1 of c^n for n >= 10 (0.098 at n = 10, 0.081 at 80, 0.079 at 1000).
  for (double n : {10.0, 80.0, 1000.0}) {
    EXPECT_LT(abc_lobe_match(n, 2.0).max_abs, 0.1) << n;
    EXPECT_LT(abc_lobe_match(n, 16.0).max_abs, abc_lobe_match(n, 2.0).max_abs) << n;
  }
  // The linear reading's cusp: worse than the squared form at the same C.
  EXPECT_GT(abc_lobe_match(80.0, 2.0, AbcArgument::linear).max_abs, abc_lobe_match(80.0, 2.0).max_abs);
}

// How well the renderer's mappings from n match c^n (it only printed a table before; now it asserts what the README
// says and what the table showed): Beckmann's error falls like 1/n (0.0057 at n = 80, README), ABC's does not
// vanish (0.081 at n = 80 with C = 2, README; above 0.07 at every n), C = 4 matches better than C = 2 and the linear
// reading worse than the squared one at every n.
TEST(Pbr, TheMeasuredMatchAsPublished) {
  EXPECT_NEAR(beckmann_lobe_match(80.0).max_abs, 0.0057, 0.00005);
  EXPECT_NEAR(abc_lobe_match(80.0, 2.0).max_abs, 0.081, 0.0005);
  double previous_beckmann = 1.0;
  for (double n : {1.0, 5.0, 10.0, 32.0, 80.0, 256.0, 1000.0, 10000.0}) {
    const LobeMatch b = beckmann_lobe_match(n), a2 = abc_lobe_match(n, 2.0), a4 = abc_lobe_match(n, 4.0),
                    l2 = abc_lobe_match(n, 2.0, AbcArgument::linear);
    EXPECT_LT(b.max_abs, previous_beckmann) << n;
    if (n >= 32.0) {
      EXPECT_NEAR(b.max_abs * n, 0.46, 0.04) << n;  // ~1/n
    }
    previous_beckmann = b.max_abs;
    EXPECT_GT(a2.max_abs, 0.07) << n;
    EXPECT_LT(a4.max_abs, a2.max_abs) << n;
    EXPECT_GT(l2.max_abs, a2.max_abs) << n;
  }
}

}  // namespace
}  // namespace fcomb
