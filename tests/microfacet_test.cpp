// The glTF shading mode's terms (host/models/microfacet.hpp, the reference of shaders/include/fcomb/microfacet.glsl):
// each lobe model normalised as D integrates to about 1, the specular term conserves energy (directional albedo at
// most 1 with F = 1, the white furnace), the BRDF is reciprocal, and Schlick's G1 stays near Smith's Beckmann G1.
// The per-model deviations measured here are the numbers docs/rendering.md ("glTF shading") states.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "models/domain.hpp"
#include "models/microfacet.hpp"
#include "models/model.hpp"

namespace fcomb {
namespace {

constexpr double kPi = std::numbers::pi;
const double kShininess[] = {1.0, 2.0, 5.0, 10.0, 32.0, 100.0, 256.0, 1000.0, 10000.0};

// (n + 2) integral_0^1 F(c) c dc = the integral of D(h) (N.h) over the hemisphere, D = (n + 2) / (2 pi) F. The
// variable is u = n (1 - c) on [0, n], crowded near 0 where the lobe lives (u = n s^3, s uniform), composite
// Simpson in s with 60 000 steps; F's cut and junction kinks are integrable, the rule's error there is below 1e-7.
template <class F>
double normalised_integral(const F& f, double n) {
  constexpr int kSteps = 60000;
  const double h = 1.0 / kSteps;
  double sum = 0.0;
  for (int i = 0; i <= kSteps; ++i) {
    const double s = i * h;
    const double u = n * s * s * s;
    const double du_ds = 3.0 * n * s * s;
    const double c = 1.0 - u / n;
    const double w = (i == 0 || i == kSteps) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * f(c) * c * du_ds / n;  // dc = du / n
  }
  return (n + 2.0) * sum * h / 3.0;
}

TEST(GltfShading, ExactBlinnPhongIsANormalisedDistribution) {
  for (double n : kShininess) {
    const double integral = normalised_integral([&](double c) { return std::pow(c, n); }, n);
    EXPECT_NEAR(integral, 1.0, 1e-6) << "n = " << n;
  }
}

// How far each lobe model's D is from a normalised distribution over n in [1, 10000]: the largest |integral - 1|,
// pinned at the measured value within 5 % either way (1e-9 absolute for exact Blinn-Phong). docs/rendering.md's
// table states these; where this moves, it must move with them.
TEST(GltfShading, EachLobeModelsDIntegratesToAboutOne) {
  struct Case {
    Model model;
    double measured;  // max over kShininess of |integral - 1|
  };
  const Case cases[] = {
      {Model::blinn_phong, 0.0},
      {Model::fast_pow, 4.33e-4},
      {Model::schlick, 6.714},
      {Model::spherical_gaussian, 0.1353},
      {Model::f_kv, 0.3638},
      {Model::f_kub, 0.2085},
      {Model::f_kub2, 0.05104},
      {Model::f_comb, 0.1031},
      {Model::f_comb_minimax, 3.682e-3},
  };
  for (const Case& k : cases) {
    double worst = 0.0;
    double at = 0.0;
    for (double n : kShininess) {
      double integral = 0.0;
      try {
        const ModelInstance m(k.model, n);
        integral = normalised_integral([&](double c) { return m(c); }, n);
      } catch (const DomainError&) {
        continue;  // outside the model's n range
      }
      if (std::abs(integral - 1.0) > worst) {
        worst = std::abs(integral - 1.0);
        at = n;
      }
    }
    std::printf("%-20s max |integral of D - 1| = %.4g (n = %g)\n", std::string(to_string(k.model)).c_str(), worst, at);
    EXPECT_NEAR(worst, k.measured, 0.05 * k.measured + 1e-9) << to_string(k.model) << " at n = " << at;
  }
}

// The white furnace: with F = 1 the specular term's directional albedo, the integral over l of D V (N.l). Smith's
// G for the distribution it belongs to only loses energy, so the albedo is at most 1; here G is Beckmann's on a
// Blinn-Phong D, matched by alpha^2 = 2 / (n + 2), which holds for large n only: for n >= 32 the albedo is at most
// 1 at every view angle, below that it exceeds 1 at grazing views (pinned: the largest excess, 1.2297 at n = 1 and
// 89 degrees, within 1 %; docs/rendering.md says so). Integrated over the half vector: dw_l = 4 (v.h) dw_h, h with
// N.h = c crowded near 1 as above, 512 azimuths.
TEST(GltfShading, SpecularAlbedoIsAtMostOneForNFrom32) {
  double worst_low_n = 0.0;
  for (double n : kShininess) {
    for (double view_deg : {0.0, 30.0, 60.0, 80.0, 89.0}) {
      const double th = view_deg * kPi / 180.0;
      const double vx = std::sin(th), vz = std::cos(th);
      constexpr int kSteps = 4000, kAzimuths = 512;
      double sum = 0.0;
      for (int i = 0; i < kSteps; ++i) {
        const double s = (i + 0.5) / kSteps;
        const double c = 1.0 - s * s * s;  // N.h
        const double dc = 3.0 * s * s / kSteps;
        const double sh = std::sqrt(std::max(0.0, 1.0 - c * c));
        for (int j = 0; j < kAzimuths; ++j) {
          const double phi = 2.0 * kPi * (j + 0.5) / kAzimuths;
          const double hx = sh * std::cos(phi), hz = c;  // l's azimuthal part does not enter the terms
          const double v_dot_h = vx * hx + vz * hz;
          if (v_dot_h <= 0.0) continue;
          const double lz = 2.0 * v_dot_h * hz - vz;  // l = reflect(-v, h)
          if (lz <= 0.0) continue;
          const double spec = microfacet::specular([&](double x) { return std::pow(x, n); }, n, 1.0, lz,
                                                   std::max(vz, 1e-4), c, v_dot_h);
          sum += spec * lz * 4.0 * v_dot_h * dc * (2.0 * kPi / kAzimuths);
        }
      }
      if (n >= 32.0) {
        EXPECT_LE(sum, 1.0 + 1e-3) << "n = " << n << ", view " << view_deg << " deg";
      } else {
        worst_low_n = std::max(worst_low_n, sum);
      }
      EXPECT_GT(sum, 0.05) << "n = " << n << ", view " << view_deg << " deg (the integral found nothing)";
    }
  }
  EXPECT_NEAR(worst_low_n, 1.2297, 0.012);
}

TEST(GltfShading, SpecularIsReciprocal) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.01, 1.0);
  for (int i = 0; i < 1000; ++i) {
    // Cosines of a random configuration: N.L, N.V, and the half vector's (symmetric in L and V by construction of
    // H, so the test holds the terms that take N.L and N.V separately: V and the caller's order of arguments).
    const double nl = u(rng), nv = u(rng), nh = u(rng), vh = u(rng);
    for (double n : {1.0, 50.0, 5000.0}) {
      auto lobe = [&](double x) { return std::pow(x, n); };
      const double a = microfacet::specular(lobe, n, 0.04, nl, nv, nh, vh);
      const double b = microfacet::specular(lobe, n, 0.04, nv, nl, nh, vh);
      EXPECT_NEAR(a, b, 1e-12 * std::max(1.0, std::abs(a)));
    }
  }
}

// The shader's G1 (Walter's fit) and Schlick's cheaper one against Smith's exact Beckmann G1, over N.x in
// [0.001, 1] and n in [1, 10000]: the largest differences, pinned at the measured values (the GLSL cites this).
TEST(GltfShading, G1FitsAgainstSmith) {
  double walter = 0.0, schlick = 0.0;
  for (double n : kShininess) {
    for (int i = 1; i <= 1000; ++i) {
      const double x = i / 1000.0;
      const double exact = microfacet::g1_smith_beckmann_exact(x, n);
      walter = std::max(walter, std::abs(microfacet::smith_g1_beckmann(x, n) - exact));
      schlick = std::max(schlick, std::abs(microfacet::g1_schlick(x, n) - exact));
    }
  }
  std::printf("max |G1 - exact Smith Beckmann G1|: Walter's fit %.4g, Schlick's %.4g\n", walter, schlick);
  EXPECT_NEAR(walter, 3.109e-3, 1.6e-4);
  EXPECT_GT(schlick, 0.4);  // why the shader does not use it
}

}  // namespace
}  // namespace fcomb
